# corpus mission 64: avoid
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
  edges:
    - [r0, r1, 2]
    - [r1, r2, 1]
    - [r2, r3, 2]
    - [r3, r4, 2]
    - [r4, r0, 1]
robots:
  - {name: R1, start: r3}
  - {name: R2, start: r2}
  - {name: R3, start: r4}
task: "G !r3 & F r3"
objective:
  suffix_weight: 2
  lasso: free
