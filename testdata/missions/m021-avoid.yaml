# corpus mission 21: avoid
environment:
  regions:
    - {name: q0, stay: false}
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
task: "G !q1 & F q5"
objective:
  suffix_weight: 3
  lasso: free
