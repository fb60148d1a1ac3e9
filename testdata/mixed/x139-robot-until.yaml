# mixed corpus mission 139: robot-until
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
    grp: [r6, r3]
classes:
  drone:
    edges:
      - [r0, r2]
    cost_factor: 0.75
robots:
  - {name: R1, start: r6, class: drone}
task: "!R1@r0 U r4"
objective:
  suffix_weight: 1
  lasso: accepting
