# corpus mission 115: infeasible-robots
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
  - {name: R1, start: r3}
task: "F(r0 & r3)"
objective:
  suffix_weight: 1
  lasso: free
