# mixed corpus mission 100: robot-until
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
    - [q0, q3]
    - [q0, q5]
    - [q1, q2]
    - [q2, q4]
    - [q2, q5]
    - [q3, q7]
    - [q4, q7]
    - [q5, q6]
  groups:
    grp: [q6, q0, q2]
classes:
  cart:
    cost_factor: 1.5
robots:
  - {name: R1, start: q4}
task: "!R1@q0 U q4"
objective:
  suffix_weight: 1
  lasso: free
