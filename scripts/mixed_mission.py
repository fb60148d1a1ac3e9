#!/usr/bin/env python3
"""Writes a k x k grid mission for a mixed team: about 10% obstacle cells
that ground robots may not enter and drones fly over (at half the cost),
2 ground robots and 2 drones, and surveillance of 3 regions, the third by
the named robot g1. With --all-named, tautologies name the other three
robots too, so that no two robots are interchangeable.

usage: mixed_mission.py K [--all-named] [SEED] > mission.yaml
"""
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from gridgen import obstacles  # noqa: E402

args = [a for a in sys.argv[1:] if not a.startswith("--")]
all_named = "--all-named" in sys.argv
k = int(args[0])
rng = random.Random(int(args[1]) if len(args) > 1 else 7)
cells, blocked, free = obstacles(k, rng)
name = lambda c: f"c{c[0]}_{c[1]}"
starts = free[:4]
goals = [name(c) for c in rng.sample([c for c in free if c not in starts], 3)]
robots = [("g1", "ground"), ("g2", "ground"), ("d1", "drone"), ("d2", "drone")]
task = f"G F {goals[0]} & G F {goals[1]} & G F g1@{goals[2]}"
if all_named:
    task += "".join(f" & G ({r}@{goals[0]} | !{r}@{goals[0]})" for r, _ in robots[1:])
print(f"# {k}x{k} grid, {len(blocked)} obstacle cells only drones fly over; 2 ground robots, 2 drones")
print("environment:")
print("  regions: [" + ", ".join(name(c) for c in cells) + "]")
print("  edges:")
for (x, y) in cells:
    for d in ((1, 0), (0, 1)):
        n = (x + d[0], y + d[1])
        if n[0] < k and n[1] < k:
            print(f"    - [{name((x, y))}, {name(n)}]")
print("  groups:")
print("    obstacles: [" + ", ".join(name(c) for c in sorted(blocked)) + "]")
print("    floor: [" + ", ".join(name(c) for c in free) + "]")
print("classes:")
print("  ground:")
print("    regions: [floor]")
print("  drone:")
print("    cost_factor: 0.5")
print("robots:")
for (r, c), s in zip(robots, starts):
    print(f"  - {{name: {r}, start: {name(s)}, class: {c}}}")
print(f'task: "{task}"')
