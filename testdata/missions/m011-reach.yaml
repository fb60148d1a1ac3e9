# corpus mission 11: reach
environment:
  regions:
    - c00
    - c10
    - c20
    - c01
    - c11
    - c21
    - c02
    - c12
    - c22
  edges:
    - [c00, c10, 2]
    - [c00, c01, 3]
    - [c10, c20, 1.5]
    - [c10, c11, 3]
    - [c20, c21, 1.5]
    - [c01, c11, 2]
    - [c01, c02, 1.5]
    - [c11, c21, 2]
    - [c11, c12, 1]
    - [c21, c22, 2]
    - [c02, c12, 3]
    - [c12, c22, 1]
robots:
  - {name: R1, start: c00}
  - {name: R2, start: c20}
task: "F c00"
objective:
  suffix_weight: 2
  lasso: free
