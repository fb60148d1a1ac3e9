# mixed corpus mission 145: count-surveil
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
    grp: [r1, r3]
classes:
  ground:
    cost_factor: 1
  drone:
    edges:
      - [r1, r2, 2]
      - [r4, r5, 2]
    cost_factor: 0.75
robots:
  - {name: R1, start: r3, class: drone}
  - {name: R2, start: r2, class: drone}
task: "G F (grp>=2) & G !(R2@r3)"
objective:
  suffix_weight: 2
  lasso: accepting
