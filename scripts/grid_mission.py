#!/usr/bin/env python3
"""Writes a k x k grid mission with about 10% obstacle cells (a group the
task avoids), for the benchmark ladder: 4-connected, regions named row by
row r1 .. r(k^2).

usage: grid_mission.py K ROBOTS TASK-KIND [SEED] > mission.yaml
TASK-KIND: reach-avoid, sequence, surveil2, surveil3, surveil4, paper,
  surveil6-pair (6 regions visited forever, and a pair that meets forever),
  meetM (M pairs of cells, each pair taken at one instant again and again:
  G F (a1 & b1) & ... & G F (aM & bM))
"""
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gridgen import obstacles  # noqa: E402

k, robots, kind = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
rng = random.Random(int(sys.argv[4]) if len(sys.argv) > 4 else 7)
cells, blocked, free = obstacles(k, rng)
# Row-major names r1 .. r(k^2): cell (x, y) is r(y k + x + 1).
name = lambda c: f"r{c[1] * k + c[0] + 1}"
starts = free[:robots]
goals = rng.sample([c for c in free if c not in starts], 8)
g = [name(c) for c in goals]
tasks = {
    "reach-avoid": f"F {g[0]} & G !obstacles",
    "sequence": f"F({g[0]} & F({g[1]} & F {g[2]})) & G !obstacles",
    "surveil2": f"G F {g[0]} & G F {g[1]} & G !obstacles",
    "surveil3": f"G F {g[0]} & G F {g[1]} & G F {g[2]} & G !obstacles",
    "surveil4": f"G F {g[0]} & G F {g[1]} & G F {g[2]} & G F {g[3]} & G !obstacles",
    "paper": f"F({g[0]} & {g[1]} & G F({g[2]} & {g[3]} & F({g[4]} & {g[3]}))) & G !obstacles",
    "surveil6-pair": " & ".join(f"G F {x}" for x in g[:6]) + f" & G F({g[6]} & {g[7]}) & G !obstacles",
}
if kind.startswith("meet"):
    m = int(kind[4:])
    pairs = [name(c) for c in rng.sample([c for c in free if c not in starts], 2 * m)]
    tasks[kind] = " & ".join(f"G F({pairs[2 * j]} & {pairs[2 * j + 1]})" for j in range(m)) + " & G !obstacles"
print(f"# {k}x{k} grid, {len(blocked)} obstacle cells, {robots} robots, task {kind}")
print("environment:")
print("  regions: [" + ", ".join(name(c) for c in cells) + "]")
print("  edges:")
for (x, y) in cells:
    for d in ((1, 0), (0, 1)):
        n = (x + d[0], y + d[1])
        if n in cells:
            print(f"    - [{name((x, y))}, {name(n)}]")
print("  groups:")
print("    obstacles: [" + ", ".join(name(c) for c in sorted(blocked, key=lambda c: (c[1], c[0]))) + "]")
print("robots:")
for i, s in enumerate(starts):
    print(f"  - {{name: R{i + 1}, start: {name(s)}}}")
print(f'task: "{tasks[kind]}"')
