# corpus mission 59: together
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
  - {name: R2, start: r0}
task: "F(r0 & r1)"
objective:
  suffix_weight: 1
  lasso: accepting
