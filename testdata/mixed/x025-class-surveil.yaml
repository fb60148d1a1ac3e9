# mixed corpus mission 25: class-surveil
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
  edges:
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r0]
  groups:
    grp: [r3, r1]
robots:
  - {name: R1, start: r3}
task: "G F default@r3 & G F default@r0"
objective:
  suffix_weight: 0.5
  lasso: free
