# mixed corpus mission 65: robot-reach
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
    grp: [r1, r6, r0]
classes:
  drone:
    edges:
      - [r1, r2, 2]
      - [r0, r1, 2]
robots:
  - {name: R1, start: r2, class: drone}
  - {name: R2, start: r4}
  - {name: R3, start: r3}
  - {name: R4, start: r0}
task: "F (R4@r2 & X R4@r3)"
objective:
  suffix_weight: 2
  lasso: free
