# corpus mission 87: surveillance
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
    - [q0, q1, 1]
    - [q0, q2, 2]
    - [q2, q3, 1.5]
    - [q3, q4, 2]
    - [q3, q6, 2]
    - [q3, q7, 1]
    - [q4, q5, 2]
    - [q4, q6, 1.5]
    - [q5, q2, 1.5]
robots:
  - {name: R1, start: q2}
task: "G F q2 & G F q1"
objective:
  suffix_weight: 3
  lasso: accepting
