# mixed corpus mission 104: response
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
    grp: [c00, c01]
classes:
  cart:
    regions: [c00, c20, c01, c11, c21, c02, c12]
  ground:
    regions: [c00, c10, c20, c11, c21, c02, c12, c22]
    cost_factor: 0.75
robots:
  - {name: R1, start: c11}
  - {name: R2, start: c20, class: cart}
  - {name: R3, start: c00, class: cart}
task: "G (R3@c12 -> F default@c11) & G F R3@c12"
objective:
  suffix_weight: 1
  lasso: free
