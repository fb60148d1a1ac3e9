# corpus mission 52: paper
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
    - r5
  edges:
    - [r0, r1, 1]
    - [r1, r2, 2]
    - [r2, r3, 1.5]
    - [r3, r4, 2]
    - [r4, r5, 3]
    - [r5, r0, 2]
robots:
  - {name: R1, start: r3}
  - {name: R2, start: r2}
task: "F(r4 & r3 & G F(r2 & r1 & F(r0 & r1))) & G !r5"
objective:
  suffix_weight: 1
  lasso: free
