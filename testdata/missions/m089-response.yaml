# corpus mission 89: response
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
  - {name: R1, start: r2}
  - {name: R2, start: r1}
  - {name: R3, start: r0}
  - {name: R4, start: r3}
task: "G(r3 -> F r4) & G F r3"
objective:
  suffix_weight: 1
  lasso: free
