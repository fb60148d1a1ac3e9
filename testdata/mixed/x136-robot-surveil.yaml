# mixed corpus mission 136: robot-surveil
environment:
  regions:
    - c00
    - c10
    - c01
    - c11
    - c02
    - c12
  edges:
    - [c00, c10]
    - [c00, c01]
    - [c10, c11]
    - [c01, c11]
    - [c01, c02]
    - [c11, c12]
    - [c02, c12]
  groups:
    grp: [c01, c10]
classes:
  ground:
    regions: [c00, c10, c01, c02, c12]
    cost_factor: 0.75
robots:
  - {name: R1, start: c00, class: ground}
  - {name: R2, start: c01, class: ground}
  - {name: R3, start: c12}
  - {name: R4, start: c02, class: ground}
task: "G F R3@c10 & G F c11"
objective:
  suffix_weight: 1
  lasso: accepting
