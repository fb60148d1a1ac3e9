# corpus mission 39: reach
environment:
  regions:
    - c00
    - {name: c10, stay: false}
    - c01
    - c11
  edges:
    - [c00, c10, 2]
    - [c00, c01, 3]
    - [c10, c11, 1.5]
    - [c01, c11, 3]
robots:
  - {name: R1, start: c01}
  - {name: R2, start: c11}
  - {name: R3, start: c00}
task: "F c11"
objective:
  suffix_weight: 0.5
  lasso: free
