# corpus mission 25: sequence
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
    - r5
    - {name: r6, stay: false}
  edges:
    - [r0, r1, 1.5]
    - [r1, r2, 1]
    - [r2, r3, 2]
    - [r3, r4, 1.5]
    - [r4, r5, 2]
    - [r5, r6, 1]
    - [r6, r0, 3]
robots:
  - {name: R1, start: r3}
  - {name: R2, start: r4}
task: "F(r6 & F(r0 & F r5))"
objective:
  suffix_weight: 1
  lasso: free
