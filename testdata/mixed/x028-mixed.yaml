# mixed corpus mission 28: mixed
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
    grp: [r5, r0]
classes:
  cart:
    regions: [r0, r1, r2, r4, r5]
robots:
  - {name: R1, start: r5}
  - {name: R2, start: r4, class: cart}
task: "F R1@r2 & G F cart@r3 & G !r1"
objective:
  suffix_weight: 0.5
  lasso: free
