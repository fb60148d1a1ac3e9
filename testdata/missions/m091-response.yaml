# corpus mission 91: response
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
    - r5
    - r6
  edges:
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r5]
    - [r5, r6]
    - [r6, r0]
robots:
  - {name: R1, start: r0}
task: "G(r5 -> F r3) & G F r5"
objective:
  suffix_weight: 2
  lasso: free
