# mixed corpus mission 122: class-surveil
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
    - [q2, q6]
    - [q3, q4]
    - [q6, q5]
  groups:
    grp: [q5, q6]
classes:
  ground:
    regions: [q2, q3, q4, q5, q6]
    edges:
      - [q5, q6]
      - [q2, q5, 0.5]
    cost_factor: 2
  drone:
    edges:
      - [q2, q4, 2]
robots:
  - {name: R1, start: q6, class: ground}
task: "G F ground@q0 & G F ground@q4"
objective:
  suffix_weight: 1
  lasso: free
