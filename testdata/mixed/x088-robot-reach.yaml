# mixed corpus mission 88: robot-reach
environment:
  regions:
    - c00
    - c10
    - c01
    - c11
    - c02
    - c12
  edges:
    - [c00, c10, 2]
    - [c00, c01, 1]
    - [c10, c11, 1.5]
    - [c01, c11, 2]
    - [c01, c02, 1]
    - [c11, c12, 1]
    - [c02, c12, 1.5]
  groups:
    grp: [c00, c12]
robots:
  - {name: R1, start: c02}
  - {name: R2, start: c00}
  - {name: R3, start: c01}
task: "F (R2@c01 & X R2@c10)"
objective:
  suffix_weight: 1
  lasso: free
