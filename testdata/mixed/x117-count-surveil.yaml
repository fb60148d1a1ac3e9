# mixed corpus mission 117: count-surveil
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
    grp: [r2, r0, r4]
robots:
  - {name: R1, start: r1}
  - {name: R2, start: r0}
task: "G F (grp>=2) & G !(R1@r0)"
objective:
  suffix_weight: 2
  lasso: free
