# corpus mission 15: until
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
  - {name: R1, start: c11}
task: "!c10 U c01"
objective:
  suffix_weight: 1
  lasso: free
