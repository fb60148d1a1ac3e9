# mixed corpus mission 130: count-surveil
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
    grp: [c11, c10, c20]
classes:
  cart:
    regions: [c20, c30, c01, c11, c21, c31]
robots:
  - {name: R1, start: c30}
  - {name: R2, start: c11, class: cart}
  - {name: R3, start: c31}
task: "G F (grp>=2) & G !(R3@c20)"
objective:
  suffix_weight: 1
  lasso: accepting
