# mixed corpus mission 12: response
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
    - [q0, q4]
    - [q1, q2]
    - [q1, q3]
    - [q1, q5]
    - [q1, q6]
    - [q2, q3]
    - [q2, q4]
  groups:
    grp: [q1, q4]
classes:
  drone:
    edges:
      - [q4, q6, 2]
robots:
  - {name: R1, start: q2}
  - {name: R2, start: q0, class: drone}
  - {name: R3, start: q6, class: drone}
  - {name: R4, start: q1, class: drone}
task: "G (R2@q3 -> F drone@q5) & G F R2@q3"
objective:
  suffix_weight: 0.5
  lasso: free
