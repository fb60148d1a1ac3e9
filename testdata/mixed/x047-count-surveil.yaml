# mixed corpus mission 47: count-surveil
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
    - [q0, q3]
    - [q0, q5]
    - [q1, q2]
    - [q2, q5]
    - [q3, q4]
    - [q4, q6]
    - [q6, q1]
  groups:
    grp: [q0, q1, q3]
classes:
  ground:
    regions: [q0, q1, q2, q4, q5]
robots:
  - {name: R1, start: q6}
  - {name: R2, start: q2, class: ground}
  - {name: R3, start: q4}
task: "G F (grp>=2) & G !(R2@q0)"
objective:
  suffix_weight: 0.5
  lasso: free
