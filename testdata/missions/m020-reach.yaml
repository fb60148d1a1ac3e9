# corpus mission 20: reach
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
    - [c00, c10, 1.5]
    - [c00, c01, 1.5]
    - [c10, c20, 1.5]
    - [c10, c11, 3]
    - [c20, c21, 3]
    - [c01, c11, 3]
    - [c01, c02, 2]
    - [c11, c21, 2]
    - [c11, c12, 2]
    - [c21, c22, 2]
    - [c02, c12, 1.5]
    - [c12, c22, 1]
robots:
  - {name: R1, start: c12}
  - {name: R2, start: c20}
task: "F c12"
objective:
  suffix_weight: 0.5
  lasso: free
