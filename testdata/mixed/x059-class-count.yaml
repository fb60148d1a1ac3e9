# mixed corpus mission 59: class-count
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
    grp: [c11, c10]
robots:
  - {name: R1, start: c11}
  - {name: R2, start: c01}
  - {name: R3, start: c00}
task: "G F (default@grp>=2) & F R1@c00"
objective:
  suffix_weight: 0.5
  lasso: accepting
