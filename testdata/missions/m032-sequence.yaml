# corpus mission 32: sequence
environment:
  regions:
    - {name: q0, stay: false}
    - q1
    - q2
    - q3
    - q4
    - q5
    - q6
    - q7
  edges:
    - [q0, q1, 2]
    - [q0, q2, 2]
    - [q2, q3, 1]
    - [q3, q4, 3]
    - [q3, q6, 1.5]
    - [q3, q7, 1]
    - [q4, q5, 1]
    - [q4, q6, 1.5]
    - [q5, q2, 3]
robots:
  - {name: R1, start: q7}
  - {name: R2, start: q2}
task: "F(q6 & F(q1 & F q3))"
objective:
  suffix_weight: 1
  lasso: free
