# mixed corpus mission 95: count-avoid
environment:
  regions:
    - q0
    - q1
    - q2
    - q3
    - q4
    - q5
    - q6
    - q7
  edges:
    - [q0, q1]
    - [q1, q2]
    - [q1, q3]
    - [q3, q4]
    - [q3, q7]
    - [q4, q5]
    - [q5, q6]
  groups:
    grp: [q4, q3, q0]
classes:
  drone:
    edges:
      - [q5, q7, 0.5]
    cost_factor: 1.25
  cart:
    regions: [q1, q2, q3, q4, q5, q6, q7]
robots:
  - {name: R1, start: q7, class: cart}
  - {name: R2, start: q6}
  - {name: R3, start: q4}
task: "G !(grp>=2) & G F q4 & G F q6"
objective:
  suffix_weight: 0.5
  lasso: free
