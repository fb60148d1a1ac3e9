# corpus mission 24: reach
environment:
  regions:
    - q0
    - q1
    - q2
    - q3
    - q4
    - q5
  edges:
    - [q0, q1, 1.5]
    - [q0, q4, 3]
    - [q1, q2, 3]
    - [q1, q3, 2]
    - [q1, q5, 3]
    - [q5, q3, 1.5]
    - [q5, q4, 1]
robots:
  - {name: R1, start: q1}
  - {name: R2, start: q2}
  - {name: R3, start: q3}
  - {name: R4, start: q5}
task: "F q4"
objective:
  suffix_weight: 3
  lasso: accepting
