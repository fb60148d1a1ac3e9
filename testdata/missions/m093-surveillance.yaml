# corpus mission 93: surveillance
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
task: "G F r3 & G F r5"
objective:
  suffix_weight: 1
  lasso: free
