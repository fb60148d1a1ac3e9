# mixed corpus mission 111: response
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
    - [q0, q2]
    - [q0, q4]
    - [q1, q3]
    - [q1, q5]
    - [q2, q1]
    - [q2, q3]
  groups:
    grp: [q4, q1, q3]
classes:
  ground:
    regions: [q0, q1, q2, q4, q5]
    edges:
      - [q0, q2, 2]
      - [q0, q4]
    cost_factor: 1.25
robots:
  - {name: R1, start: q5}
task: "G (R1@q0 -> F default@q5) & G F R1@q0"
objective:
  suffix_weight: 1
  lasso: accepting
