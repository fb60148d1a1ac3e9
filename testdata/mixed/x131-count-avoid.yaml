# mixed corpus mission 131: count-avoid
environment:
  regions:
    - c00
    - c10
    - {name: c20, stay: false}
    - c30
    - c01
    - c11
    - c21
    - c31
  edges:
    - [c00, c10]
    - [c00, c01]
    - [c10, c20]
    - [c10, c11]
    - [c20, c30]
    - [c20, c21]
    - [c30, c31]
    - [c01, c11]
    - [c11, c21]
    - [c21, c31]
  groups:
    grp: [c10, c20, c00]
classes:
  drone:
    edges:
      - [c00, c01, 0.5]
      - [c10, c21, 0.5]
robots:
  - {name: R1, start: c30}
  - {name: R2, start: c00}
task: "G !(grp>=2) & G F c20 & G F c21"
objective:
  suffix_weight: 0.5
  lasso: free
