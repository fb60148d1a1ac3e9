# corpus mission 37: response
environment:
  regions:
    - q0
    - q1
    - q2
    - q3
    - q4
    - q5
    - q6
  edges:
    - [q0, q1, 3]
    - [q0, q2, 2]
    - [q0, q3, 1.5]
    - [q1, q6, 1.5]
    - [q2, q4, 1]
    - [q3, q5, 1.5]
    - [q6, q3, 1.5]
robots:
  - {name: R1, start: q2}
  - {name: R2, start: q5}
task: "G(q0 -> F q2) & G F q0"
objective:
  suffix_weight: 1
  lasso: free
