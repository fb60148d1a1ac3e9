# Ten robots in the small warehouse (a MovingAI map, ../warehouse): keep
# visiting the two docks at the same time, then the two pick-up aisles at
# the same time (the plan parks four robots). For the ROS 2 tests and demo
# (docs/ros2.md).
environment:
  grid:
    map: ../warehouse/warehouse.map
    connectivity: 4
robots:
  - {name: R1, start: c0_7}
  - {name: R2, start: c11_0}
  - {name: R3, start: c2_7}
  - {name: R4, start: c9_0}
  - {name: R5, start: c4_7}
  - {name: R6, start: c7_0}
  - {name: R7, start: c6_7}
  - {name: R8, start: c5_0}
  - {name: R9, start: c8_7}
  - {name: R10, start: c3_0}
task: "G F (c0_0 & c11_7) & G F (c4_3 & c8_3)"
