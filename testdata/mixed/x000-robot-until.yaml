# mixed corpus mission 0: robot-until
environment:
  regions:
    - c00
    - c10
    - c01
    - c11
  edges:
    - [c00, c10]
    - [c00, c01]
    - [c10, c11]
    - [c01, c11]
  groups:
    grp: [c01, c00, c11]
classes:
  cart:
    regions: [c00, c10, c01]
robots:
  - {name: R1, start: c01}
task: "!R1@c00 U c10"
objective:
  suffix_weight: 1
  lasso: accepting
