# mixed corpus mission 121: count-surveil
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
    grp: [c11, c02, c00]
classes:
  ground:
    regions: [c00, c10, c01, c11, c12]
  cart:
    regions: [c00, c10, c11, c02, c12]
    cost_factor: 2
robots:
  - {name: R1, start: c00, class: cart}
  - {name: R2, start: c12, class: cart}
task: "G F (grp>=2) & G !(R2@c02)"
objective:
  suffix_weight: 0.5
  lasso: free
