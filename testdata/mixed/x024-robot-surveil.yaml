# mixed corpus mission 24: robot-surveil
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
    - r8
    - r9
  edges:
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r5]
    - [r5, r6]
    - [r6, r7]
    - [r7, r8]
    - [r8, r9]
    - [r9, r0]
  groups:
    grp: [r2, r8]
classes:
  drone:
    edges:
      - [r0, r8]
  cart:
    regions: [r0, r1, r2, r3, r4, r5, r6, r7, r8]
    edges:
      - [r1, r6, 2]
    cost_factor: 1.5
robots:
  - {name: R1, start: r7, class: cart}
  - {name: R2, start: r0}
task: "G F R2@r1 & G F r3"
objective:
  suffix_weight: 0.5
  lasso: free
