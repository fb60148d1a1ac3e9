# mixed corpus mission 57: response
environment:
  regions:
    - r0
    - r1
    - r2
    - {name: r3, stay: false}
    - r4
  edges:
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r0]
  groups:
    grp: [r3, r4, r2]
classes:
  drone:
    edges:
      - [r2, r3]
      - [r0, r4, 0.5]
    cost_factor: 1.25
robots:
  - {name: R1, start: r3, class: drone}
task: "G (R1@r3 -> F drone@r0) & G F R1@r3"
objective:
  suffix_weight: 1
  lasso: free
