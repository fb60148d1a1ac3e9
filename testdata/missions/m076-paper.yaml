# corpus mission 76: paper
environment:
  regions:
    - q0
    - q1
    - q2
    - q3
    - q4
    - q5
    - q6
    - q7
    - q8
  edges:
    - [q0, q1]
    - [q0, q2]
    - [q0, q5]
    - [q1, q4]
    - [q2, q3]
    - [q2, q6]
    - [q2, q8]
    - [q3, q7]
robots:
  - {name: R1, start: q0}
  - {name: R2, start: q7}
  - {name: R3, start: q6}
task: "F(q7 & q4 & G F(q1 & q3 & F(q0 & q3))) & G !q5"
objective:
  suffix_weight: 2
  lasso: free
