# mixed corpus mission 39: two-robots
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
    grp: [r2, r6, r0]
classes:
  ground:
    regions: [r0, r1, r2, r3, r6]
robots:
  - {name: R1, start: r2, class: ground}
  - {name: R2, start: r4}
task: "G F R1@r0 & G F R2@r1"
objective:
  suffix_weight: 1
  lasso: accepting
