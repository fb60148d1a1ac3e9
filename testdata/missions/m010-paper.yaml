# corpus mission 10: paper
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
  - {name: R1, start: r0}
  - {name: R2, start: r2}
task: "F(r0 & r2 & G F(r1 & r4 & F(r3 & r4))) & G !r0"
objective:
  suffix_weight: 2
  lasso: accepting
