# mixed corpus mission 102: count
environment:
  regions:
    - c00
    - c10
    - c20
    - c01
    - c11
    - c21
  edges:
    - [c00, c10]
    - [c00, c01]
    - [c10, c20]
    - [c10, c11]
    - [c20, c21]
    - [c01, c11]
    - [c11, c21]
  groups:
    grp: [c10, c11, c01]
classes:
  drone:
    edges:
      - [c00, c01, 0.5]
      - [c00, c20, 2]
    cost_factor: 1.5
robots:
  - {name: R1, start: c10}
  - {name: R2, start: c21, class: drone}
  - {name: R3, start: c00}
task: "F (grp>=2) & G F c00"
objective:
  suffix_weight: 1
  lasso: free
