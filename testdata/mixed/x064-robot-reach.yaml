# mixed corpus mission 64: robot-reach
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
    grp: [c21, c12, c10]
robots:
  - {name: R1, start: c20}
  - {name: R2, start: c12}
task: "F (R1@c00 & X R1@c11)"
objective:
  suffix_weight: 1
  lasso: accepting
