# corpus mission 82: together
environment:
  regions:
    - {name: q0, stay: false}
    - q1
    - q2
    - q3
    - q4
    - q5
    - q6
  edges:
    - [q0, q1, 1.5]
    - [q0, q2, 1]
    - [q0, q3, 2]
    - [q1, q6, 1.5]
    - [q2, q4, 1.5]
    - [q3, q5, 1]
    - [q6, q3, 2]
robots:
  - {name: R1, start: q2}
  - {name: R2, start: q5}
task: "F(q6 & q1)"
objective:
  suffix_weight: 0.5
  lasso: free
