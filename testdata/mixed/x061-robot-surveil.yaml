# mixed corpus mission 61: robot-surveil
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
    - q8
    - q9
    - q10
    - q11
  edges:
    - [q0, q1, 1.5]
    - [q0, q10, 1.5]
    - [q0, q11, 1.5]
    - [q0, q3, 2]
    - [q1, q2, 1.5]
    - [q1, q4, 2]
    - [q1, q7, 1]
    - [q3, q6, 1.5]
    - [q3, q8, 1.5]
    - [q4, q2, 1]
    - [q4, q5, 2]
    - [q5, q9, 1]
    - [q6, q11, 1]
    - [q9, q1, 2]
  groups:
    grp: [q2, q0]
classes:
  ground:
    regions: [q0, q1, q2, q3, q5, q6, q7, q8, q9, q10, q11]
    edges:
      - [q0, q3, 0.5]
    cost_factor: 0.5
robots:
  - {name: R1, start: q3, class: ground}
task: "G F R1@q11 & G F q10"
objective:
  suffix_weight: 0.5
  lasso: accepting
