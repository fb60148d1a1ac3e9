# mixed corpus mission 132: tautology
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
    grp: [r0, r4, r6]
robots:
  - {name: R1, start: r2}
  - {name: R2, start: r0}
  - {name: R3, start: r4}
  - {name: R4, start: r1}
task: "G (R4@r3 | !R4@r3) & G F r3 & G F r4"
objective:
  suffix_weight: 1
  lasso: free
