# corpus mission 73: surveillance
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
robots:
  - {name: R1, start: c21}
  - {name: R2, start: c00}
task: "G F c00 & G F c10"
objective:
  suffix_weight: 0.5
  lasso: free
