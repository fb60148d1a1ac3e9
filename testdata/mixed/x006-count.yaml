# mixed corpus mission 6: count
environment:
  regions:
    - c00
    - c10
    - c20
    - c30
    - c01
    - c11
    - c21
    - c31
  edges:
    - [c00, c10, 1.5]
    - [c00, c01, 2]
    - [c10, c20, 1.5]
    - [c10, c11, 1.5]
    - [c20, c30, 1]
    - [c20, c21, 2]
    - [c30, c31, 1.5]
    - [c01, c11, 1]
    - [c11, c21, 1.5]
    - [c21, c31, 1]
  groups:
    grp: [c01, c31]
classes:
  drone:
    edges:
      - [c11, c31, 2]
      - [c00, c11, 0.5]
robots:
  - {name: R1, start: c00}
  - {name: R2, start: c11}
task: "F (grp>=2) & G F c10"
objective:
  suffix_weight: 0.5
  lasso: free
