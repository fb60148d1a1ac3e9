# corpus mission 48: avoid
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
  - {name: R1, start: q3}
task: "G !q2 & F q5"
objective:
  suffix_weight: 1
  lasso: free
