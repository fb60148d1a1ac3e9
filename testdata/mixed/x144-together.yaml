# mixed corpus mission 144: together
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
    - r5
    - r6
    - r7
    - r8
    - r9
  edges:
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r5]
    - [r5, r6]
    - [r6, r7]
    - [r7, r8]
    - [r8, r9]
    - [r9, r0]
  groups:
    grp: [r8, r2]
classes:
  ground:
    regions: [r0, r1, r2, r3, r4, r5, r6, r7, r8]
    cost_factor: 1.25
  cart:
    regions: [r1, r3, r4, r5, r6, r7, r8, r9]
robots:
  - {name: R1, start: r2, class: ground}
  - {name: R2, start: r5}
task: "F (R1@r2 & ground@r6)"
objective:
  suffix_weight: 1
  lasso: accepting
