# mixed corpus mission 72: robot-reach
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
    grp: [c20, c31, c11]
robots:
  - {name: R1, start: c01}
  - {name: R2, start: c31}
task: "F (R1@c01 & X R1@c11)"
objective:
  suffix_weight: 2
  lasso: free
