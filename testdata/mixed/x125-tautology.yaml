# mixed corpus mission 125: tautology
environment:
  regions:
    - c00
    - c10
    - c01
    - c11
  edges:
    - [c00, c10, 1.5]
    - [c00, c01, 1]
    - [c10, c11, 1.5]
    - [c01, c11, 1]
  groups:
    grp: [c10, c01, c11]
classes:
  cart:
    cost_factor: 0.5
  drone:
    edges:
      - [c10, c01, 0.5]
robots:
  - {name: R1, start: c00, class: cart}
task: "G (R1@c00 | !R1@c00) & G F c00 & G F c10"
objective:
  suffix_weight: 1
  lasso: accepting
