# mixed corpus mission 97: tautology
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
    - [q1, q4]
    - [q2, q3]
    - [q2, q4]
    - [q4, q5]
  groups:
    grp: [q2, q0]
classes:
  drone:
    edges:
      - [q1, q5]
      - [q3, q4, 0.5]
robots:
  - {name: R1, start: q2, class: drone}
  - {name: R2, start: q1, class: drone}
  - {name: R3, start: q4, class: drone}
  - {name: R4, start: q3, class: drone}
task: "G (R1@q2 | !R1@q2) & G F q2 & G F q5"
objective:
  suffix_weight: 1
  lasso: accepting
