# mixed corpus mission 107: robot-surveil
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
    - [q0, q3]
    - [q1, q2]
    - [q2, q0]
    - [q2, q5]
    - [q3, q4]
    - [q5, q4]
  groups:
    grp: [q2, q1]
classes:
  drone:
    edges:
      - [q3, q5, 0.5]
      - [q0, q2, 0.5]
robots:
  - {name: R1, start: q0}
  - {name: R2, start: q2}
task: "G F R1@q5 & G F q0"
objective:
  suffix_weight: 1
  lasso: accepting
