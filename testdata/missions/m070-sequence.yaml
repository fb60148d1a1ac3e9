# corpus mission 70: sequence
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
    - [q0, q1, 1.5]
    - [q0, q2, 3]
    - [q2, q3, 1.5]
    - [q3, q4, 2]
    - [q3, q6, 1.5]
    - [q3, q7, 2]
    - [q4, q5, 1]
    - [q4, q6, 2]
    - [q5, q2, 1]
robots:
  - {name: R1, start: q1}
  - {name: R2, start: q7}
task: "F(q1 & F(q5 & F q6))"
objective:
  suffix_weight: 2
  lasso: accepting
