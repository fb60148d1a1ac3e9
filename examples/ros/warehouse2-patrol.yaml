# Two robots patrol three places of the small warehouse (../warehouse):
# more places than robots, so the cycle needs motion. For the ROS 2 test of
# revisions (a blocked region and a lost robot mid-run; docs/ros2.md).
environment:
  grid:
    map: ../warehouse/warehouse.map
    connectivity: 4
robots:
  - {name: R1, start: c0_7}
  - {name: R2, start: c11_0}
task: "G F c0_0 & G F c11_7 & G F c5_3"
