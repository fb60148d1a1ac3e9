# mixed corpus mission 80: robot-reach
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
    - {name: r5, stay: false}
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
    grp: [r0, r4, r5]
classes:
  ground:
    regions: [r0, r1, r2, r4, r5, r6, r7, r8, r9]
robots:
  - {name: R1, start: r5}
task: "F (R1@r2 & X R1@r5)"
objective:
  suffix_weight: 1
  lasso: free
