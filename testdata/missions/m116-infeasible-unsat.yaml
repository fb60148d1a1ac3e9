# corpus mission 116: infeasible-unsat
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
  - {name: R1, start: r3}
  - {name: R2, start: r4}
task: "G F r1 & G !r1"
objective:
  suffix_weight: 1
  lasso: free
