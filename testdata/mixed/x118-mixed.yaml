# mixed corpus mission 118: mixed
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
    edges:
      - [c00, c02, 2]
      - [c01, c02]
    cost_factor: 2
robots:
  - {name: R1, start: c01}
  - {name: R2, start: c02}
task: "F R1@c11 & G F default@c02 & G !c10"
objective:
  suffix_weight: 1
  lasso: accepting
