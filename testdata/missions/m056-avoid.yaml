# corpus mission 56: avoid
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
robots:
  - {name: R1, start: c10}
  - {name: R2, start: c12}
  - {name: R3, start: c11}
task: "G !c10 & F c11"
objective:
  suffix_weight: 1
  lasso: accepting
