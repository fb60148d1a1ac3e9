# mixed corpus mission 34: count
environment:
  regions:
    - q0
    - q1
    - q2
    - q3
    - q4
    - q5
  edges:
    - [q0, q1, 2]
    - [q0, q2, 1.5]
    - [q0, q5, 2]
    - [q2, q3, 1]
    - [q3, q0, 1.5]
    - [q3, q4, 1.5]
  groups:
    grp: [q4, q2, q3]
classes:
  ground:
    regions: [q0, q2, q3, q4, q5]
    edges:
      - [q2, q4]
      - [q0, q5, 0.5]
    cost_factor: 2
robots:
  - {name: R1, start: q3, class: ground}
  - {name: R2, start: q5, class: ground}
  - {name: R3, start: q1}
task: "F (grp>=2) & G F q2"
objective:
  suffix_weight: 1
  lasso: free
