# corpus mission 119: infeasible-or-not-unreachable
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
task: "F b1 & F a2"
objective:
  suffix_weight: 1
  lasso: free
