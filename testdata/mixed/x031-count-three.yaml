# mixed corpus mission 31: count-three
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
    - [q0, q3]
    - [q0, q4]
    - [q1, q4]
    - [q2, q5]
  groups:
    grp: [q1, q3, q5]
classes:
  ground:
    regions: [q0, q1, q3, q4]
    cost_factor: 0.75
robots:
  - {name: R1, start: q4, class: ground}
  - {name: R2, start: q0, class: ground}
  - {name: R3, start: q5}
  - {name: R4, start: q3, class: ground}
task: "F (grp>=3) | G F R3@q2"
objective:
  suffix_weight: 0.5
  lasso: free
