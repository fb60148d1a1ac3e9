# mixed corpus mission 45: class-surveil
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
    grp: [r4, r1]
classes:
  ground:
    cost_factor: 1.5
robots:
  - {name: R1, start: r0}
  - {name: R2, start: r5, class: ground}
  - {name: R3, start: r4}
task: "G F ground@r1 & G F ground@r0"
objective:
  suffix_weight: 0.5
  lasso: accepting
