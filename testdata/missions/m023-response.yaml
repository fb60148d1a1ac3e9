# corpus mission 23: response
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
    - {name: q8, stay: false}
  edges:
    - [q0, q1, 2]
    - [q0, q2, 1]
    - [q0, q5, 1]
    - [q1, q4, 2]
    - [q2, q3, 1]
    - [q2, q6, 1.5]
    - [q2, q8, 2]
    - [q3, q7, 1]
robots:
  - {name: R1, start: q4}
  - {name: R2, start: q3}
  - {name: R3, start: q7}
task: "G(q3 -> F q5) & G F q3"
objective:
  suffix_weight: 0.5
  lasso: free
