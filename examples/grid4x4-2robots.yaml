# A 4x4 grid, cells r1..r16 row by row.
environment:
  regions: [r1, r2, r3, r4, r5, r6, r7, r8, r9, r10, r11, r12, r13, r14, r15, r16]
  edges:
    - [r1, r2]
    - [r1, r5]
    - [r2, r3]
    - [r2, r6]
    - [r3, r4]
    - [r3, r7]
    - [r4, r8]
    - [r5, r6]
    - [r5, r9]
    - [r6, r7]
    - [r6, r10]
    - [r7, r8]
    - [r7, r11]
    - [r8, r12]
    - [r9, r10]
    - [r9, r13]
    - [r10, r11]
    - [r10, r14]
    - [r11, r12]
    - [r11, r15]
    - [r12, r16]
    - [r13, r14]
    - [r14, r15]
    - [r15, r16]
robots:
  - {name: R1, start: r1}
  - {name: R2, start: r2}
task: "G F (r1 & r16) & G F (r4 & r13) & G !r6"
