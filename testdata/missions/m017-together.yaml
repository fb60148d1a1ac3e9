# corpus mission 17: together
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
    - [q0, q1, 2]
    - [q0, q2, 3]
    - [q2, q3, 1.5]
    - [q3, q4, 2]
    - [q3, q6, 1]
    - [q3, q7, 2]
    - [q4, q5, 1.5]
    - [q4, q6, 1]
    - [q5, q2, 1]
robots:
  - {name: R1, start: q0}
  - {name: R2, start: q4}
  - {name: R3, start: q1}
task: "F(q1 & q4)"
objective:
  suffix_weight: 1
  lasso: free
