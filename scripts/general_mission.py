#!/usr/bin/env python3
"""A mission with a general LTL task (beside the shapes the fleet planners
know): N robots on random distinct free cells of a MovingAI map or of an
open K x K grid, and one of the templates below over random cells (seeded),
all in the map's largest connected part.

  until-patrol      (!a U b) & G F a & G F c
  choice-meeting    G F ((a & b) | (c & d)) & G !zone
  leave-next        G (a -> X !a) & G F a & G F b
  exclusive-next    G F a & G F b & G !(a & b) & G (a -> X (b | c))
  ordered-forever   G F (a & F (b & F c))
  response-sequence G (a -> F (b & F c)) & G F a
  paper             F (a & b & G F (c & d & F (e & d))) & G !zone
  count             G F pair>=2 & G F b & G !zone   (pair: two cells)
  named             G F R1@a & G F R2@b & G F c & G !zone
  persist-choice    F G (a | b) & G F c
  until-in-patrol   G F (!zone U a) & G F b
  next-chain        F (a & X b) & G F c
  nested            G F (a & F b) & G !zone
  either-patrol     (G F a | G F b) & G F c

Usage: general_mission.py MAP N SEED TEMPLATE [--map-dir DIR] > mission.yaml
MAP is a MovingAI .map file or gridK (an open K x K grid, written as
gridK.map into --map-dir, default the current folder, which the mission
names). Cells are named cX_Y as the grid reader names them.
"""
import argparse
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from movingai_mission import free_cells as read_map  # noqa: E402

TEMPLATES = {
    "until-patrol": "(!{a} U {b}) & G F {a} & G F {c}",
    "choice-meeting": "G F (({a} & {b}) | ({c} & {d})) & G !zone",
    "leave-next": "G ({a} -> X !{a}) & G F {a} & G F {b}",
    "exclusive-next": "G F {a} & G F {b} & G !({a} & {b}) & G ({a} -> X ({b} | {c}))",
    "ordered-forever": "G F ({a} & F ({b} & F {c}))",
    "response-sequence": "G ({a} -> F ({b} & F {c})) & G F {a}",
    "paper": "F ({a} & {b} & G F ({c} & {d} & F ({e} & {d}))) & G !zone",
    "count": "G F pair>=2 & G F {b} & G !zone",
    "named": "G F R1@{a} & G F R2@{b} & G F {c} & G !zone",
    "persist-choice": "F G ({a} | {b}) & G F {c}",
    "until-in-patrol": "G F (!zone U {a}) & G F {b}",
    "next-chain": "F ({a} & X {b}) & G F {c}",
    "nested": "G F ({a} & F {b}) & G !zone",
    "either-patrol": "(G F {a} | G F {b}) & G F {c}",
}


def largest_part(cells):
    free, best = set(cells), []
    seen = set()
    for c in sorted(free):
        if c in seen:
            continue
        part, todo = [c], [c]
        seen.add(c)
        while todo:
            x, y = todo.pop()
            for nb in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
                if nb in free and nb not in seen:
                    seen.add(nb)
                    part.append(nb)
                    todo.append(nb)
        if len(part) > len(best):
            best = part
    return sorted(best)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("map")
    ap.add_argument("n", type=int)
    ap.add_argument("seed", type=int)
    ap.add_argument("template", choices=sorted(TEMPLATES))
    ap.add_argument("--map-dir", default=".")
    a = ap.parse_args()
    if a.map.startswith("grid") and a.map[4:].isdigit():
        k = int(a.map[4:])
        name = f"grid{k}.map"
        path = os.path.join(a.map_dir, name)
        with open(path, "w") as f:
            f.write(f"type octile\nheight {k}\nwidth {k}\nmap\n" + ("." * k + "\n") * k)
        cells, map_name = read_map(path), name
    else:
        cells, map_name = read_map(a.map), os.path.relpath(os.path.abspath(a.map), os.path.abspath(a.map_dir))
    cells = largest_part(cells)
    rnd = random.Random(f"{a.template}/{a.seed}")
    # The zone: a 2 x 2 block of cells away from the others (kept off
    # the starts and the task's cells).
    free = set(cells)
    blocks = [c for c in cells if all((c[0] + dx, c[1] + dy) in free for dx in (0, 1) for dy in (0, 1))]
    zx, zy = rnd.choice(blocks)
    zone = [(zx + dx, zy + dy) for dx in (0, 1) for dy in (0, 1)]
    rest = [c for c in cells if c not in zone and max(abs(c[0] - zx), abs(c[1] - zy)) > 2]
    picked = rnd.sample(rest, a.n + 6)
    starts, marks = picked[: a.n], picked[a.n :]
    name = lambda c: f"c{c[0]}_{c[1]}"
    cell = dict(zip("abcdef", (name(c) for c in marks)))
    task = TEMPLATES[a.template].format(**cell)
    print(f"# {a.n} robots on {os.path.basename(map_name)}, seed {a.seed}, template {a.template}")
    print("environment:")
    print("  grid:")
    print(f"    map: {map_name}")
    print("  groups:")
    print("    zone: [" + ", ".join(name(c) for c in zone) + "]")
    if a.template == "count":
        print(f"    pair: [{cell['d']}, {cell['e']}]")
    print("robots:")
    for i, s in enumerate(starts):
        print(f"  - {{name: R{i + 1}, start: {name(s)}}}")
    print(f'task: "{task}"')


if __name__ == "__main__":
    main()
