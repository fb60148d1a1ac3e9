# corpus mission 43: surveillance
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
    - [r0, r1, 1.5]
    - [r1, r2, 1]
    - [r2, r3, 3]
    - [r3, r4, 1]
    - [r4, r5, 1]
    - [r5, r6, 2]
    - [r6, r0, 1]
robots:
  - {name: R1, start: r5}
task: "G F r3 & G F r6"
objective:
  suffix_weight: 3
  lasso: free
