# mixed corpus mission 94: mixed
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
    grp: [r2, r1, r3]
classes:
  drone:
    edges:
      - [r0, r3, 0.5]
      - [r1, r2]
    cost_factor: 1.5
  ground:
    cost_factor: 2
robots:
  - {name: R1, start: r3}
  - {name: R2, start: r1, class: ground}
task: "F R1@r2 & G F default@r1 & G !r5"
objective:
  suffix_weight: 1
  lasso: free
