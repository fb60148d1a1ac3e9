# mixed corpus mission 10: together
environment:
  regions:
    - c00
    - c10
    - c01
    - c11
    - c02
    - c12
  edges:
    - [c00, c10, 1]
    - [c00, c01, 2]
    - [c10, c11, 1.5]
    - [c01, c11, 2]
    - [c01, c02, 1.5]
    - [c11, c12, 1]
    - [c02, c12, 1.5]
  groups:
    grp: [c12, c10]
classes:
  ground:
    regions: [c00, c10, c01, c11]
    cost_factor: 2
robots:
  - {name: R1, start: c01, class: ground}
  - {name: R2, start: c00, class: ground}
task: "F (R1@c12 & ground@c01)"
objective:
  suffix_weight: 1
  lasso: free
