# corpus mission 81: paper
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
  - {name: R1, start: r3}
  - {name: R2, start: r1}
task: "F(r1 & r2 & G F(r5 & r4 & F(r0 & r4))) & G !r6"
objective:
  suffix_weight: 2
  lasso: free
