# mixed corpus mission 128: together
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
  edges:
    - [r0, r1, 1.5]
    - [r1, r2, 1]
    - [r2, r3, 1]
    - [r3, r4, 2]
    - [r4, r5, 1]
    - [r5, r6, 1]
    - [r6, r7, 1.5]
    - [r7, r0, 1]
  groups:
    grp: [r3, r7, r6]
robots:
  - {name: R1, start: r4}
  - {name: R2, start: r6}
task: "F (R1@r0 & default@r4)"
objective:
  suffix_weight: 1
  lasso: free
