# mixed corpus mission 115: count-class
environment:
  regions:
    - q0
    - q1
    - q2
    - q3
    - q4
    - q5
  edges:
    - [q0, q1, 1.5]
    - [q0, q3, 1]
    - [q1, q2, 1]
    - [q1, q4, 1]
    - [q1, q5, 2]
    - [q5, q2, 2]
  groups:
    grp: [q5, q4, q3]
robots:
  - {name: R1, start: q0}
  - {name: R2, start: q1}
task: "G F default@grp>=1 & F q1>=1"
objective:
  suffix_weight: 1
  lasso: free
