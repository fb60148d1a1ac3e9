# mixed corpus mission 134: tautology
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
  groups:
    grp: [c30, c20, c01]
classes:
  cart:
    regions: [c00, c10, c30, c01, c21, c31]
    cost_factor: 1.25
robots:
  - {name: R1, start: c10}
  - {name: R2, start: c31}
task: "G (R2@c00 | !R2@c00) & G F c00 & G F c31"
objective:
  suffix_weight: 2
  lasso: free
