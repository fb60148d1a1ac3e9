# mixed corpus mission 82: count-three
environment:
  regions:
    - c00
    - c10
    - {name: c20, stay: false}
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
    grp: [c11, c20]
robots:
  - {name: R1, start: c21}
  - {name: R2, start: c30}
  - {name: R3, start: c11}
task: "F (grp>=3) | G F R3@c01"
objective:
  suffix_weight: 1
  lasso: accepting
