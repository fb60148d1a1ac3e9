# mixed corpus mission 147: robot-reach
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
  edges:
    - [r0, r1, 1.5]
    - [r1, r2, 2]
    - [r2, r3, 1.5]
    - [r3, r4, 1]
    - [r4, r0, 1.5]
  groups:
    grp: [r4, r3, r1]
classes:
  ground:
    regions: [r0, r1, r2]
    edges:
      - [r0, r2, 2]
      - [r0, r1, 0.5]
  cart:
    regions: [r0, r1, r2, r3]
robots:
  - {name: R1, start: r4}
task: "F (R1@r2 & X R1@r4)"
objective:
  suffix_weight: 1
  lasso: free
