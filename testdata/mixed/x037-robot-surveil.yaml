# mixed corpus mission 37: robot-surveil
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
    grp: [c11, c21]
classes:
  cart:
    regions: [c00, c10, c20, c30, c01, c21, c31, c02, c12, c22, c32]
robots:
  - {name: R1, start: c11}
task: "G F R1@c12 & G F c22"
objective:
  suffix_weight: 1
  lasso: accepting
