# Two robots on a 200x200 ROS map (10 m x 10 m at 5 cm), coarsened to
# 10x10-cell blocks: patrol the two upper rooms and the two lower rooms.
environment:
  grid:
    ros: office.yaml
    block: 10
    connectivity: 8
robots:
  - {name: R1, start: c5_9}
  - {name: R2, start: c14_9}
task: "G F (c3_2 & c16_2) & G F (c6_16 & c16_16)"
