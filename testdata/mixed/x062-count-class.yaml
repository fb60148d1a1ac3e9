# mixed corpus mission 62: count-class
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
    - [q0, q2]
    - [q1, q3]
    - [q1, q4]
    - [q1, q5]
    - [q3, q5]
  groups:
    grp: [q5, q1]
classes:
  ground:
    regions: [q0, q1, q2, q4, q5]
robots:
  - {name: R1, start: q5}
  - {name: R2, start: q2}
  - {name: R3, start: q0, class: ground}
task: "G F ground@grp>=1 & F q3>=1"
objective:
  suffix_weight: 1
  lasso: free
