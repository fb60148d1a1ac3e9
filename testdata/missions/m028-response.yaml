# corpus mission 28: response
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
  - {name: R2, start: r2}
  - {name: R3, start: r4}
task: "G(r5 -> F r2) & G F r5"
objective:
  suffix_weight: 1
  lasso: accepting
