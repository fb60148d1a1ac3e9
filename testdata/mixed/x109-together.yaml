# mixed corpus mission 109: together
environment:
  regions:
    - c00
    - c10
    - c01
    - c11
  edges:
    - [c00, c10]
    - [c00, c01]
    - [c10, c11]
    - [c01, c11]
  groups:
    grp: [c00, c01, c11]
classes:
  ground:
    regions: [c00, c11]
    cost_factor: 2
  drone:
    edges:
      - [c10, c01, 0.5]
      - [c00, c10]
robots:
  - {name: R1, start: c10, class: drone}
  - {name: R2, start: c11}
  - {name: R3, start: c00, class: drone}
task: "F (R1@c00 & drone@c10)"
objective:
  suffix_weight: 1
  lasso: accepting
