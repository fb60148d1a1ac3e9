# A mission with a mistake, for the docs' error example: R2 starts in a
# region the environment does not have (q4 is meant).
environment:
  regions: [q1, q2, q3, q4]
  edges: [[q1, q2], [q2, q3], [q3, q4]]
robots:
  - {name: R1, start: q1}
  - {name: R2, start: q5}
task: "G F q1 & G F q4"
