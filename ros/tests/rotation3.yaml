# Three robots on a triangle of regions, taking each other's place at
# every step: a rotation, which no robot can start alone.
environment:
  regions:
    - {name: a, at: [0, 0]}
    - {name: b, at: [4, 0]}
    - {name: c, at: [2, 3.5]}
  edges: [[a, b], [b, c], [c, a]]
robots:
  - {name: R1, start: a}
  - {name: R2, start: b}
  - {name: R3, start: c}
task: "G F (R1@b & R2@c & R3@a) & G F (R1@c & R2@a & R3@b) & G F (R1@a & R2@b & R3@c)"
