# mixed corpus mission 63: count-three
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
    grp: [r0, r4, r5]
classes:
  drone:
    edges:
      - [r1, r3]
    cost_factor: 0.5
robots:
  - {name: R1, start: r0, class: drone}
  - {name: R2, start: r4, class: drone}
  - {name: R3, start: r1, class: drone}
task: "F (grp>=3) | G F R3@r3"
objective:
  suffix_weight: 2
  lasso: free
