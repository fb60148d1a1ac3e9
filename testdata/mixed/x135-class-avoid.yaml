# mixed corpus mission 135: class-avoid
environment:
  regions:
    - c00
    - c10
    - c01
    - c11
  edges:
    - [c00, c10]
    - [c00, c01]
    - [c10, c11]
    - [c01, c11]
  groups:
    grp: [c01, c10, c11]
classes:
  cart:
    cost_factor: 1.5
robots:
  - {name: R1, start: c00}
  - {name: R2, start: c01}
  - {name: R3, start: c10}
task: "G !default@c00 & F default@c00"
objective:
  suffix_weight: 1
  lasso: free
