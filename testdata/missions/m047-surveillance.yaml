# corpus mission 47: surveillance
environment:
  regions:
    - c00
    - c10
    - c01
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
  - {name: R1, start: c12}
  - {name: R2, start: c02}
task: "G F c02 & G F c00"
objective:
  suffix_weight: 1
  lasso: accepting
