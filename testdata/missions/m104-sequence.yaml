# corpus mission 104: sequence
environment:
  regions:
    - r0
    - r1
    - r2
    - {name: r3, stay: false}
    - r4
    - r5
    - r6
  edges:
    - [r0, r1, 2]
    - [r1, r2, 3]
    - [r2, r3, 1.5]
    - [r3, r4, 2]
    - [r4, r5, 2]
    - [r5, r6, 2]
    - [r6, r0, 1.5]
robots:
  - {name: R1, start: r6}
  - {name: R2, start: r4}
task: "F(r0 & F(r1 & F r2))"
objective:
  suffix_weight: 1
  lasso: accepting
