# mixed corpus mission 2: mixed
environment:
  regions:
    - c00
    - c10
    - c01
    - c11
    - {name: c02, stay: false}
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
    grp: [c10, c01, c12]
classes:
  ground:
    regions: [c00, c01, c02, c12]
    cost_factor: 0.5
robots:
  - {name: R1, start: c01}
  - {name: R2, start: c00, class: ground}
  - {name: R3, start: c02, class: ground}
  - {name: R4, start: c12}
task: "F R2@c00 & G F ground@c02 & G !c01"
objective:
  suffix_weight: 1
  lasso: free
