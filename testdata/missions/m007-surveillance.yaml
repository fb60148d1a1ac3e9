# corpus mission 7: surveillance
environment:
  regions:
    - q0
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
  - {name: R1, start: q4}
  - {name: R2, start: q1}
task: "G F q3 & G F q4"
objective:
  suffix_weight: 2
  lasso: free
