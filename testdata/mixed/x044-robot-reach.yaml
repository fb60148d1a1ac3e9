# mixed corpus mission 44: robot-reach
environment:
  regions:
    - c00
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
    grp: [c10, c02, c00]
classes:
  drone:
    edges:
      - [c10, c01, 0.5]
    cost_factor: 1.5
robots:
  - {name: R1, start: c02}
task: "F (R1@c12 & X R1@c11)"
objective:
  suffix_weight: 2
  lasso: free
