# mixed corpus mission 137: class-count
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
  edges:
    - [q0, q1]
    - [q0, q4]
    - [q0, q5]
    - [q1, q2]
    - [q1, q3]
    - [q2, q8]
    - [q3, q4]
    - [q5, q6]
    - [q5, q7]
    - [q6, q7]
    - [q8, q0]
  groups:
    grp: [q6, q4, q0]
classes:
  ground:
    regions: [q0, q1, q2, q3, q4, q5, q6, q8]
    cost_factor: 1.5
robots:
  - {name: R1, start: q3}
  - {name: R2, start: q0, class: ground}
  - {name: R3, start: q5, class: ground}
task: "G F (ground@grp>=2) & F R1@q7"
objective:
  suffix_weight: 2
  lasso: free
