# mixed corpus mission 42: two-robots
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
    grp: [c31, c30]
classes:
  cart:
    regions: [c00, c10, c20, c30, c01, c21, c31]
  drone:
    edges:
      - [c10, c11, 0.5]
    cost_factor: 0.75
robots:
  - {name: R1, start: c01, class: cart}
  - {name: R2, start: c31}
  - {name: R3, start: c21}
task: "G F R1@c10 & G F R2@c11"
objective:
  suffix_weight: 1
  lasso: accepting
