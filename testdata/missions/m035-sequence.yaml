# corpus mission 35: sequence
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
  - {name: R2, start: r3}
task: "F(r1 & F(r4 & F r2))"
objective:
  suffix_weight: 1
  lasso: free
