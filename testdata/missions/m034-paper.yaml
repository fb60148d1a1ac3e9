# corpus mission 34: paper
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
  edges:
    - [q0, q1]
    - [q0, q2]
    - [q2, q3]
    - [q3, q4]
    - [q3, q6]
    - [q3, q7]
    - [q4, q5]
    - [q4, q6]
    - [q5, q2]
robots:
  - {name: R1, start: q4}
  - {name: R2, start: q7}
  - {name: R3, start: q3}
task: "F(q5 & q7 & G F(q3 & q4 & F(q0 & q4))) & G !q1"
objective:
  suffix_weight: 1
  lasso: free
