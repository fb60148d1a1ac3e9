# mixed corpus mission 108: robot-reach
environment:
  regions:
    - c00
    - c10
    - c20
    - c01
    - c11
    - c21
    - c02
    - c12
    - c22
  edges:
    - [c00, c10]
    - [c00, c01]
    - [c10, c20]
    - [c10, c11]
    - [c20, c21]
    - [c01, c11]
    - [c01, c02]
    - [c11, c21]
    - [c11, c12]
    - [c21, c22]
    - [c02, c12]
    - [c12, c22]
  groups:
    grp: [c20, c01, c21]
classes:
  ground:
    regions: [c00, c10, c11, c21, c02, c12, c22]
    cost_factor: 0.5
robots:
  - {name: R1, start: c21, class: ground}
  - {name: R2, start: c11, class: ground}
  - {name: R3, start: c00, class: ground}
task: "F (R3@c01 & X R3@c00)"
objective:
  suffix_weight: 1
  lasso: accepting
