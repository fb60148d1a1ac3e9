# mixed corpus mission 17: class-avoid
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
    - [q0, q2, 2]
    - [q1, q4, 1]
    - [q1, q5, 1]
    - [q2, q3, 2]
    - [q3, q4, 2]
    - [q5, q6, 1.5]
  groups:
    grp: [q2, q5]
classes:
  drone:
    edges:
      - [q0, q1]
      - [q5, q6]
    cost_factor: 0.5
robots:
  - {name: R1, start: q3, class: drone}
  - {name: R2, start: q1}
  - {name: R3, start: q2}
  - {name: R4, start: q0, class: drone}
task: "G !default@q5 & F default@q3"
objective:
  suffix_weight: 1
  lasso: free
