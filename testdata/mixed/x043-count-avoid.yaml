# mixed corpus mission 43: count-avoid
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
    - [q1, q3]
    - [q1, q4]
    - [q2, q6]
    - [q3, q5]
    - [q4, q5]
    - [q6, q1]
  groups:
    grp: [q2, q6, q5]
classes:
  cart:
    regions: [q0, q2, q3, q4, q5, q6]
    edges:
      - [q0, q5]
      - [q4, q5]
  ground:
    regions: [q0, q2, q3, q4, q5]
    cost_factor: 0.5
robots:
  - {name: R1, start: q2}
  - {name: R2, start: q0}
task: "G !(grp>=2) & G F q5 & G F q3"
objective:
  suffix_weight: 2
  lasso: accepting
