# corpus mission 45: avoid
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
  - {name: R1, start: c00}
  - {name: R2, start: c02}
task: "G !c12 & F c02"
objective:
  suffix_weight: 2
  lasso: free
