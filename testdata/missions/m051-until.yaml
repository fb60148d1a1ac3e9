# corpus mission 51: until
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
  - {name: R1, start: c11}
  - {name: R2, start: c12}
task: "!c10 U c01"
objective:
  suffix_weight: 2
  lasso: free
