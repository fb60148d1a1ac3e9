# corpus mission 103: until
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
    - [q0, q1]
    - [q0, q2]
    - [q0, q3]
    - [q1, q6]
    - [q2, q4]
    - [q3, q5]
    - [q6, q3]
robots:
  - {name: R1, start: q5}
task: "!q3 U q2"
objective:
  suffix_weight: 3
  lasso: free
