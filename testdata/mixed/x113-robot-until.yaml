# mixed corpus mission 113: robot-until
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
  edges:
    - [r0, r1, 2]
    - [r1, r2, 2]
    - [r2, r3, 2]
    - [r3, r4, 1]
    - [r4, r0, 1.5]
  groups:
    grp: [r4, r2]
robots:
  - {name: R1, start: r2}
  - {name: R2, start: r3}
  - {name: R3, start: r1}
  - {name: R4, start: r4}
task: "!R1@r3 U r4"
objective:
  suffix_weight: 2
  lasso: free
