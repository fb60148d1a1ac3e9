# corpus mission 58: surveillance
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
    - r5
    - r6
    - r7
  edges:
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r5]
    - [r5, r6]
    - [r6, r7]
    - [r7, r0]
robots:
  - {name: R1, start: r7}
  - {name: R2, start: r3}
  - {name: R3, start: r4}
task: "G F r5 & G F r3"
objective:
  suffix_weight: 0.5
  lasso: free
