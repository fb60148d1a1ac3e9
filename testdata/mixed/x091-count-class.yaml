# mixed corpus mission 91: count-class
environment:
  regions:
    - c00
    - c10
    - c20
    - {name: c30, stay: false}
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
    grp: [c21, c20, c00]
classes:
  ground:
    regions: [c00, c10, c20, c30, c01, c11, c31]
    edges:
      - [c00, c10]
  cart:
    regions: [c00, c10, c20, c30, c01, c11, c21]
    cost_factor: 0.5
robots:
  - {name: R1, start: c31}
  - {name: R2, start: c20, class: ground}
  - {name: R3, start: c21, class: cart}
task: "G F ground@grp>=1 & F c01>=1"
objective:
  suffix_weight: 1
  lasso: accepting
