# mixed corpus mission 46: count-class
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
  groups:
    grp: [r0, r2, r5]
classes:
  ground:
    regions: [r0, r1, r2, r4, r5]
    edges:
      - [r1, r4, 2]
    cost_factor: 1.25
robots:
  - {name: R1, start: r0}
  - {name: R2, start: r1}
  - {name: R3, start: r5}
task: "G F default@grp>=1 & F r0>=1"
objective:
  suffix_weight: 1
  lasso: free
