#!/usr/bin/env python3
"""A mission on a MovingAI map: N robots on random distinct free cells,
N distinct goal cells (seeded), and a task in one of four forms:

  labeled     F G (R1@g1 & ... & RN@gN)
  per-robot   F G R1@g1 & ... & F G RN@gN
  anonymous   F G (g1 & ... & gN)
  counting    F G goals>=N   (a group of the N goal cells)
  visits      surveillance of K cells (--targets K, default 2N or half
              the cells left on small maps), each
              visited again and again, and K/10 other cells never
              entered: G F t1 & ... & G F tK & G !x1 & ... & G !xM
              (--held H: also F G (R1@h1 & ... & RH@hH); --meetings M:
              also M pairs of cells, each taken at one instant again
              and again, G F (a1 & b1) & ... & G F (aM & bM))
  ltl         what MAPF solvers cannot express: surveillance of four
              aisles (groups of the longest horizontal runs of free
              cells, spread over the map), a pair of neighbouring cells
              that must be taken together again and again, R1 patrolling
              the free cells nearest two opposite corners, and a zone
              (a block of cells near the middle) avoided:
              G F aisle1 & ... & G F aisle4 & G F (p & q)
              & G F R1@corner1 & G F R1@corner2 & G !zone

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
    ap.add_argument("form", choices=["labeled", "per-robot", "anonymous", "counting", "visits", "ltl"])
    ap.add_argument("--targets", type=int, help="cells visited forever (the visits form)")
    ap.add_argument("--meetings", type=int, default=0, help="pairs of cells taken at one instant again and again (the visits form): G F (a1 & b1) & ...")
    ap.add_argument("--held", type=int, default=0, help="robots R1..RH that also hold goals of their own for good (the visits form): F G (R1@h1 & ... & RH@hH)")
    ap.add_argument("--map-name", help="the map's path as the mission names it")
    ap.add_argument("--scen", help="also write the starts and goals as a MovingAI scenario")
    a = ap.parse_args()
    cells = free_cells(a.map)
    rnd = random.Random(a.seed)
    groups = {}
    if a.form == "ltl":
        free = set(cells)
        w = max(x for x, _ in cells) + 1
        h = max(y for _, y in cells) + 1
        runs = []
        for y in range(h):
            x = 0
            while x < w:
                if (x, y) in free:
                    x0 = x
                    while (x, y) in free:
                        x += 1
                    if x - x0 >= 6:
                        runs.append([(c, y) for c in range(x0, x)])
                x += 1
        runs.sort(key=lambda r: (-len(r), r[0][1], r[0][0]))
        longest = runs[: max(4, len(runs) // 3)]
        longest.sort(key=lambda r: (r[0][1], r[0][0]))
        step = len(longest) / 4
        for k in range(4):
            groups[f"aisle{k + 1}"] = longest[int(k * step + step / 2)][:10]
        mx, my = w // 2, h // 2
        zone = sorted((c for c in cells if abs(c[0] - mx) <= 2 and abs(c[1] - my) <= 2))
        groups["zone"] = zone
        taken = set(zone)
        pairs = [(c, (c[0] + 1, c[1])) for c in cells if (c[0] + 1, c[1]) in free and c not in taken and (c[0] + 1, c[1]) not in taken]
        pq = rnd.choice(pairs)
        corner1 = min(cells, key=lambda c: (c[0] + c[1], c))
        corner2 = max(cells, key=lambda c: (c[0] + c[1], c))
        cells = [c for c in cells if c not in taken]
    if a.form == "visits":
        k = a.targets or min(2 * a.n, (len(cells) - a.n) // 2)
        picked = rnd.sample(cells, a.n + k + a.held + 2 * a.meetings + k // 10)
        starts, goals = picked[: a.n], picked[a.n : a.n + k]
        holds = picked[a.n + k : a.n + k + a.held]
        meets = picked[a.n + k + a.held : a.n + k + a.held + 2 * a.meetings]
        picked = picked[: a.n + k] + picked[a.n + k + a.held + 2 * a.meetings :]
        # Avoided cells that keep every start and goal reachable from the
        # first start (a task that a wall of them made infeasible tests
        # nothing here).
        free, avoided = set(cells), []
        wanted = set(starts) | set(goals) | set(holds) | set(meets)
        for x in picked[a.n + k :]:
            free.discard(x)
            seen, todo = {starts[0]}, [starts[0]]
            while todo:
                cx, cy = todo.pop()
                for nb in ((cx + 1, cy), (cx - 1, cy), (cx, cy + 1), (cx, cy - 1)):
                    if nb in free and nb not in seen:
                        seen.add(nb)
                        todo.append(nb)
            if wanted <= seen:
                avoided.append(x)
            else:
                free.add(x)
    else:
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
    elif a.form == "counting":
        task = f"F G goals>={a.n}"
    elif a.form == "visits":
        pairs = [f"G F ({name(meets[2 * j])} & {name(meets[2 * j + 1])})" for j in range(a.meetings)]
        task = " & ".join([f"G F {name(g)}" for g in goals] + pairs + [f"G !{name(x)}" for x in avoided])
        if holds:
            task = "F G (" + " & ".join(f"R{i + 1}@{name(h)}" for i, h in enumerate(holds)) + ") & " + task
    else:
        task = (
            " & ".join(f"G F aisle{k + 1}" for k in range(4))
            + f" & G F ({name(pq[0])} & {name(pq[1])}) & G F R1@{name(corner1)} & G F R1@{name(corner2)} & G !zone"
        )
    print(f"# {a.n} robots on {os.path.basename(a.map)}, seed {a.seed}, {a.form} goals")
    print("environment:")
    print("  grid:")
    print(f"    map: {a.map_name or a.map}")
    if a.form == "counting":
        print("  groups:")
        print("    goals: [" + ", ".join(name(g) for g in goals) + "]")
    if groups:
        print("  groups:")
        for g, cs in groups.items():
            print(f"    {g}: [" + ", ".join(name(c) for c in cs) + "]")
    print("robots:")
    for r, s in zip(robots, starts):
        print(f"  - {{name: {r}, start: {name(s)}}}")
    print(f'task: "{task}"')


if __name__ == "__main__":
    main()
