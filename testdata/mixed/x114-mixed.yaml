# mixed corpus mission 114: mixed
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
    grp: [r2, r3]
classes:
  drone:
    edges:
      - [r2, r3, 0.5]
      - [r1, r2]
    cost_factor: 1.5
robots:
  - {name: R1, start: r2}
task: "F R1@r1 & G F default@r4 & G !r5"
objective:
  suffix_weight: 1
  lasso: accepting
