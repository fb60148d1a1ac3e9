# mixed corpus mission 22: class-count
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
    - [q1, q3, 2]
    - [q1, q4, 1]
    - [q2, q4, 1.5]
    - [q2, q5, 2]
    - [q3, q6, 2]
  groups:
    grp: [q1, q6]
classes:
  ground:
    regions: [q1, q2, q3, q5, q6]
robots:
  - {name: R1, start: q6, class: ground}
  - {name: R2, start: q3, class: ground}
  - {name: R3, start: q1, class: ground}
task: "G F (ground@grp>=2) & F R1@q4"
objective:
  suffix_weight: 1
  lasso: accepting
