# mixed corpus mission 8: response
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
    grp: [c02, c20, c12]
classes:
  drone:
    edges:
      - [c01, c11]
      - [c01, c12]
    cost_factor: 0.5
  cart:
    regions: [c10, c01, c11, c21, c02, c12, c22]
    edges:
      - [c10, c02, 0.5]
robots:
  - {name: R1, start: c20}
  - {name: R2, start: c22, class: cart}
task: "G (R2@c22 -> F default@c11) & G F R2@c22"
objective:
  suffix_weight: 0.5
  lasso: free
