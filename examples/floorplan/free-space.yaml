# A hall with two pillars, split into triangles automatically.
environment:
  free_space:
    polygon: [[0, 0], [10, 0], [10, 6], [0, 6]]
    holes:
      - [[2, 2], [3, 2], [3, 4], [2, 4]]
      - [[7, 2], [8, 2], [8, 4], [7, 4]]
  costs: distance
robots:
  - {name: R1, start: t0}
task: "G F t3 & G F t9"
