# corpus mission 67: response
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
    - [c00, c10, 1.5]
    - [c00, c01, 1]
    - [c10, c20, 1.5]
    - [c10, c11, 1]
    - [c20, c30, 1.5]
    - [c20, c21, 1.5]
    - [c30, c31, 1]
    - [c01, c11, 2]
    - [c11, c21, 2]
    - [c21, c31, 2]
robots:
  - {name: R1, start: c31}
task: "G(c00 -> F c01) & G F c00"
objective:
  suffix_weight: 1
  lasso: accepting
