# mixed corpus mission 90: response
environment:
  regions:
    - c00
    - c10
    - c20
    - c30
    - c01
    - c11
    - c21
    - c31
    - c02
    - c12
    - c22
    - c32
  edges:
    - [c00, c10, 1.5]
    - [c00, c01, 1]
    - [c10, c20, 1]
    - [c10, c11, 1.5]
    - [c20, c30, 2]
    - [c20, c21, 2]
    - [c30, c31, 2]
    - [c01, c11, 2]
    - [c01, c02, 1]
    - [c11, c21, 1.5]
    - [c11, c12, 1]
    - [c21, c31, 1]
    - [c21, c22, 1.5]
    - [c31, c32, 1.5]
    - [c02, c12, 1.5]
    - [c12, c22, 2]
    - [c22, c32, 2]
  groups:
    grp: [c11, c22]
classes:
  cart:
    regions: [c00, c10, c20, c30, c01, c11, c21, c31, c02, c32]
    edges:
      - [c10, c20, 0.5]
robots:
  - {name: R1, start: c32}
  - {name: R2, start: c31, class: cart}
task: "G (R2@c01 -> F default@c20) & G F R2@c01"
objective:
  suffix_weight: 0.5
  lasso: accepting
