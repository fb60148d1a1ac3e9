# corpus mission 2: paper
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
  - {name: R1, start: c10}
  - {name: R2, start: c01}
task: "F(c01 & c30 & G F(c20 & c21 & F(c11 & c21))) & G !c00"
objective:
  suffix_weight: 3
  lasso: free
