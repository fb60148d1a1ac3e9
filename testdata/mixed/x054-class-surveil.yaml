# mixed corpus mission 54: class-surveil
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
  edges:
    - [q0, q1]
    - [q0, q2]
    - [q0, q6]
    - [q1, q3]
    - [q2, q1]
    - [q3, q4]
    - [q3, q7]
    - [q4, q5]
    - [q5, q7]
  groups:
    grp: [q6, q2]
classes:
  ground:
    regions: [q0, q1, q2, q4, q5, q6, q7]
    edges:
      - [q0, q6, 0.5]
    cost_factor: 0.5
  drone:
    edges:
      - [q5, q6]
      - [q3, q4]
robots:
  - {name: R1, start: q2, class: drone}
task: "G F drone@q2 & G F drone@q4"
objective:
  suffix_weight: 2
  lasso: free
