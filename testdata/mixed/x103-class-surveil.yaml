# mixed corpus mission 103: class-surveil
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
    - [q1, q3]
    - [q1, q5]
    - [q3, q2]
    - [q3, q4]
    - [q5, q6]
    - [q6, q7]
  groups:
    grp: [q1, q2]
classes:
  ground:
    regions: [q0, q1, q3, q4, q5, q6, q7]
robots:
  - {name: R1, start: q1, class: ground}
  - {name: R2, start: q6}
task: "G F default@q3 & G F default@q7"
objective:
  suffix_weight: 2
  lasso: free
