# corpus mission 112: groups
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
    - [c00, c10]
    - [c00, c01]
    - [c10, c20]
    - [c10, c11]
    - [c20, c21]
    - [c01, c11]
    - [c01, c02]
    - [c11, c21]
    - [c11, c12]
    - [c21, c22]
    - [c02, c12]
    - [c12, c22]
  groups:
    goal: [c21, c01]
    obstacles: [c10, c20]
robots:
  - {name: R1, start: c11}
  - {name: R2, start: c12}
task: "G F goal & G !obstacles"
objective:
  suffix_weight: 1
  lasso: free
