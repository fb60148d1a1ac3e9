# corpus mission 121: full
environment:
  regions:
    - s0
    - s1
  edges:
    - [s0, s1]
robots:
  - {name: R1, start: s1}
  - {name: R2, start: s0}
task: "F(s0 & X s1)"
objective:
  suffix_weight: 1
  lasso: free
