# corpus mission 22: until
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
    - [q0, q1, 2]
    - [q0, q2, 3]
    - [q0, q3, 2]
    - [q1, q6, 2]
    - [q2, q4, 1.5]
    - [q3, q5, 1]
    - [q6, q3, 1]
robots:
  - {name: R1, start: q3}
  - {name: R2, start: q6}
task: "!q4 U q6"
objective:
  suffix_weight: 1
  lasso: free
