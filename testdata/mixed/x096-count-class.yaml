# mixed corpus mission 96: count-class
environment:
  regions:
    - c00
    - c10
    - c20
    - c30
    - c01
    - c11
    - c21
    - c31
  edges:
    - [c00, c10]
    - [c00, c01]
    - [c10, c20]
    - [c10, c11]
    - [c20, c30]
    - [c20, c21]
    - [c30, c31]
    - [c01, c11]
    - [c11, c21]
    - [c21, c31]
  groups:
    grp: [c31, c20]
classes:
  drone:
    edges:
      - [c20, c11, 2]
robots:
  - {name: R1, start: c30, class: drone}
  - {name: R2, start: c31}
  - {name: R3, start: c00}
task: "G F default@grp>=1 & F c01>=1"
objective:
  suffix_weight: 1
  lasso: accepting
