# mixed corpus mission 120: class-avoid
environment:
  regions:
    - {name: c00, stay: false}
    - c10
    - c01
    - c11
  edges:
    - [c00, c10]
    - [c00, c01]
    - [c10, c11]
    - [c01, c11]
  groups:
    grp: [c01, c11]
classes:
  drone:
    edges:
      - [c01, c11, 0.5]
    cost_factor: 0.75
robots:
  - {name: R1, start: c11}
  - {name: R2, start: c10, class: drone}
task: "G !default@c00 & F default@c00"
objective:
  suffix_weight: 1
  lasso: free
