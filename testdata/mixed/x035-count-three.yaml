# mixed corpus mission 35: count-three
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
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r5]
    - [r5, r6]
    - [r6, r7]
    - [r7, r0]
  groups:
    grp: [r4, r0]
robots:
  - {name: R1, start: r2}
  - {name: R2, start: r0}
  - {name: R3, start: r7}
task: "F (grp>=3) | G F R3@r2"
objective:
  suffix_weight: 2
  lasso: accepting
