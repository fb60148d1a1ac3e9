# corpus mission 27: together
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
    - [c00, c10, 3]
    - [c00, c01, 2]
    - [c10, c20, 2]
    - [c10, c11, 3]
    - [c20, c30, 3]
    - [c20, c21, 1.5]
    - [c30, c31, 1]
    - [c01, c11, 1.5]
    - [c11, c21, 3]
    - [c21, c31, 1]
robots:
  - {name: R1, start: c31}
  - {name: R2, start: c20}
task: "F(c21 & c01)"
objective:
  suffix_weight: 2
  lasso: free
