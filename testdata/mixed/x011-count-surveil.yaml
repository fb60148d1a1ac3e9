# mixed corpus mission 11: count-surveil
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
    grp: [c02, c20, c22]
classes:
  cart:
    edges:
      - [c02, c22]
      - [c00, c22, 2]
    cost_factor: 1.5
robots:
  - {name: R1, start: c00}
  - {name: R2, start: c11, class: cart}
  - {name: R3, start: c22}
task: "G F (grp>=2) & G !(R3@c01)"
objective:
  suffix_weight: 1
  lasso: accepting
