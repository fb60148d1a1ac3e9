# 50 robots in a 64 x 64 warehouse (a MovingAI map): reach the packing
# station, never enter a spill, keep visiting four pick faces.
environment:
  grid:
    map: warehouse64.map
  groups:
    spill: [c10_34, c50_50]
robots:
  - {name: R1, start: c2_62}
  - {name: R2, start: c4_62}
  - {name: R3, start: c6_62}
  - {name: R4, start: c8_62}
  - {name: R5, start: c10_62}
  - {name: R6, start: c12_62}
  - {name: R7, start: c14_62}
  - {name: R8, start: c16_62}
  - {name: R9, start: c18_62}
  - {name: R10, start: c20_62}
  - {name: R11, start: c22_62}
  - {name: R12, start: c24_62}
  - {name: R13, start: c26_62}
  - {name: R14, start: c28_62}
  - {name: R15, start: c30_62}
  - {name: R16, start: c32_62}
  - {name: R17, start: c34_62}
  - {name: R18, start: c36_62}
  - {name: R19, start: c38_62}
  - {name: R20, start: c40_62}
  - {name: R21, start: c42_62}
  - {name: R22, start: c44_62}
  - {name: R23, start: c46_62}
  - {name: R24, start: c48_62}
  - {name: R25, start: c50_62}
  - {name: R26, start: c52_62}
  - {name: R27, start: c54_62}
  - {name: R28, start: c56_62}
  - {name: R29, start: c58_62}
  - {name: R30, start: c60_62}
  - {name: R31, start: c2_63}
  - {name: R32, start: c4_63}
  - {name: R33, start: c6_63}
  - {name: R34, start: c8_63}
  - {name: R35, start: c10_63}
  - {name: R36, start: c12_63}
  - {name: R37, start: c14_63}
  - {name: R38, start: c16_63}
  - {name: R39, start: c18_63}
  - {name: R40, start: c20_63}
  - {name: R41, start: c22_63}
  - {name: R42, start: c24_63}
  - {name: R43, start: c26_63}
  - {name: R44, start: c28_63}
  - {name: R45, start: c30_63}
  - {name: R46, start: c32_63}
  - {name: R47, start: c34_63}
  - {name: R48, start: c36_63}
  - {name: R49, start: c38_63}
  - {name: R50, start: c40_63}
task: "F c32_1 & G !spill & G F c6_10 & G F c30_26 & G F c46_42 & G F c58_18"
