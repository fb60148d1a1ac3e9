# mixed corpus mission 52: response
environment:
  regions:
    - c00
    - c10
    - c20
    - c30
    - c01
    - c11
    - c21
    - c31
  edges:
    - [c00, c10]
    - [c00, c01]
    - [c10, c20]
    - [c10, c11]
    - [c20, c30]
    - [c20, c21]
    - [c30, c31]
    - [c01, c11]
    - [c11, c21]
    - [c21, c31]
  groups:
    grp: [c01, c21]
classes:
  drone:
    edges:
      - [c10, c11, 0.5]
      - [c10, c21]
    cost_factor: 0.75
  ground:
    cost_factor: 0.5
robots:
  - {name: R1, start: c10, class: drone}
  - {name: R2, start: c20}
  - {name: R3, start: c21}
task: "G (R2@c20 -> F default@c01) & G F R2@c20"
objective:
  suffix_weight: 2
  lasso: accepting
