# corpus mission 86: together
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
    - {name: r5, stay: false}
  edges:
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r5]
    - [r5, r0]
robots:
  - {name: R1, start: r3}
  - {name: R2, start: r5}
  - {name: R3, start: r4}
  - {name: R4, start: r0}
task: "F(r5 & r4)"
objective:
  suffix_weight: 1
  lasso: free
