# Found by the engines property test: lifting once kept the robots permuted forever on this cycle.
environment:
  regions: [c0_0, c1_0, c2_0, c3_0, c0_1, c1_1, c2_1, c3_1]
  edges:
    - [c0_0, c1_0]
    - [c0_0, c0_1]
    - [c1_0, c2_0]
    - [c1_0, c1_1]
    - [c2_0, c3_0]
    - [c2_0, c2_1]
    - [c3_0, c3_1]
    - [c0_1, c1_1]
    - [c1_1, c2_1]
    - [c2_1, c3_1]
  groups:
    walls: [c1_0]
robots:
  - {name: r0, start: c0_0}
  - {name: r1, start: c2_0}
  - {name: r2, start: c3_0}
task: "G F(c2_0 & c3_1) & G F c2_1"
objective:
  suffix_weight: 0.25
  lasso: free
