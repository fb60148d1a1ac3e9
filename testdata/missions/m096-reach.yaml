# corpus mission 96: reach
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
    - [q0, q1, 2]
    - [q0, q2, 1.5]
    - [q0, q5, 1.5]
    - [q1, q4, 1.5]
    - [q2, q3, 1]
    - [q2, q6, 1.5]
    - [q2, q8, 1]
    - [q3, q7, 1.5]
robots:
  - {name: R1, start: q4}
task: "F q3"
objective:
  suffix_weight: 1
  lasso: free
