# corpus mission 30: avoid
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
  edges:
    - [r0, r1, 1]
    - [r1, r2, 1]
    - [r2, r3, 1.5]
    - [r3, r4, 3]
    - [r4, r0, 2]
robots:
  - {name: R1, start: r2}
task: "G !r3 & F r3"
objective:
  suffix_weight: 1
  lasso: free
