# corpus mission 95: sequence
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
    - [r0, r1, 3]
    - [r1, r2, 2]
    - [r2, r3, 1]
    - [r3, r4, 3]
    - [r4, r5, 3]
    - [r5, r6, 2]
    - [r6, r7, 2]
    - [r7, r0, 3]
robots:
  - {name: R1, start: r4}
task: "F(r0 & F(r2 & F r3))"
objective:
  suffix_weight: 0.5
  lasso: accepting
