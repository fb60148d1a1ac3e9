# mixed corpus mission 32: tautology
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
    - r5
  edges:
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r5]
    - [r5, r0]
  groups:
    grp: [r1, r2]
robots:
  - {name: R1, start: r3}
  - {name: R2, start: r1}
  - {name: R3, start: r4}
  - {name: R4, start: r5}
task: "G (R4@r1 | !R4@r1) & G F r1 & G F r0"
objective:
  suffix_weight: 1
  lasso: accepting
