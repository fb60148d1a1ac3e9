# mixed corpus mission 149: count-avoid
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
  groups:
    grp: [c21, c00, c01]
classes:
  cart:
    regions: [c00, c10, c01, c11, c21, c02, c12, c22]
    edges:
      - [c01, c21, 2]
      - [c11, c12, 2]
    cost_factor: 1.5
robots:
  - {name: R1, start: c10, class: cart}
  - {name: R2, start: c21}
task: "G !(grp>=2) & G F c10 & G F c22"
objective:
  suffix_weight: 0.5
  lasso: accepting
