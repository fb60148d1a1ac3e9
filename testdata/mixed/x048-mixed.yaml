# mixed corpus mission 48: mixed
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
    - r5
  edges:
    - [r0, r1, 2]
    - [r1, r2, 2]
    - [r2, r3, 1]
    - [r3, r4, 1]
    - [r4, r5, 1]
    - [r5, r0, 1.5]
  groups:
    grp: [r3, r1, r0]
classes:
  drone:
    edges:
      - [r2, r5, 2]
      - [r1, r4, 2]
  cart:
    regions: [r1, r2, r3, r4, r5]
    cost_factor: 0.75
robots:
  - {name: R1, start: r5, class: drone}
  - {name: R2, start: r3}
task: "F R1@r3 & G F default@r5 & G !r4"
objective:
  suffix_weight: 1
  lasso: free
