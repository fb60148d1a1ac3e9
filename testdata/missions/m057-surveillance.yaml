# corpus mission 57: surveillance
environment:
  regions:
    - r0
    - {name: r1, stay: false}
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
  - {name: R1, start: r0}
  - {name: R2, start: r2}
  - {name: R3, start: r7}
task: "G F r4 & G F r1"
objective:
  suffix_weight: 1
  lasso: free
