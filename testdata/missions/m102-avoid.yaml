# corpus mission 102: avoid
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
  edges:
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r0]
robots:
  - {name: R1, start: r4}
  - {name: R2, start: r1}
task: "G !r4 & F r4"
objective:
  suffix_weight: 1
  lasso: free
