# corpus mission 108: avoid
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
    - [c00, c10, 1]
    - [c00, c01, 3]
    - [c10, c20, 1]
    - [c10, c11, 2]
    - [c20, c21, 1.5]
    - [c01, c11, 1.5]
    - [c01, c02, 3]
    - [c11, c21, 2]
    - [c11, c12, 3]
    - [c21, c22, 1.5]
    - [c02, c12, 1]
    - [c12, c22, 1]
robots:
  - {name: R1, start: c20}
  - {name: R2, start: c12}
task: "G !c12 & F c21"
objective:
  suffix_weight: 0.5
  lasso: free
