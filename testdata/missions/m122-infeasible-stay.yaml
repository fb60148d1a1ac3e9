# corpus mission 122: infeasible-stay
environment:
  regions:
    - r0
    - r1
    - r2
  edges:
    - [r0, r1]
    - [r1, r2]
    - [r2, r0]
robots:
  - {name: R1, start: r2}
  - {name: R2, start: r0}
  - {name: R3, start: r1}
task: "G F r0 & X X X G !r0"
objective:
  suffix_weight: 1
  lasso: free
