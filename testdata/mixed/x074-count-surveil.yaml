# mixed corpus mission 74: count-surveil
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
    grp: [r5, r1, r2]
classes:
  cart:
    regions: [r0, r1, r2, r4]
robots:
  - {name: R1, start: r2}
  - {name: R2, start: r0, class: cart}
  - {name: R3, start: r1}
  - {name: R4, start: r4, class: cart}
task: "G F (grp>=2) & G !(R2@r4)"
objective:
  suffix_weight: 1
  lasso: free
