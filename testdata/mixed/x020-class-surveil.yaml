# mixed corpus mission 20: class-surveil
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
    grp: [c10, c12, c00]
classes:
  ground:
    regions: [c00, c01, c11, c02, c12]
    edges:
      - [c02, c12]
    cost_factor: 1.25
robots:
  - {name: R1, start: c02, class: ground}
  - {name: R2, start: c11}
  - {name: R3, start: c00, class: ground}
  - {name: R4, start: c01}
task: "G F default@c12 & G F default@c02"
objective:
  suffix_weight: 1
  lasso: free
