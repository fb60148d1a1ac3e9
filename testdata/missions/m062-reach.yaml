# corpus mission 62: reach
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
  edges:
    - [q0, q1, 3]
    - [q0, q2, 3]
    - [q0, q5, 3]
    - [q1, q4, 1]
    - [q2, q3, 2]
    - [q2, q6, 1]
    - [q2, q8, 2]
    - [q3, q7, 3]
robots:
  - {name: R1, start: q3}
  - {name: R2, start: q1}
task: "F q7"
objective:
  suffix_weight: 3
  lasso: accepting
