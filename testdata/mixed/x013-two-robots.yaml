# mixed corpus mission 13: two-robots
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
    grp: [c12, c00]
classes:
  cart:
    cost_factor: 1
  ground:
    edges:
      - [c20, c01]
      - [c10, c12]
    cost_factor: 1.25
robots:
  - {name: R1, start: c22}
  - {name: R2, start: c11}
  - {name: R3, start: c21, class: ground}
task: "G F R1@c02 & G F R2@c21"
objective:
  suffix_weight: 0.5
  lasso: free
