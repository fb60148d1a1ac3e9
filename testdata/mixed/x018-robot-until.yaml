# mixed corpus mission 18: robot-until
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
    grp: [r1, r3, r4]
classes:
  drone:
    edges:
      - [r2, r3, 2]
      - [r1, r4, 0.5]
  cart:
    cost_factor: 1
robots:
  - {name: R1, start: r3, class: drone}
  - {name: R2, start: r1}
  - {name: R3, start: r0, class: cart}
task: "!R1@r5 U r1"
objective:
  suffix_weight: 0.5
  lasso: accepting
