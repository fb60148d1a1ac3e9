# mixed corpus mission 112: class-avoid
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
    grp: [r1, r3, r2]
classes:
  drone:
    edges:
      - [r1, r2]
      - [r0, r1, 2]
    cost_factor: 1.5
robots:
  - {name: R1, start: r3, class: drone}
  - {name: R2, start: r2}
  - {name: R3, start: r0}
  - {name: R4, start: r1, class: drone}
task: "G !default@r1 & F default@r4"
objective:
  suffix_weight: 1
  lasso: free
