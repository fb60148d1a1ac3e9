# mixed corpus mission 138: response
environment:
  regions:
    - q0
    - q1
    - q2
    - {name: q3, stay: false}
    - q4
    - q5
  edges:
    - [q0, q1]
    - [q0, q2]
    - [q0, q4]
    - [q2, q3]
    - [q3, q5]
    - [q4, q3]
  groups:
    grp: [q0, q3, q1]
classes:
  cart:
    cost_factor: 1
robots:
  - {name: R1, start: q4, class: cart}
  - {name: R2, start: q2, class: cart}
task: "G (R1@q2 -> F cart@q3) & G F R1@q2"
objective:
  suffix_weight: 1
  lasso: accepting
