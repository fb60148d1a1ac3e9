# mixed corpus mission 4: response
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
    grp: [c01, c22, c00]
classes:
  drone:
    edges:
      - [c10, c02, 0.5]
      - [c01, c21]
    cost_factor: 1.25
robots:
  - {name: R1, start: c22}
task: "G (R1@c00 -> F drone@c21) & G F R1@c00"
objective:
  suffix_weight: 1
  lasso: free
