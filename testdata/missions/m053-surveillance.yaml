# corpus mission 53: surveillance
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
  - {name: R1, start: q6}
  - {name: R2, start: q2}
  - {name: R3, start: q1}
  - {name: R4, start: q0}
task: "G F q3 & G F q4"
objective:
  suffix_weight: 2
  lasso: free
