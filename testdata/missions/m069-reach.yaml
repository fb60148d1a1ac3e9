# corpus mission 69: reach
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
task: "F c10"
objective:
  suffix_weight: 1
  lasso: free
