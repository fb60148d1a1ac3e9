# corpus mission 92: avoid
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
robots:
  - {name: R1, start: r1}
  - {name: R2, start: r2}
  - {name: R3, start: r0}
  - {name: R4, start: r3}
task: "G !r4 & F r3"
objective:
  suffix_weight: 1
  lasso: free
