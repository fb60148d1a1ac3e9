# mixed corpus mission 148: robot-reach
environment:
  regions:
    - c00
    - c10
    - c01
    - c11
  edges:
    - [c00, c10, 1.5]
    - [c00, c01, 2]
    - [c10, c11, 2]
    - [c01, c11, 1]
  groups:
    grp: [c11, c00, c01]
classes:
  cart:
    regions: [c10, c01, c11]
    edges:
      - [c10, c11, 2]
    cost_factor: 2
robots:
  - {name: R1, start: c10}
  - {name: R2, start: c11, class: cart}
task: "F (R2@c00 & X R2@c10)"
objective:
  suffix_weight: 1
  lasso: accepting
