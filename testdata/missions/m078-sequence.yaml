# corpus mission 78: sequence
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
    - r5
  edges:
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r5]
    - [r5, r0]
robots:
  - {name: R1, start: r4}
  - {name: R2, start: r5}
  - {name: R3, start: r3}
  - {name: R4, start: r0}
task: "F(r4 & F(r0 & F r5))"
objective:
  suffix_weight: 2
  lasso: accepting
