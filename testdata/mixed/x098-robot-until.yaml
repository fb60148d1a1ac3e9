# mixed corpus mission 98: robot-until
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
    grp: [r6, r4]
classes:
  cart:
    edges:
      - [r5, r6]
    cost_factor: 0.75
  drone:
    edges:
      - [r3, r4, 0.5]
robots:
  - {name: R1, start: r3, class: cart}
  - {name: R2, start: r4, class: drone}
  - {name: R3, start: r5, class: drone}
task: "!R1@r4 U r5"
objective:
  suffix_weight: 2
  lasso: free
