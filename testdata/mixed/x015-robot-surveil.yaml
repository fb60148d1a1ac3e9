# mixed corpus mission 15: robot-surveil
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
    - [q0, q2]
    - [q0, q3]
    - [q0, q5]
    - [q0, q6]
    - [q0, q7]
    - [q3, q4]
    - [q5, q3]
    - [q5, q8]
  groups:
    grp: [q3, q2]
classes:
  ground:
    cost_factor: 1
robots:
  - {name: R1, start: q7}
  - {name: R2, start: q5, class: ground}
task: "G F R1@q8 & G F q1"
objective:
  suffix_weight: 1
  lasso: free
