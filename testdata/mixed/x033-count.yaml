# mixed corpus mission 33: count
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
    - [r1, r2, 1.5]
    - [r2, r3, 1.5]
    - [r3, r4, 2]
    - [r4, r5, 2]
    - [r5, r6, 2]
    - [r6, r0, 1]
  groups:
    grp: [r3, r0]
robots:
  - {name: R1, start: r1}
  - {name: R2, start: r0}
  - {name: R3, start: r4}
task: "F (grp>=2) & G F r0"
objective:
  suffix_weight: 2
  lasso: free
