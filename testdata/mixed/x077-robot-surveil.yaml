# mixed corpus mission 77: robot-surveil
environment:
  regions:
    - c00
    - c10
    - c20
    - c30
    - c01
    - c11
    - c21
    - c31
  edges:
    - [c00, c10, 1]
    - [c00, c01, 2]
    - [c10, c20, 2]
    - [c10, c11, 1.5]
    - [c20, c30, 1.5]
    - [c20, c21, 1]
    - [c30, c31, 1.5]
    - [c01, c11, 1.5]
    - [c11, c21, 1]
    - [c21, c31, 2]
  groups:
    grp: [c01, c31]
classes:
  ground:
    regions: [c00, c10, c20, c01, c11, c21, c31]
    edges:
      - [c10, c11, 2]
  drone:
    edges:
      - [c01, c11, 0.5]
      - [c10, c21, 0.5]
robots:
  - {name: R1, start: c11}
  - {name: R2, start: c21, class: drone}
  - {name: R3, start: c01, class: ground}
task: "G F R1@c31 & G F c00"
objective:
  suffix_weight: 0.5
  lasso: free
