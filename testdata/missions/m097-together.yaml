# corpus mission 97: together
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
    - [q1, q3]
    - [q1, q5]
    - [q5, q3]
    - [q5, q4]
robots:
  - {name: R1, start: q1}
  - {name: R2, start: q2}
task: "F(q2 & q4)"
objective:
  suffix_weight: 3
  lasso: accepting
