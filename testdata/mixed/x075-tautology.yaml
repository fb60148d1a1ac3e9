# mixed corpus mission 75: tautology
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
    - [r0, r1, 2]
    - [r1, r2, 2]
    - [r2, r3, 2]
    - [r3, r4, 1]
    - [r4, r5, 2]
    - [r5, r6, 1]
    - [r6, r7, 1]
    - [r7, r0, 1.5]
  groups:
    grp: [r1, r3, r0]
robots:
  - {name: R1, start: r7}
task: "G (R1@r7 | !R1@r7) & G F r7 & G F r0"
objective:
  suffix_weight: 2
  lasso: free
