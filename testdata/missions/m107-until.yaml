# corpus mission 107: until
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
  edges:
    - [q0, q1]
    - [q0, q2]
    - [q2, q3]
    - [q3, q4]
    - [q3, q6]
    - [q3, q7]
    - [q4, q5]
    - [q4, q6]
    - [q5, q2]
robots:
  - {name: R1, start: q2}
  - {name: R2, start: q6}
  - {name: R3, start: q4}
task: "!q2 U q6"
objective:
  suffix_weight: 1
  lasso: free
