# mixed corpus mission 85: robot-until
environment:
  regions:
    - c00
    - c10
    - c20
    - c01
    - c11
    - c21
    - c02
    - c12
    - c22
  edges:
    - [c00, c10]
    - [c00, c01]
    - [c10, c20]
    - [c10, c11]
    - [c20, c21]
    - [c01, c11]
    - [c01, c02]
    - [c11, c21]
    - [c11, c12]
    - [c21, c22]
    - [c02, c12]
    - [c12, c22]
  groups:
    grp: [c21, c02]
classes:
  drone:
    edges:
      - [c01, c02]
      - [c00, c11, 2]
  ground:
    cost_factor: 1
robots:
  - {name: R1, start: c21, class: drone}
  - {name: R2, start: c10, class: ground}
task: "!R2@c21 U c22"
objective:
  suffix_weight: 1
  lasso: free
