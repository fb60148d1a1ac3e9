# mixed corpus mission 58: count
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
    - [q0, q9]
    - [q1, q10]
    - [q1, q11]
    - [q1, q2]
    - [q1, q3]
    - [q1, q8]
    - [q10, q7]
    - [q2, q4]
    - [q2, q5]
    - [q2, q7]
    - [q3, q6]
    - [q4, q8]
    - [q8, q10]
  groups:
    grp: [q2, q5, q0]
classes:
  ground:
    regions: [q0, q1, q2, q3, q4, q6, q7, q8, q10, q11]
  cart:
    regions: [q0, q1, q2, q3, q4, q7, q8, q9, q10, q11]
    edges:
      - [q4, q9, 2]
robots:
  - {name: R1, start: q11, class: ground}
  - {name: R2, start: q10, class: ground}
task: "F (grp>=2) & G F q4"
objective:
  suffix_weight: 2
  lasso: accepting
