# mixed corpus mission 66: class-surveil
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
    - [c00, c10]
    - [c00, c01]
    - [c10, c20]
    - [c10, c11]
    - [c20, c30]
    - [c20, c21]
    - [c30, c31]
    - [c01, c11]
    - [c01, c02]
    - [c11, c21]
    - [c11, c12]
    - [c21, c31]
    - [c21, c22]
    - [c31, c32]
    - [c02, c12]
    - [c12, c22]
    - [c22, c32]
  groups:
    grp: [c22, c21, c02]
classes:
  cart:
    regions: [c00, c10, c20, c01, c11, c21, c31, c02, c12, c22, c32]
robots:
  - {name: R1, start: c10}
  - {name: R2, start: c01, class: cart}
task: "G F default@c10 & G F default@c12"
objective:
  suffix_weight: 1
  lasso: free
