# corpus mission 42: reach
environment:
  regions:
    - q0
    - q1
    - q2
    - q3
    - q4
    - q5
  edges:
    - [q0, q1, 1]
    - [q0, q4, 3]
    - [q1, q2, 1]
    - [q1, q3, 3]
    - [q1, q5, 2]
    - [q5, q3, 2]
    - [q5, q4, 3]
robots:
  - {name: R1, start: q4}
  - {name: R2, start: q0}
  - {name: R3, start: q2}
task: "F q0"
objective:
  suffix_weight: 0.5
  lasso: free
