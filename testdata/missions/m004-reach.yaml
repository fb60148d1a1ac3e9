# corpus mission 4: reach
environment:
  regions:
    - c00
    - c10
    - c20
    - c30
    - c01
    - c11
    - c21
    - c31
  edges:
    - [c00, c10]
    - [c00, c01]
    - [c10, c20]
    - [c10, c11]
    - [c20, c30]
    - [c20, c21]
    - [c30, c31]
    - [c01, c11]
    - [c11, c21]
    - [c21, c31]
robots:
  - {name: R1, start: c00}
  - {name: R2, start: c01}
  - {name: R3, start: c11}
task: "F c11"
objective:
  suffix_weight: 1
  lasso: free
