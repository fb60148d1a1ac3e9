# corpus mission 12: together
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
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r5]
    - [r5, r6]
    - [r6, r7]
    - [r7, r0]
robots:
  - {name: R1, start: r6}
  - {name: R2, start: r4}
task: "F(r3 & r1)"
objective:
  suffix_weight: 1
  lasso: accepting
