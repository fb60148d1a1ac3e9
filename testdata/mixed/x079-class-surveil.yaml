# mixed corpus mission 79: class-surveil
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
    - [q1, q2]
    - [q1, q3]
    - [q2, q4]
    - [q3, q2]
    - [q3, q5]
    - [q3, q6]
    - [q4, q7]
    - [q6, q4]
  groups:
    grp: [q2, q7, q6]
classes:
  cart:
    regions: [q0, q1, q2, q4, q5, q6, q7]
    cost_factor: 1.5
robots:
  - {name: R1, start: q6}
task: "G F default@q4 & G F default@q6"
objective:
  suffix_weight: 2
  lasso: free
