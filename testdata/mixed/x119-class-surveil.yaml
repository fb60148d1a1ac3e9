# mixed corpus mission 119: class-surveil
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
    - [q0, q4]
    - [q0, q5]
    - [q1, q2]
    - [q2, q0]
    - [q2, q6]
  groups:
    grp: [q1, q0, q5]
classes:
  drone:
    edges:
      - [q2, q5, 0.5]
      - [q0, q3, 0.5]
    cost_factor: 1.5
robots:
  - {name: R1, start: q6, class: drone}
  - {name: R2, start: q1}
  - {name: R3, start: q0}
task: "G F drone@q0 & G F drone@q2"
objective:
  suffix_weight: 1
  lasso: accepting
