# corpus mission 118: infeasible-or-not-unreachable
environment:
  regions:
    - a0
    - a1
    - a2
    - b0
    - b1
  edges:
    - [a0, a1]
    - [a1, a2]
    - [b0, b1]
robots:
  - {name: R1, start: b0}
task: "G F b0"
objective:
  suffix_weight: 1
  lasso: free
