# mixed corpus mission 49: robot-reach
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
    - [q0, q1, 1]
    - [q0, q3, 2]
    - [q0, q4, 1.5]
    - [q0, q5, 1]
    - [q0, q6, 2]
    - [q0, q8, 1]
    - [q1, q10, 2]
    - [q1, q2, 1]
    - [q10, q11, 2]
    - [q11, q8, 2]
    - [q2, q8, 2]
    - [q3, q7, 2]
    - [q4, q9, 1]
    - [q5, q11, 1.5]
    - [q9, q2, 1.5]
  groups:
    grp: [q10, q4]
classes:
  drone:
    edges:
      - [q10, q11, 2]
      - [q9, q10, 2]
    cost_factor: 0.75
  cart:
    regions: [q0, q1, q2, q3, q4, q6, q7, q8, q9, q10, q11]
    edges:
      - [q9, q11]
      - [q6, q9, 0.5]
    cost_factor: 1.5
robots:
  - {name: R1, start: q9, class: drone}
  - {name: R2, start: q10}
task: "F (R1@q6 & X R1@q9)"
objective:
  suffix_weight: 1
  lasso: free
