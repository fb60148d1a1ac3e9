# mixed corpus mission 124: class-surveil
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - {name: r4, stay: false}
    - r5
    - r6
    - r7
  edges:
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r5]
    - [r5, r6]
    - [r6, r7]
    - [r7, r0]
  groups:
    grp: [r2, r5]
classes:
  ground:
    cost_factor: 1
robots:
  - {name: R1, start: r6, class: ground}
  - {name: R2, start: r2, class: ground}
task: "G F ground@r2 & G F ground@r3"
objective:
  suffix_weight: 2
  lasso: free
