# mixed corpus mission 19: robot-until
environment:
  regions:
    - c00
    - c10
    - c20
    - c01
    - c11
    - c21
  edges:
    - [c00, c10]
    - [c00, c01]
    - [c10, c20]
    - [c10, c11]
    - [c20, c21]
    - [c01, c11]
    - [c11, c21]
  groups:
    grp: [c21, c11, c01]
classes:
  cart:
    regions: [c10, c20, c01, c11]
    edges:
      - [c01, c11, 2]
    cost_factor: 2
robots:
  - {name: R1, start: c10, class: cart}
  - {name: R2, start: c00}
task: "!R2@c21 U c00"
objective:
  suffix_weight: 0.5
  lasso: accepting
