#!/usr/bin/env python3
"""Random-instance families for the exact search: fresh seeds of
grid_mission.py (other obstacles, other targets), each planned under a
time limit, with the distribution of the outcomes.

usage: families.py [--count N] [--first-seed S] [--time-limit T]
                   [--family NAME]... [--ltlteam PATH] [--jsonl OUT]

Families (K, robots, task kind):
  9x9-4-paper      9 4 paper
  16x16-3-paper    16 3 paper
  16x16-4-surveil4 16 4 surveil4

For each instance: status, whether proven optimal, objective, lower
bound, objective/bound, time to the first plan and in all. The summary
gives the fraction proven optimal and the median and worst
objective/bound.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
FAMILIES = {
    "9x9-4-paper": (9, 4, "paper"),
    "16x16-3-paper": (16, 3, "paper"),
    "16x16-4-surveil4": (16, 4, "surveil4"),
}


def run(binary, k, robots, kind, seed, limit, tmp):
    mission = os.path.join(tmp, f"m-{k}-{robots}-{kind}-{seed}.yaml")
    with open(mission, "w") as f:
        subprocess.run(
            [sys.executable, os.path.join(HERE, "grid_mission.py"), str(k), str(robots), kind, str(seed)],
            stdout=f,
            check=True,
        )
    out = os.path.join(tmp, "plan.json")
    if os.path.exists(out):
        os.remove(out)
    t0 = time.monotonic()
    p = subprocess.run(
        [binary, "plan", mission, "--time-limit", str(limit), "-o", out],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    wall = time.monotonic() - t0
    row = {"seed": seed, "exit": p.returncode, "wall_s": round(wall, 3)}
    if not os.path.exists(out):
        row["status"] = "error"
        row["stderr"] = p.stderr[-400:]
        return row
    d = json.load(open(out))
    row["status"] = d["status"]
    row["optimal"] = bool(d.get("optimal"))
    cost = d.get("cost")
    if cost:
        row["objective"] = cost["objective"]
        lb = d.get("lower_bound")
        row["bound"] = lb
        if lb:
            row["ratio"] = round(cost["objective"] / lb, 4)
    imp = d.get("improvements") or []
    row["first_ms"] = imp[0]["time_ms"] if imp else (d["stats"]["time_ms"] if cost else None)
    row["time_ms"] = d["stats"]["time_ms"]
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--count", type=int, default=30)
    ap.add_argument("--first-seed", type=int, default=1000)
    ap.add_argument("--time-limit", type=float, default=10)
    ap.add_argument("--family", action="append", choices=sorted(FAMILIES))
    ap.add_argument("--ltlteam", default=os.path.join(HERE, "..", "target", "release", "ltlteam"))
    ap.add_argument("--jsonl")
    a = ap.parse_args()
    out = open(a.jsonl, "w") if a.jsonl else None
    with tempfile.TemporaryDirectory() as tmp:
        for name in a.family or list(FAMILIES):
            k, robots, kind = FAMILIES[name]
            rows = []
            for i in range(a.count):
                row = run(a.ltlteam, k, robots, kind, a.first_seed + i, a.time_limit, tmp)
                row["family"] = name
                rows.append(row)
                if out:
                    out.write(json.dumps(row) + "\n")
                    out.flush()
            proven = sum(1 for r in rows if r.get("optimal"))
            infeasible = sum(1 for r in rows if r["status"] == "infeasible")
            ratios = [r["ratio"] for r in rows if "ratio" in r]
            noplan = sum(1 for r in rows if r["status"] not in ("infeasible",) and "objective" not in r)
            firsts = [r["first_ms"] for r in rows if r.get("first_ms") is not None]
            print(
                f"{name}: {len(rows)} instances, limit {a.time_limit:g} s: "
                f"proven optimal {proven}, infeasible (proven) {infeasible}, no plan {noplan}; "
                + (f"objective/bound median {statistics.median(ratios):.3f}, worst {max(ratios):.3f}; " if ratios else "")
                + (f"first plan median {statistics.median(firsts):.0f} ms, worst {max(firsts):.0f} ms" if firsts else "")
            )
            sys.stdout.flush()


if __name__ == "__main__":
    main()
