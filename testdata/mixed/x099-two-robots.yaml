# mixed corpus mission 99: two-robots
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
  edges:
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r0]
  groups:
    grp: [r4, r3]
classes:
  cart:
    regions: [r0, r2, r3]
robots:
  - {name: R1, start: r2, class: cart}
  - {name: R2, start: r0, class: cart}
task: "G F R1@r4 & G F R2@r2"
objective:
  suffix_weight: 0.5
  lasso: free
