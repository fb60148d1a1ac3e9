# mixed corpus mission 84: tautology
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
    - [q0, q4]
    - [q0, q5]
    - [q1, q2]
    - [q1, q3]
    - [q4, q3]
    - [q4, q5]
    - [q4, q6]
  groups:
    grp: [q4, q3]
classes:
  cart:
    regions: [q2, q3, q4, q5, q6]
    cost_factor: 1.5
robots:
  - {name: R1, start: q2}
task: "G (R1@q5 | !R1@q5) & G F q5 & G F q2"
objective:
  suffix_weight: 2
  lasso: free
