# mixed corpus mission 30: response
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
    grp: [c12, c01, c11]
robots:
  - {name: R1, start: c10}
  - {name: R2, start: c11}
  - {name: R3, start: c01}
  - {name: R4, start: c02}
task: "G (R1@c00 -> F default@c02) & G F R1@c00"
objective:
  suffix_weight: 1
  lasso: accepting
