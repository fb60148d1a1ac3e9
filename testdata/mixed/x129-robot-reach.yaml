# mixed corpus mission 129: robot-reach
environment:
  regions:
    - {name: c00, stay: false}
    - c10
    - c20
    - c01
    - c11
    - c21
  edges:
    - [c00, c10, 1.5]
    - [c00, c01, 1.5]
    - [c10, c20, 1.5]
    - [c10, c11, 1.5]
    - [c20, c21, 2]
    - [c01, c11, 1.5]
    - [c11, c21, 1.5]
  groups:
    grp: [c01, c21]
classes:
  cart:
    regions: [c00, c10, c20, c11, c21]
    edges:
      - [c00, c11, 2]
    cost_factor: 1.5
  ground:
    regions: [c00, c10, c20, c01, c21]
robots:
  - {name: R1, start: c10, class: cart}
task: "F (R1@c20 & X R1@c21)"
objective:
  suffix_weight: 0.5
  lasso: free
