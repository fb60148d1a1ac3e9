# mixed corpus mission 55: count
environment:
  regions:
    - q0
    - q1
    - q2
    - q3
    - q4
    - q5
    - q6
  edges:
    - [q0, q1, 2]
    - [q0, q4, 1]
    - [q0, q6, 1]
    - [q1, q2, 2]
    - [q2, q3, 1.5]
    - [q4, q5, 1.5]
  groups:
    grp: [q0, q2]
classes:
  ground:
    regions: [q1, q2, q3, q4, q5, q6]
    edges:
      - [q3, q5]
      - [q1, q2]
    cost_factor: 0.5
robots:
  - {name: R1, start: q0}
  - {name: R2, start: q3}
task: "F (grp>=2) & G F q5"
objective:
  suffix_weight: 1
  lasso: free
