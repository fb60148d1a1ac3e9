# mixed corpus mission 69: robot-until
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
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r5]
    - [r5, r6]
    - [r6, r0]
  groups:
    grp: [r0, r2, r6]
classes:
  ground:
    cost_factor: 1
robots:
  - {name: R1, start: r4, class: ground}
  - {name: R2, start: r6, class: ground}
task: "!R1@r6 U r0"
objective:
  suffix_weight: 2
  lasso: free
