# mixed corpus mission 151: infeasible-count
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
    grp: [c00, c10, c20]
classes:
  ground:
    regions: [c00, c10, c01, c11]
  drone:
    cost_factor: 0.5
robots:
  - {name: R1, start: c10}
  - {name: R2, start: c00}
task: "F (grp>=3)"
objective:
  suffix_weight: 1
  lasso: free
