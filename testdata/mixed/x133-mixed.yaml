# mixed corpus mission 133: mixed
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
    grp: [c01, c10, c21]
classes:
  cart:
    regions: [c00, c10, c20, c11, c21]
    cost_factor: 0.5
  ground:
    regions: [c00, c10, c20, c01, c21]
    cost_factor: 2
robots:
  - {name: R1, start: c01, class: ground}
  - {name: R2, start: c11}
  - {name: R3, start: c21, class: cart}
  - {name: R4, start: c10, class: cart}
task: "F R3@c01 & G F cart@c00 & G !c20"
objective:
  suffix_weight: 1
  lasso: free
