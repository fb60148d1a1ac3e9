# mixed corpus mission 40: class-avoid
environment:
  regions:
    - q0
    - q1
    - q2
    - q3
    - q4
    - q5
  edges:
    - [q0, q1]
    - [q0, q2]
    - [q1, q3]
    - [q2, q3]
    - [q2, q5]
    - [q3, q4]
    - [q5, q1]
  groups:
    grp: [q0, q5]
classes:
  cart:
    regions: [q0, q1, q3, q5]
    edges:
      - [q0, q3, 2]
      - [q0, q5]
    cost_factor: 0.5
  ground:
    regions: [q0, q1, q2, q3, q4]
    edges:
      - [q1, q3, 0.5]
    cost_factor: 2
robots:
  - {name: R1, start: q1, class: cart}
  - {name: R2, start: q5, class: cart}
task: "G !cart@q0 & F cart@q4"
objective:
  suffix_weight: 1
  lasso: free
