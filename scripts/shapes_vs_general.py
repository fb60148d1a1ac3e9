#!/usr/bin/env python3
"""The shape planners against the general planner on the shapes' own tasks.

For each MovingAI map, team size and task form of movingai_mission.py
(labelled, per-robot, anonymous, counting, visits, the LTL task), one seeded
mission is planned twice with the same time limit: by `ltlteam plan` (the
strategy's route: shape planners first, then the general planner, the
cheapest verified plan kept) and by the general planner alone (the
`guided_alone` example of ltlteam-plan). Prints a tab-separated row per
mission: the route's answer and planner, the general planner's objective,
and which is cheaper.

Usage: shapes_vs_general.py [--maps room-64-64-8,warehouse-10-20-10-2-1]
    [--sizes 100,500] [--forms labeled,...] [--seed 11] [--time-limit 10]
    [--ltlteam PATH] [--guided PATH]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
FORMS = "labeled,per-robot,anonymous,counting,visits,ltl"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--maps", default="room-64-64-8,warehouse-10-20-10-2-1")
    ap.add_argument("--sizes", default="100,500")
    ap.add_argument("--forms", default=FORMS)
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--time-limit", type=float, default=10)
    ap.add_argument("--ltlteam", default=os.path.join(ROOT, "target/release/ltlteam"))
    ap.add_argument(
        "--guided", default=os.path.join(ROOT, "target/release/examples/guided_alone")
    )
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="shapes-")
    print("map\tn\tform\troute_objective\troute_by\troute_wall\tgeneral_objective\tgeneral_wall\tcheaper")
    for name in a.maps.split(","):
        path = os.path.join(ROOT, "examples/movingai", name + ".map")
        for n in [int(x) for x in a.sizes.split(",")]:
            for form in a.forms.split(","):
                mission = os.path.join(work, f"{name}-{n}-{form}.yaml")
                text = subprocess.run(
                    [sys.executable, os.path.join(HERE, "movingai_mission.py"), path,
                     str(n), str(a.seed), form, "--map-name", path],
                    capture_output=True, text=True, check=True).stdout
                with open(mission, "w") as f:
                    f.write(text)
                t = time.time()
                p = subprocess.run(
                    [a.ltlteam, "plan", "-q", "--json", "--time-limit", str(a.time_limit), mission],
                    capture_output=True, text=True)
                route_wall = time.time() - t
                try:
                    d = json.loads(p.stdout)
                except ValueError:
                    d = {}
                cost = d.get("cost") or {}
                ro = cost.get("objective")
                by = (d.get("improvements") or [{}])[-1].get("by", "") if ro is not None else ""
                g = subprocess.run([a.guided, mission, str(a.time_limit)],
                                   capture_output=True, text=True)
                try:
                    gd = json.loads(g.stdout)
                except ValueError:
                    # No model for the general planner (an automaton past
                    # its atoms, say): its message stands in the row.
                    gd = {"objective": None, "wall": "error: " + g.stderr.strip()[:80]}
                go = gd.get("objective")
                if ro is None and go is None:
                    cheaper = "neither planned"
                elif go is None or (ro is not None and ro < go):
                    cheaper = "route"
                elif ro is None or go < ro:
                    cheaper = "general"
                else:
                    cheaper = "same"
                print(f"{name}\t{n}\t{form}\t{ro}\t{by}\t{route_wall:.2f}\t{go}\t{gd.get('wall')}\t{cheaper}",
                      flush=True)


if __name__ == "__main__":
    main()
