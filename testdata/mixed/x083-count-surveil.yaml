# mixed corpus mission 83: count-surveil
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
    - [c00, c01, 1]
    - [c10, c11, 2]
    - [c01, c11, 2]
    - [c01, c02, 1]
    - [c11, c12, 2]
    - [c02, c12, 2]
  groups:
    grp: [c12, c01, c11]
classes:
  cart:
    regions: [c10, c01, c11, c02, c12]
  drone:
    edges:
      - [c10, c11, 0.5]
      - [c10, c12, 2]
    cost_factor: 0.5
robots:
  - {name: R1, start: c11}
  - {name: R2, start: c02}
  - {name: R3, start: c10}
  - {name: R4, start: c01, class: cart}
task: "G F (grp>=2) & G !(R2@c12)"
objective:
  suffix_weight: 1
  lasso: free
