# mixed corpus mission 60: robot-reach
environment:
  regions:
    - r0
    - r1
    - r2
    - {name: r3, stay: false}
    - r4
  edges:
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r0]
  groups:
    grp: [r3, r2]
classes:
  cart:
    cost_factor: 1
robots:
  - {name: R1, start: r0}
  - {name: R2, start: r1, class: cart}
task: "F (R2@r3 & X R2@r4)"
objective:
  suffix_weight: 1
  lasso: free
