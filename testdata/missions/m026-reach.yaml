# corpus mission 26: reach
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
  - {name: R1, start: c10}
  - {name: R2, start: c00}
task: "F c00"
objective:
  suffix_weight: 1
  lasso: free
