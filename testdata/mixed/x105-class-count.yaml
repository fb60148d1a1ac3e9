# mixed corpus mission 105: class-count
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
  ground:
    cost_factor: 1
robots:
  - {name: R1, start: c11, class: ground}
  - {name: R2, start: c12, class: ground}
  - {name: R3, start: c10, class: ground}
task: "G F (ground@grp>=2) & F R1@c11"
objective:
  suffix_weight: 1
  lasso: free
