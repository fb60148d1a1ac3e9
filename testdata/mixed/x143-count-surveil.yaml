# mixed corpus mission 143: count-surveil
environment:
  regions:
    - q0
    - q1
    - q2
    - q3
    - q4
    - q5
    - q6
    - q7
    - q8
    - q9
    - q10
    - q11
  edges:
    - [q0, q1]
    - [q0, q2]
    - [q0, q3]
    - [q1, q7]
    - [q1, q9]
    - [q3, q11]
    - [q3, q4]
    - [q3, q6]
    - [q4, q5]
    - [q5, q8]
    - [q6, q9]
    - [q7, q10]
    - [q8, q10]
    - [q9, q11]
  groups:
    grp: [q3, q7, q10]
classes:
  cart:
    edges:
      - [q4, q9]
    cost_factor: 0.5
robots:
  - {name: R1, start: q5, class: cart}
  - {name: R2, start: q10, class: cart}
task: "G F (grp>=2) & G !(R2@q4)"
objective:
  suffix_weight: 2
  lasso: accepting
