# mixed corpus mission 127: together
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
    grp: [r2, r1]
classes:
  drone:
    edges:
      - [r0, r3, 2]
    cost_factor: 1.25
  cart:
    regions: [r0, r1, r2, r3]
    edges:
      - [r0, r2, 0.5]
      - [r0, r3, 0.5]
    cost_factor: 2
robots:
  - {name: R1, start: r4}
  - {name: R2, start: r2}
  - {name: R3, start: r1, class: cart}
task: "F (R1@r1 & default@r4)"
objective:
  suffix_weight: 0.5
  lasso: accepting
