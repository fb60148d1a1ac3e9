# mixed corpus mission 110: robot-until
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
    - [q0, q5]
    - [q1, q3]
    - [q1, q5]
    - [q3, q4]
  groups:
    grp: [q4, q1]
classes:
  ground:
    regions: [q0, q2, q3, q4, q5]
    cost_factor: 0.75
  drone:
    edges:
      - [q3, q5, 2]
robots:
  - {name: R1, start: q2, class: ground}
  - {name: R2, start: q3}
  - {name: R3, start: q0, class: drone}
task: "!R3@q1 U q4"
objective:
  suffix_weight: 1
  lasso: free
