# mixed corpus mission 67: count
environment:
  regions:
    - c00
    - c10
    - c20
    - c01
    - c11
    - c21
  edges:
    - [c00, c10, 2]
    - [c00, c01, 1]
    - [c10, c20, 1]
    - [c10, c11, 2]
    - [c20, c21, 1]
    - [c01, c11, 1]
    - [c11, c21, 2]
  groups:
    grp: [c00, c20, c21]
classes:
  cart:
    regions: [c10, c20, c11, c21]
    edges:
      - [c20, c11]
      - [c10, c11, 0.5]
    cost_factor: 1.5
  ground:
    regions: [c00, c10, c01, c11, c21]
robots:
  - {name: R1, start: c10, class: ground}
  - {name: R2, start: c21, class: ground}
  - {name: R3, start: c11, class: cart}
task: "F (grp>=2) & G F c10"
objective:
  suffix_weight: 1
  lasso: free
