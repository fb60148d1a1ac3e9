# corpus mission 98: until
environment:
  regions:
    - c00
    - c10
    - c01
    - c11
  edges:
    - [c00, c10]
    - [c00, c01]
    - [c10, c11]
    - [c01, c11]
robots:
  - {name: R1, start: c01}
  - {name: R2, start: c00}
task: "!c10 U c11"
objective:
  suffix_weight: 0.5
  lasso: accepting
