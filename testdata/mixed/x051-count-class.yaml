# mixed corpus mission 51: count-class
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
    grp: [r3, r6]
classes:
  cart:
    regions: [r0, r2, r3, r4, r5, r6]
  drone:
    edges:
      - [r1, r5, 0.5]
      - [r5, r6]
robots:
  - {name: R1, start: r5}
  - {name: R2, start: r3}
  - {name: R3, start: r2, class: cart}
task: "G F cart@grp>=1 & F r3>=1"
objective:
  suffix_weight: 1
  lasso: free
