# mixed corpus mission 89: count-class
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
    - r5
    - r6
    - {name: r7, stay: false}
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
    grp: [r9, r1, r7]
classes:
  cart:
    regions: [r0, r1, r2, r3, r4, r5, r6, r7, r8]
    cost_factor: 0.75
robots:
  - {name: R1, start: r8}
  - {name: R2, start: r1, class: cart}
task: "G F default@grp>=1 & F r6>=1"
objective:
  suffix_weight: 1
  lasso: free
