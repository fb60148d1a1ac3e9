# corpus mission 77: reach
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
    - [q0, q1, 1]
    - [q0, q2, 1.5]
    - [q0, q5, 1]
    - [q1, q4, 2]
    - [q2, q3, 1.5]
    - [q2, q6, 1]
    - [q2, q8, 2]
    - [q3, q7, 2]
robots:
  - {name: R1, start: q4}
task: "F q8"
objective:
  suffix_weight: 0.5
  lasso: free
