# corpus mission 3: avoid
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
    - [r3, r4, 3]
    - [r4, r5, 1.5]
    - [r5, r6, 2]
    - [r6, r7, 1.5]
    - [r7, r0, 1.5]
robots:
  - {name: R1, start: r5}
  - {name: R2, start: r0}
task: "G !r1 & F r3"
objective:
  suffix_weight: 2
  lasso: free
