# corpus mission 61: surveillance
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
  - {name: R1, start: r5}
  - {name: R2, start: r3}
task: "G F r1 & G F r7"
objective:
  suffix_weight: 1
  lasso: free
