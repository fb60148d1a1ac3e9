# mixed corpus mission 70: robot-surveil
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
    grp: [r0, r2]
classes:
  cart:
    regions: [r0, r2, r3]
    edges:
      - [r0, r2, 2]
      - [r0, r3]
robots:
  - {name: R1, start: r2, class: cart}
  - {name: R2, start: r0, class: cart}
  - {name: R3, start: r3, class: cart}
  - {name: R4, start: r1}
task: "G F R2@r3 & G F r2"
objective:
  suffix_weight: 1
  lasso: free
