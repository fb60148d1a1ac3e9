# mixed corpus mission 86: robot-until
environment:
  regions:
    - {name: c00, stay: false}
    - c10
    - c01
    - c11
    - c02
    - c12
  edges:
    - [c00, c10]
    - [c00, c01]
    - [c10, c11]
    - [c01, c11]
    - [c01, c02]
    - [c11, c12]
    - [c02, c12]
  groups:
    grp: [c01, c10]
classes:
  ground:
    regions: [c00, c10, c01, c02, c12]
    cost_factor: 2
robots:
  - {name: R1, start: c00}
  - {name: R2, start: c02}
  - {name: R3, start: c01}
  - {name: R4, start: c10, class: ground}
task: "!R1@c02 U c01"
objective:
  suffix_weight: 2
  lasso: free
