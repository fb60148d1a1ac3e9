# mixed corpus mission 7: class-count
environment:
  regions:
    - q0
    - q1
    - q2
    - q3
    - q4
    - q5
    - q6
  edges:
    - [q0, q1]
    - [q1, q2]
    - [q1, q3]
    - [q1, q5]
    - [q3, q4]
    - [q5, q4]
    - [q5, q6]
  groups:
    grp: [q5, q6]
classes:
  cart:
    edges:
      - [q0, q2, 0.5]
    cost_factor: 0.75
  drone:
    edges:
      - [q1, q2, 2]
      - [q2, q4, 0.5]
    cost_factor: 1.25
robots:
  - {name: R1, start: q0}
  - {name: R2, start: q2}
  - {name: R3, start: q4, class: cart}
task: "G F (cart@grp>=2) & F R1@q4"
objective:
  suffix_weight: 1
  lasso: free
