# mixed corpus mission 29: count-avoid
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
    grp: [c10, c20]
classes:
  ground:
    regions: [c00, c10, c20, c01, c11]
    cost_factor: 1.25
robots:
  - {name: R1, start: c11}
  - {name: R2, start: c01}
task: "G !(grp>=2) & G F c01 & G F c21"
objective:
  suffix_weight: 0.5
  lasso: accepting
