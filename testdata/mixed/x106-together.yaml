# mixed corpus mission 106: together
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
    - q8
    - q9
    - q10
    - q11
  edges:
    - [q0, q1]
    - [q0, q4]
    - [q0, q5]
    - [q0, q6]
    - [q1, q2]
    - [q1, q7]
    - [q2, q10]
    - [q2, q3]
    - [q2, q7]
    - [q3, q6]
    - [q5, q7]
    - [q6, q11]
    - [q6, q8]
    - [q7, q9]
  groups:
    grp: [q3, q0]
classes:
  drone:
    edges:
      - [q2, q3]
      - [q0, q5, 2]
    cost_factor: 1.5
robots:
  - {name: R1, start: q6}
  - {name: R2, start: q8, class: drone}
task: "F (R1@q7 & default@q3)"
objective:
  suffix_weight: 0.5
  lasso: accepting
