# mixed corpus mission 101: tautology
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
    grp: [c20, c21, c11]
classes:
  cart:
    regions: [c00, c20, c01, c21]
    cost_factor: 1.25
robots:
  - {name: R1, start: c11}
  - {name: R2, start: c20, class: cart}
task: "G (R2@c11 | !R2@c11) & G F c11 & G F c01"
objective:
  suffix_weight: 1
  lasso: free
