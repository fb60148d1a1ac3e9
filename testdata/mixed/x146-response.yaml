# mixed corpus mission 146: response
environment:
  regions:
    - c00
    - c10
    - c01
    - c11
    - c02
    - c12
  edges:
    - [c00, c10, 1.5]
    - [c00, c01, 1.5]
    - [c10, c11, 1.5]
    - [c01, c11, 1.5]
    - [c01, c02, 1]
    - [c11, c12, 2]
    - [c02, c12, 2]
  groups:
    grp: [c02, c01]
classes:
  cart:
    edges:
      - [c10, c11]
      - [c11, c02, 0.5]
robots:
  - {name: R1, start: c02, class: cart}
  - {name: R2, start: c10}
task: "G (R2@c01 -> F cart@c02) & G F R2@c01"
objective:
  suffix_weight: 0.5
  lasso: free
