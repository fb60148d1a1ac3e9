# mixed corpus mission 41: robot-reach
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
  edges:
    - [r0, r1, 1]
    - [r1, r2, 1.5]
    - [r2, r3, 2]
    - [r3, r4, 2]
    - [r4, r0, 1.5]
  groups:
    grp: [r1, r3]
classes:
  cart:
    cost_factor: 1.25
robots:
  - {name: R1, start: r2, class: cart}
  - {name: R2, start: r0}
  - {name: R3, start: r3}
  - {name: R4, start: r1, class: cart}
task: "F (R4@r2 & X R4@r3)"
objective:
  suffix_weight: 1
  lasso: free
