# corpus mission 50: response
environment:
  regions:
    - q0
    - q1
    - q2
    - q3
    - q4
    - q5
    - q6
    - {name: q7, stay: false}
    - q8
  edges:
    - [q0, q1]
    - [q0, q2]
    - [q0, q5]
    - [q1, q4]
    - [q2, q3]
    - [q2, q6]
    - [q2, q8]
    - [q3, q7]
robots:
  - {name: R1, start: q6}
  - {name: R2, start: q5}
  - {name: R3, start: q8}
task: "G(q3 -> F q1) & G F q3"
objective:
  suffix_weight: 1
  lasso: free
