# mixed corpus mission 126: robot-surveil
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
    - r5
    - r6
    - r7
  edges:
    - [r0, r1, 1]
    - [r1, r2, 1]
    - [r2, r3, 1]
    - [r3, r4, 1]
    - [r4, r5, 2]
    - [r5, r6, 2]
    - [r6, r7, 1.5]
    - [r7, r0, 1]
  groups:
    grp: [r5, r7]
classes:
  drone:
    edges:
      - [r3, r7]
  cart:
    cost_factor: 1.25
robots:
  - {name: R1, start: r5}
  - {name: R2, start: r1, class: cart}
task: "G F R1@r6 & G F r2"
objective:
  suffix_weight: 1
  lasso: free
