# corpus mission 54: sequence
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
task: "F(c01 & F(c00 & F c11))"
objective:
  suffix_weight: 3
  lasso: free
