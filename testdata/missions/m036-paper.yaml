# corpus mission 36: paper
environment:
  regions:
    - c00
    - c10
    - {name: c01, stay: false}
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
  - {name: R2, start: c01}
task: "F(c01 & c10 & G F(c12 & c00 & F(c02 & c00))) & G !c11"
objective:
  suffix_weight: 3
  lasso: free
