# mixed corpus mission 116: class-avoid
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
    grp: [r4, r0, r1]
classes:
  drone:
    edges:
      - [r1, r4, 0.5]
      - [r2, r3, 2]
robots:
  - {name: R1, start: r2, class: drone}
  - {name: R2, start: r3, class: drone}
task: "G !drone@r0 & F drone@r3"
objective:
  suffix_weight: 0.5
  lasso: free
