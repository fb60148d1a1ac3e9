# mixed corpus mission 73: class-count
environment:
  regions:
    - c00
    - c10
    - c01
    - c11
    - c02
    - c12
  edges:
    - [c00, c10, 2]
    - [c00, c01, 1.5]
    - [c10, c11, 2]
    - [c01, c11, 2]
    - [c01, c02, 1.5]
    - [c11, c12, 2]
    - [c02, c12, 1]
  groups:
    grp: [c02, c10, c00]
classes:
  drone:
    edges:
      - [c10, c01, 0.5]
    cost_factor: 0.5
robots:
  - {name: R1, start: c12}
  - {name: R2, start: c10, class: drone}
  - {name: R3, start: c02, class: drone}
  - {name: R4, start: c11}
task: "G F (drone@grp>=2) & F R1@c11"
objective:
  suffix_weight: 1
  lasso: free
