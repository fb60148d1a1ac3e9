# corpus mission 29: surveillance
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
  - {name: R1, start: r5}
  - {name: R2, start: r2}
  - {name: R3, start: r0}
task: "G F r4 & G F r3"
objective:
  suffix_weight: 2
  lasso: free
