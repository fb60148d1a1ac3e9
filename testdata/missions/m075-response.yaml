# corpus mission 75: response
environment:
  regions:
    - r0
    - r1
    - r2
    - r3
    - r4
    - r5
    - {name: r6, stay: false}
    - r7
  edges:
    - [r0, r1]
    - [r1, r2]
    - [r2, r3]
    - [r3, r4]
    - [r4, r5]
    - [r5, r6]
    - [r6, r7]
    - [r7, r0]
robots:
  - {name: R1, start: r1}
task: "G(r7 -> F r3) & G F r7"
objective:
  suffix_weight: 1
  lasso: accepting
