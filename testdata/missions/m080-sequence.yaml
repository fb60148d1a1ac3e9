# corpus mission 80: sequence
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
  - {name: R1, start: q0}
  - {name: R2, start: q2}
  - {name: R3, start: q5}
task: "F(q0 & F(q2 & F q5))"
objective:
  suffix_weight: 3
  lasso: free
