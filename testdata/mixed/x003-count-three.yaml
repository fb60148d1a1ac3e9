# mixed corpus mission 3: count-three
environment:
  regions:
    - q0
    - q1
    - q2
    - q3
    - q4
    - q5
  edges:
    - [q0, q1, 1]
    - [q0, q2, 1.5]
    - [q1, q3, 1]
    - [q1, q4, 1.5]
    - [q2, q4, 2]
    - [q2, q5, 2]
    - [q4, q3, 1.5]
  groups:
    grp: [q0, q3, q2]
classes:
  cart:
    regions: [q0, q2, q3, q5]
    cost_factor: 1.5
robots:
  - {name: R1, start: q2}
  - {name: R2, start: q1}
  - {name: R3, start: q3, class: cart}
  - {name: R4, start: q4}
task: "F (grp>=3) | G F R3@q1"
objective:
  suffix_weight: 1
  lasso: free
