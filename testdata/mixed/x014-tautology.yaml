# mixed corpus mission 14: tautology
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
    grp: [c21, c11]
classes:
  ground:
    regions: [c00, c20, c30, c11, c21, c31]
    edges:
      - [c00, c31, 2]
    cost_factor: 0.75
robots:
  - {name: R1, start: c11}
task: "G (R1@c11 | !R1@c11) & G F c11 & G F c21"
objective:
  suffix_weight: 1
  lasso: free
