# mixed corpus mission 142: class-count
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
    grp: [r0, r2, r1]
classes:
  drone:
    edges:
      - [r1, r5, 2]
      - [r3, r4, 0.5]
  ground:
    regions: [r0, r2, r3, r4, r5]
robots:
  - {name: R1, start: r0, class: ground}
  - {name: R2, start: r3, class: ground}
  - {name: R3, start: r2}
  - {name: R4, start: r1, class: drone}
task: "G F (default@grp>=2) & F R1@r5"
objective:
  suffix_weight: 1
  lasso: free
