# mixed corpus mission 140: two-robots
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
    - [q0, q3]
    - [q0, q6]
    - [q1, q2]
    - [q2, q5]
    - [q3, q1]
    - [q3, q4]
  groups:
    grp: [q0, q4]
classes:
  ground:
    regions: [q0, q2, q3, q4, q5, q6]
robots:
  - {name: R1, start: q2, class: ground}
  - {name: R2, start: q4}
  - {name: R3, start: q6, class: ground}
  - {name: R4, start: q5, class: ground}
task: "G F R1@q0 & G F R2@q1"
objective:
  suffix_weight: 2
  lasso: free
