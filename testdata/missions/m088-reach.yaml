# corpus mission 88: reach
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
    - [q0, q5, 1]
    - [q1, q4, 1]
    - [q2, q3, 1]
    - [q2, q6, 2]
    - [q2, q8, 3]
    - [q3, q7, 1]
robots:
  - {name: R1, start: q5}
task: "F q1"
objective:
  suffix_weight: 1
  lasso: free
