# corpus mission 31: avoid
environment:
  regions:
    - c00
    - c10
    - c01
    - c11
  edges:
    - [c00, c10]
    - [c00, c01]
    - [c10, c11]
    - [c01, c11]
robots:
  - {name: R1, start: c00}
  - {name: R2, start: c10}
  - {name: R3, start: c11}
task: "G !c01 & F c10"
objective:
  suffix_weight: 2
  lasso: free
