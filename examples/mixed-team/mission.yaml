# Two ground robots and a drone. A wall (column 3) splits the floor: only
# the drone may fly over it. The task uses every kind of atom: a group
# (hazard), a named robot (g1@dock), a class (drone@roof) and a count
# (bays>=2: both loading bays busy at once).
format: 1
environment:
  regions:
    - {name: c0_0, at: [0, 0]}
    - {name: c1_0, at: [1, 0]}
    - {name: c2_0, at: [2, 0]}
    - {name: c3_0, at: [3, 0]}
    - {name: c4_0, at: [4, 0]}
    - {name: c5_0, at: [5, 0]}
    - {name: c6_0, at: [6, 0]}
    - {name: c0_1, at: [0, 1]}
    - {name: c1_1, at: [1, 1]}
    - {name: c2_1, at: [2, 1]}
    - {name: c3_1, at: [3, 1]}
    - {name: c4_1, at: [4, 1]}
    - {name: c5_1, at: [5, 1]}
    - {name: c6_1, at: [6, 1]}
    - {name: c0_2, at: [0, 2]}
    - {name: c1_2, at: [1, 2]}
    - {name: c2_2, at: [2, 2]}
    - {name: c3_2, at: [3, 2]}
    - {name: c4_2, at: [4, 2]}
    - {name: c5_2, at: [5, 2]}
    - {name: c6_2, at: [6, 2]}
    - {name: c0_3, at: [0, 3]}
    - {name: c1_3, at: [1, 3]}
    - {name: c2_3, at: [2, 3]}
    - {name: c3_3, at: [3, 3]}
    - {name: c4_3, at: [4, 3]}
    - {name: c5_3, at: [5, 3]}
    - {name: c6_3, at: [6, 3]}
    - {name: c0_4, at: [0, 4]}
    - {name: c1_4, at: [1, 4]}
    - {name: c2_4, at: [2, 4]}
    - {name: c3_4, at: [3, 4]}
    - {name: c4_4, at: [4, 4]}
    - {name: c5_4, at: [5, 4]}
    - {name: c6_4, at: [6, 4]}
  edges:
    - [c0_0, c1_0]
    - [c0_0, c0_1]
    - [c1_0, c2_0]
    - [c1_0, c1_1]
    - [c2_0, c3_0]
    - [c2_0, c2_1]
    - [c3_0, c4_0]
    - [c3_0, c3_1]
    - [c4_0, c5_0]
    - [c4_0, c4_1]
    - [c5_0, c6_0]
    - [c5_0, c5_1]
    - [c6_0, c6_1]
    - [c0_1, c1_1]
    - [c0_1, c0_2]
    - [c1_1, c2_1]
    - [c1_1, c1_2]
    - [c2_1, c3_1]
    - [c2_1, c2_2]
    - [c3_1, c4_1]
    - [c3_1, c3_2]
    - [c4_1, c5_1]
    - [c4_1, c4_2]
    - [c5_1, c6_1]
    - [c5_1, c5_2]
    - [c6_1, c6_2]
    - [c0_2, c1_2]
    - [c0_2, c0_3]
    - [c1_2, c2_2]
    - [c1_2, c1_3]
    - [c2_2, c3_2]
    - [c2_2, c2_3]
    - [c3_2, c4_2]
    - [c3_2, c3_3]
    - [c4_2, c5_2]
    - [c4_2, c4_3]
    - [c5_2, c6_2]
    - [c5_2, c5_3]
    - [c6_2, c6_3]
    - [c0_3, c1_3]
    - [c0_3, c0_4]
    - [c1_3, c2_3]
    - [c1_3, c1_4]
    - [c2_3, c3_3]
    - [c2_3, c2_4]
    - [c3_3, c4_3]
    - [c3_3, c3_4]
    - [c4_3, c5_3]
    - [c4_3, c4_4]
    - [c5_3, c6_3]
    - [c5_3, c5_4]
    - [c6_3, c6_4]
    - [c0_4, c1_4]
    - [c1_4, c2_4]
    - [c2_4, c3_4]
    - [c3_4, c4_4]
    - [c4_4, c5_4]
    - [c5_4, c6_4]
  groups:
    wall: [c3_0, c3_1, c3_2, c3_3, c3_4]
    floor: [c0_0, c1_0, c2_0, c4_0, c5_0, c6_0, c0_1, c1_1, c2_1, c4_1, c5_1, c6_1, c0_2, c1_2, c2_2, c4_2, c5_2, c6_2, c0_3, c1_3, c2_3, c4_3, c5_3, c6_3, c0_4, c1_4, c2_4, c4_4, c5_4, c6_4]
    bays: [c0_4, c2_4]
    dock: [c0_0]
    roof: [c6_2]
    hazard: [c1_2]
classes:
  ground:
    regions: [floor]
  drone:
    cost_factor: 0.5
robots:
  - {name: g1, start: c1_0, class: ground}
  - {name: g2, start: c2_1, class: ground}
  - {name: d1, start: c5_3, class: drone}
task: "G F g1@dock & G F drone@roof & G F bays>=2 & G !hazard"
