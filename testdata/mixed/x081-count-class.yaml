# mixed corpus mission 81: count-class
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
    grp: [c20, c01]
classes:
  cart:
    regions: [c00, c10, c20, c01]
    cost_factor: 1.25
  ground:
    regions: [c10, c20, c01, c11, c21]
    edges:
      - [c20, c01]
robots:
  - {name: R1, start: c10, class: cart}
  - {name: R2, start: c20, class: cart}
task: "G F cart@grp>=1 & F c01>=1"
objective:
  suffix_weight: 2
  lasso: accepting
