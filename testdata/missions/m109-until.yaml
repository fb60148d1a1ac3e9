# corpus mission 109: until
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
    - [q0, q1, 1.5]
    - [q0, q2, 1]
    - [q0, q3, 1]
    - [q1, q6, 2]
    - [q2, q4, 1]
    - [q3, q5, 1]
    - [q6, q3, 1.5]
robots:
  - {name: R1, start: q2}
  - {name: R2, start: q5}
  - {name: R3, start: q1}
task: "!q1 U q0"
objective:
  suffix_weight: 1
  lasso: free
