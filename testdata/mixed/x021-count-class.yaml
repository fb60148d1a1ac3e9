# mixed corpus mission 21: count-class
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
    grp: [c00, c21]
classes:
  ground:
    regions: [c00, c20, c01, c11, c21]
    cost_factor: 1.5
  cart:
    regions: [c10, c20, c01, c11, c21]
    cost_factor: 1.5
robots:
  - {name: R1, start: c20}
  - {name: R2, start: c11}
  - {name: R3, start: c00, class: ground}
  - {name: R4, start: c10, class: cart}
task: "G F cart@grp>=1 & F c20>=1"
objective:
  suffix_weight: 1
  lasso: free
