# mixed corpus mission 71: count-class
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
    - [r0, r1, 2]
    - [r1, r2, 1]
    - [r2, r3, 1.5]
    - [r3, r4, 2]
    - [r4, r5, 2]
    - [r5, r6, 1.5]
    - [r6, r0, 1.5]
  groups:
    grp: [r1, r0]
robots:
  - {name: R1, start: r5}
  - {name: R2, start: r1}
task: "G F default@grp>=1 & F r3>=1"
objective:
  suffix_weight: 0.5
  lasso: free
