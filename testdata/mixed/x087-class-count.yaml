# mixed corpus mission 87: class-count
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
    - r5
  edges:
    - [r0, r1, 1.5]
    - [r1, r2, 1.5]
    - [r2, r3, 2]
    - [r3, r4, 1.5]
    - [r4, r5, 1]
    - [r5, r0, 1.5]
  groups:
    grp: [r0, r2]
robots:
  - {name: R1, start: r2}
  - {name: R2, start: r0}
  - {name: R3, start: r1}
  - {name: R4, start: r4}
task: "G F (default@grp>=2) & F R1@r4"
objective:
  suffix_weight: 2
  lasso: accepting
