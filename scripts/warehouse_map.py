#!/usr/bin/env python3
"""Writes examples/warehouse-large/: a 64 x 64 MovingAI warehouse map
(shelf blocks 2 cells wide and 6 tall between aisles, a free band around
them for the docks) and a mission for 50 robots that start in the bottom
band: reach the packing station, avoid the two spill cells, and keep
visiting 4 pick faces.

usage: warehouse_map.py OUT-DIR
"""
import sys

out = sys.argv[1]
W = H = 64
grid = [["." for _ in range(W)] for _ in range(H)]
for top in range(4, H - 8, 8):
    for left in range(4, W - 4, 4):
        for y in range(top, top + 6):
            for x in range(left, left + 2):
                grid[y][x] = "@"
with open(f"{out}/warehouse64.map", "w") as f:
    f.write(f"type octile\nheight {H}\nwidth {W}\nmap\n")
    for row in grid:
        f.write("".join(row) + "\n")
free = lambda x, y: grid[y][x] == "."
cell = lambda x, y: f"c{x}_{y}"
# MovingAI rows count from the top; the loader names cells c<x>_<y> with y
# counted from the top row of the file.
starts = [(x, y) for y in (H - 2, H - 1) for x in range(2, 62, 2)][:50]
assert all(free(x, y) for x, y in starts)
picks = [(6, 10), (30, 26), (46, 42), (58, 18)]
station = (32, 1)
spills = [(10, 34), (50, 50)]
for c in picks + [station] + spills:
    assert free(*c), c
task = (
    f"F {cell(*station)} & G !spill & "
    + " & ".join(f"G F {cell(*p)}" for p in picks)
)
lines = [
    "# 50 robots in a 64 x 64 warehouse (a MovingAI map): reach the packing",
    "# station, never enter a spill, keep visiting four pick faces.",
    "environment:",
    "  grid:",
    "    map: warehouse64.map",
    "  groups:",
    f"    spill: [{', '.join(cell(*c) for c in spills)}]",
    "robots:",
]
for k, (x, y) in enumerate(starts):
    lines.append(f"  - {{name: R{k + 1}, start: {cell(x, y)}}}")
lines.append(f'task: "{task}"')
with open(f"{out}/mission.yaml", "w") as f:
    f.write("\n".join(lines) + "\n")
