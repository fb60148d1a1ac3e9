# mixed corpus mission 16: count-surveil
environment:
  regions:
    - {name: r0, stay: false}
    - r1
    - r2
    - r3
    - r4
  edges:
    - [r0, r1, 1]
    - [r1, r2, 1.5]
    - [r2, r3, 1.5]
    - [r3, r4, 2]
    - [r4, r0, 2]
  groups:
    grp: [r4, r3, r1]
classes:
  cart:
    regions: [r1, r3, r4]
    edges:
      - [r1, r3, 2]
      - [r3, r4, 0.5]
    cost_factor: 1.25
robots:
  - {name: R1, start: r3}
  - {name: R2, start: r1, class: cart}
  - {name: R3, start: r4, class: cart}
task: "G F (grp>=2) & G !(R2@r4)"
objective:
  suffix_weight: 0.5
  lasso: accepting
