# corpus mission 99: avoid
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
  - {name: R1, start: r2}
  - {name: R2, start: r1}
  - {name: R3, start: r4}
task: "G !r1 & F r1"
objective:
  suffix_weight: 1
  lasso: free
