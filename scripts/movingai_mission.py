#!/usr/bin/env python3
"""A mission on a MovingAI map: N robots on random distinct free cells,
N distinct goal cells (seeded), and a task in one of four forms:

  labeled     F G (R1@g1 & ... & RN@gN)
  per-robot   F G R1@g1 & ... & F G RN@gN
  anonymous   F G (g1 & ... & gN)
  counting    F G goals>=N   (a group of the N goal cells)

Usage: movingai_mission.py MAP N SEED FORM [--scen OUT.scen] > mission.yaml
The mission names the map by its path relative to the output's folder
(give --map-name to override); cells are named cX_Y as the grid reader
names them. --scen also writes the same starts and goals (robot i to
goal i) as a MovingAI scenario, for MAPF solvers such as LaCAM3.
"""
import argparse
import os
import random


def free_cells(path):
    with open(path) as f:
        lines = f.read().split("\n")
    i = lines.index("map")
    rows = [l for l in lines[i + 1 :] if l]
    return [(x, y) for y, row in enumerate(rows) for x, ch in enumerate(row) if ch in ".G"]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("map")
    ap.add_argument("n", type=int)
    ap.add_argument("seed", type=int)
    ap.add_argument("form", choices=["labeled", "per-robot", "anonymous", "counting"])
    ap.add_argument("--map-name", help="the map's path as the mission names it")
    ap.add_argument("--scen", help="also write the starts and goals as a MovingAI scenario")
    a = ap.parse_args()
    cells = free_cells(a.map)
    rnd = random.Random(a.seed)
    picked = rnd.sample(cells, 2 * a.n)
    starts, goals = picked[: a.n], picked[a.n :]
    name = lambda c: f"c{c[0]}_{c[1]}"
    if a.scen:
        with open(a.map) as f:
            head = dict(l.split() for l in f.read().split("map")[0].strip().split("\n")[1:])
        with open(a.scen, "w") as f:
            f.write("version 1\n")
            for s, g in zip(starts, goals):
                f.write(f"0\t{os.path.basename(a.map)}\t{head['width']}\t{head['height']}\t{s[0]}\t{s[1]}\t{g[0]}\t{g[1]}\t0\n")
    robots = [f"R{i + 1}" for i in range(a.n)]
    if a.form == "labeled":
        task = "F G (" + " & ".join(f"{r}@{name(g)}" for r, g in zip(robots, goals)) + ")"
    elif a.form == "per-robot":
        task = " & ".join(f"F G {r}@{name(g)}" for r, g in zip(robots, goals))
    elif a.form == "anonymous":
        task = "F G (" + " & ".join(name(g) for g in goals) + ")"
    else:
        task = f"F G goals>={a.n}"
    print(f"# {a.n} robots on {os.path.basename(a.map)}, seed {a.seed}, {a.form} goals")
    print("environment:")
    print("  grid:")
    print(f"    map: {a.map_name or a.map}")
    if a.form == "counting":
        print("  groups:")
        print("    goals: [" + ", ".join(name(g) for g in goals) + "]")
    print("robots:")
    for r, s in zip(robots, starts):
        print(f"  - {{name: {r}, start: {name(s)}}}")
    print(f'task: "{task}"')


if __name__ == "__main__":
    main()
