# corpus mission 14: until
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
    - [q0, q1, 1]
    - [q0, q2, 1.5]
    - [q0, q3, 1.5]
    - [q1, q6, 1.5]
    - [q2, q4, 3]
    - [q3, q5, 3]
    - [q6, q3, 2]
robots:
  - {name: R1, start: q4}
  - {name: R2, start: q3}
  - {name: R3, start: q2}
task: "!q2 U q6"
objective:
  suffix_weight: 0.5
  lasso: free
