# mixed corpus mission 152: infeasible-empty-class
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
    grp: [c00, c10]
classes:
  cart:
    cost_factor: 1
robots:
  - {name: R1, start: c00}
task: "G F cart@c00"
objective:
  suffix_weight: 1
  lasso: free
