# mixed corpus mission 68: together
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
    grp: [r2, r3, r5]
classes:
  ground:
    regions: [r0, r2, r3, r4, r5]
robots:
  - {name: R1, start: r4, class: ground}
  - {name: R2, start: r0}
  - {name: R3, start: r3, class: ground}
task: "F (R1@r5 & default@r4)"
objective:
  suffix_weight: 2
  lasso: free
