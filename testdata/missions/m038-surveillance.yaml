# corpus mission 38: surveillance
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
  - {name: R1, start: r1}
  - {name: R2, start: r7}
  - {name: R3, start: r2}
task: "G F r5 & G F r4"
objective:
  suffix_weight: 2
  lasso: free
