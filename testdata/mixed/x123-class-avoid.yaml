# mixed corpus mission 123: class-avoid
environment:
  regions:
    - c00
    - c10
    - c01
    - c11
    - c02
    - c12
  edges:
    - [c00, c10, 2]
    - [c00, c01, 1]
    - [c10, c11, 2]
    - [c01, c11, 1]
    - [c01, c02, 1.5]
    - [c11, c12, 1.5]
    - [c02, c12, 1]
  groups:
    grp: [c02, c12]
classes:
  ground:
    regions: [c01, c11, c02, c12]
    cost_factor: 0.75
robots:
  - {name: R1, start: c00}
  - {name: R2, start: c12, class: ground}
  - {name: R3, start: c02}
task: "G !ground@c02 & F ground@c10"
objective:
  suffix_weight: 1
  lasso: free
