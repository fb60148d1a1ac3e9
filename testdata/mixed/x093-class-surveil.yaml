# mixed corpus mission 93: class-surveil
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
    - c02
    - c12
    - c22
    - c32
  edges:
    - [c00, c10]
    - [c00, c01]
    - [c10, c20]
    - [c10, c11]
    - [c20, c30]
    - [c20, c21]
    - [c30, c31]
    - [c01, c11]
    - [c01, c02]
    - [c11, c21]
    - [c11, c12]
    - [c21, c31]
    - [c21, c22]
    - [c31, c32]
    - [c02, c12]
    - [c12, c22]
    - [c22, c32]
  groups:
    grp: [c11, c12]
classes:
  drone:
    edges:
      - [c10, c20, 0.5]
robots:
  - {name: R1, start: c31, class: drone}
  - {name: R2, start: c20, class: drone}
task: "G F drone@c10 & G F drone@c00"
objective:
  suffix_weight: 2
  lasso: free
