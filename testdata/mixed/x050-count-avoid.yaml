# mixed corpus mission 50: count-avoid
environment:
  regions:
    - q0
    - q1
    - q2
    - q3
    - q4
    - q5
  edges:
    - [q0, q1]
    - [q0, q4]
    - [q1, q2]
    - [q1, q5]
    - [q2, q3]
    - [q2, q4]
  groups:
    grp: [q4, q1]
classes:
  cart:
    regions: [q0, q1, q3, q4, q5]
    cost_factor: 0.5
  drone:
    edges:
      - [q1, q5, 2]
    cost_factor: 1.25
robots:
  - {name: R1, start: q3, class: drone}
  - {name: R2, start: q5, class: drone}
  - {name: R3, start: q2}
task: "G !(grp>=2) & G F q1 & G F q3"
objective:
  suffix_weight: 0.5
  lasso: free
