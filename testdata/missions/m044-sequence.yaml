# corpus mission 44: sequence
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
  - {name: R1, start: r5}
  - {name: R2, start: r1}
  - {name: R3, start: r4}
task: "F(r5 & F(r3 & F r4))"
objective:
  suffix_weight: 0.5
  lasso: accepting
