# mixed corpus mission 76: count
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
    grp: [r2, r0]
classes:
  ground:
    regions: [r1, r2, r4, r5]
    cost_factor: 1.5
robots:
  - {name: R1, start: r2}
  - {name: R2, start: r4}
task: "F (grp>=2) & G F r2"
objective:
  suffix_weight: 0.5
  lasso: free
