# corpus mission 65: together
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
    - r5
  edges:
    - [r0, r1, 1.5]
    - [r1, r2, 3]
    - [r2, r3, 1]
    - [r3, r4, 3]
    - [r4, r5, 1.5]
    - [r5, r0, 3]
robots:
  - {name: R1, start: r0}
  - {name: R2, start: r4}
task: "F(r3 & r0)"
objective:
  suffix_weight: 2
  lasso: accepting
