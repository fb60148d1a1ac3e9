# mixed corpus mission 5: tautology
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
    grp: [r0, r2]
classes:
  ground:
    regions: [r0, r1, r2, r4, r5]
    cost_factor: 0.5
  cart:
    regions: [r1, r2, r3, r4, r5]
    cost_factor: 1.5
robots:
  - {name: R1, start: r5, class: ground}
  - {name: R2, start: r0}
  - {name: R3, start: r1, class: cart}
task: "G (R2@r4 | !R2@r4) & G F r4 & G F r2"
objective:
  suffix_weight: 1
  lasso: accepting
