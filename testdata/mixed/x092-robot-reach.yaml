# mixed corpus mission 92: robot-reach
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
    - r5
    - r6
  edges:
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r5]
    - [r5, r6]
    - [r6, r0]
  groups:
    grp: [r3, r4]
classes:
  ground:
    regions: [r0, r1, r2, r3, r5, r6]
    cost_factor: 2
robots:
  - {name: R1, start: r1, class: ground}
  - {name: R2, start: r2}
  - {name: R3, start: r0, class: ground}
  - {name: R4, start: r4}
task: "F (R1@r2 & X R1@r3)"
objective:
  suffix_weight: 1
  lasso: accepting
