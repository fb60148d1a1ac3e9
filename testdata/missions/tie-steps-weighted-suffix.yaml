# Found by the engines property test: the explicit search once took a 7-step cycle where a 6-step one of the same cost exists.
environment:
  regions: [c0_0, c1_0, c2_0, c3_0, c0_1, c1_1, c2_1, c3_1, c0_2, c1_2, c2_2, c3_2]
  edges:
    - [c0_0, c1_0]
    - [c0_0, c0_1]
    - [c1_0, c2_0]
    - [c1_0, c1_1]
    - [c2_0, c3_0]
    - [c2_0, c2_1]
    - [c3_0, c3_1]
    - [c0_1, c1_1]
    - [c0_1, c0_2]
    - [c1_1, c2_1]
    - [c1_1, c1_2]
    - [c2_1, c3_1]
    - [c2_1, c2_2]
    - [c3_1, c3_2]
    - [c0_2, c1_2]
    - [c1_2, c2_2]
    - [c2_2, c3_2]
  groups:
    walls: [c0_1]
robots:
  - {name: r0, start: c0_0}
  - {name: r1, start: c1_0}
task: "G F(c2_2 & c2_0) & G F c1_1"
objective:
  suffix_weight: 0.25
  lasso: free
