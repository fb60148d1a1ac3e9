# corpus mission 79: surveillance
environment:
  regions:
    - c00
    - c10
    - c01
    - c11
  edges:
    - [c00, c10, 1]
    - [c00, c01, 1.5]
    - [c10, c11, 2]
    - [c01, c11, 1]
robots:
  - {name: R1, start: c01}
  - {name: R2, start: c00}
task: "G F c11 & G F c00"
objective:
  suffix_weight: 2
  lasso: free
