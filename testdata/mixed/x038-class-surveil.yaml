# mixed corpus mission 38: class-surveil
environment:
  regions:
    - c00
    - c10
    - c20
    - c30
    - {name: c01, stay: false}
    - c11
    - c21
    - c31
    - c02
    - c12
    - c22
    - c32
    - c03
    - c13
    - c23
    - c33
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
    - [c02, c03]
    - [c12, c22]
    - [c12, c13]
    - [c22, c32]
    - [c22, c23]
    - [c32, c33]
    - [c03, c13]
    - [c13, c23]
    - [c23, c33]
  groups:
    grp: [c33, c23, c12]
classes:
  cart:
    regions: [c00, c10, c20, c30, c01, c11, c21, c02, c12, c22, c32, c03, c13, c23, c33]
    cost_factor: 0.75
robots:
  - {name: R1, start: c23, class: cart}
task: "G F cart@c23 & G F cart@c00"
objective:
  suffix_weight: 1
  lasso: free
