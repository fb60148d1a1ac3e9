# mixed corpus mission 27: count-three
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
    - [q0, q2]
    - [q2, q3]
    - [q3, q4]
    - [q3, q5]
    - [q5, q6]
    - [q6, q0]
  groups:
    grp: [q4, q5, q2]
classes:
  cart:
    regions: [q0, q1, q2, q3, q4, q6]
    edges:
      - [q0, q2]
      - [q2, q4]
    cost_factor: 0.75
robots:
  - {name: R1, start: q4}
  - {name: R2, start: q2, class: cart}
  - {name: R3, start: q0}
task: "F (grp>=3) | G F R3@q0"
objective:
  suffix_weight: 1
  lasso: free
