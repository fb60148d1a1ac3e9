# mixed corpus mission 1: robot-reach
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
  edges:
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r0]
  groups:
    grp: [r3, r1, r0]
classes:
  ground:
    regions: [r1, r2, r3]
    cost_factor: 2
robots:
  - {name: R1, start: r3}
  - {name: R2, start: r2, class: ground}
task: "F (R2@r0 & X R2@r4)"
objective:
  suffix_weight: 1
  lasso: accepting
