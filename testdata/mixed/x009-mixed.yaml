# mixed corpus mission 9: mixed
environment:
  regions:
    - c00
    - c10
    - c01
    - c11
    - c02
    - {name: c12, stay: false}
  edges:
    - [c00, c10, 1.5]
    - [c00, c01, 1.5]
    - [c10, c11, 1.5]
    - [c01, c11, 1.5]
    - [c01, c02, 1.5]
    - [c11, c12, 1]
    - [c02, c12, 1]
  groups:
    grp: [c12, c11]
classes:
  ground:
    regions: [c10, c01, c11, c02]
    cost_factor: 2
robots:
  - {name: R1, start: c02, class: ground}
task: "F R1@c00 & G F ground@c12 & G !c10"
objective:
  suffix_weight: 2
  lasso: free
