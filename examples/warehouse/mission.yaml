# Two robots in a small warehouse (a MovingAI map): keep visiting the two
# docks, one robot at each at the same time, then both pick-up aisles.
environment:
  grid:
    map: warehouse.map
    connectivity: 8
  groups:
    docks: [c0_0, c11_7]
robots:
  - {name: A, start: c0_7}
  - {name: B, start: c11_0}
task: "G F (c0_0 & c11_7) & G F (c4_3 & c8_3)"
