# corpus mission 101: surveillance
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
    - [c00, c01, 1]
    - [c10, c20, 3]
    - [c10, c11, 3]
    - [c20, c21, 2]
    - [c01, c11, 2]
    - [c01, c02, 2]
    - [c11, c21, 2]
    - [c11, c12, 2]
    - [c21, c22, 3]
    - [c02, c12, 1]
    - [c12, c22, 2]
robots:
  - {name: R1, start: c11}
task: "G F c12 & G F c21"
objective:
  suffix_weight: 1
  lasso: accepting
