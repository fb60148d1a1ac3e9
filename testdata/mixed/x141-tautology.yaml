# mixed corpus mission 141: tautology
environment:
  regions:
    - c00
    - c10
    - c20
    - c01
    - c11
    - c21
  edges:
    - [c00, c10]
    - [c00, c01]
    - [c10, c20]
    - [c10, c11]
    - [c20, c21]
    - [c01, c11]
    - [c11, c21]
  groups:
    grp: [c20, c21, c00]
robots:
  - {name: R1, start: c10}
task: "G (R1@c11 | !R1@c11) & G F c11 & G F c20"
objective:
  suffix_weight: 1
  lasso: free
