# mixed corpus mission 53: mixed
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
    - [c00, c01, 1.5]
    - [c10, c11, 1]
    - [c01, c11, 2]
    - [c01, c02, 1]
    - [c11, c12, 1]
    - [c02, c12, 1]
  groups:
    grp: [c01, c12, c00]
classes:
  ground:
    regions: [c10, c01, c11, c02, c12]
  cart:
    cost_factor: 1
robots:
  - {name: R1, start: c00, class: cart}
  - {name: R2, start: c11, class: cart}
  - {name: R3, start: c02, class: cart}
  - {name: R4, start: c01, class: ground}
task: "F R3@c01 & G F cart@c02 & G !c11"
objective:
  suffix_weight: 0.5
  lasso: free
