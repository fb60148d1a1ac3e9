# mixed corpus mission 78: two-robots
environment:
  regions:
    - c00
    - c10
    - c01
    - c11
    - c02
    - c12
  edges:
    - [c00, c10, 1]
    - [c00, c01, 1]
    - [c10, c11, 2]
    - [c01, c11, 1]
    - [c01, c02, 1]
    - [c11, c12, 1]
    - [c02, c12, 1.5]
  groups:
    grp: [c02, c01, c12]
classes:
  cart:
    regions: [c00, c10, c11, c02, c12]
    cost_factor: 1.5
robots:
  - {name: R1, start: c02, class: cart}
  - {name: R2, start: c11, class: cart}
  - {name: R3, start: c00, class: cart}
  - {name: R4, start: c10}
task: "G F R1@c01 & G F R2@c02"
objective:
  suffix_weight: 1
  lasso: free
