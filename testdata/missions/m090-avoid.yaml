# corpus mission 90: avoid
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
    - [q0, q1]
    - [q0, q2]
    - [q0, q5]
    - [q1, q4]
    - [q2, q3]
    - [q2, q6]
    - [q2, q8]
    - [q3, q7]
robots:
  - {name: R1, start: q6}
task: "G !q7 & F q0"
objective:
  suffix_weight: 1
  lasso: accepting
