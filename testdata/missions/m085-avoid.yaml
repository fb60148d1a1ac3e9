# corpus mission 85: avoid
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
    - [c00, c01, 1]
    - [c10, c20, 3]
    - [c10, c11, 1.5]
    - [c20, c21, 3]
    - [c01, c11, 3]
    - [c01, c02, 1.5]
    - [c11, c21, 3]
    - [c11, c12, 3]
    - [c21, c22, 2]
    - [c02, c12, 1.5]
    - [c12, c22, 1.5]
robots:
  - {name: R1, start: c00}
  - {name: R2, start: c21}
  - {name: R3, start: c22}
task: "G !c00 & F c11"
objective:
  suffix_weight: 1
  lasso: free
