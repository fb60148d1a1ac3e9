# mixed corpus mission 56: tautology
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
    grp: [r3, r0]
classes:
  drone:
    edges:
      - [r3, r8]
      - [r0, r9, 2]
robots:
  - {name: R1, start: r4, class: drone}
task: "G (R1@r5 | !R1@r5) & G F r5 & G F r2"
objective:
  suffix_weight: 1
  lasso: free
