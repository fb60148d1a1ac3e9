#!/usr/bin/env python3
"""The benchmark ladder: k x k grids with about 10% obstacles, teams of 2 to 6
robots, several task kinds. Each mission is planned by the A* search and by
the explicit Dijkstra search (the reference), each under a time limit, and a
TSV table is printed: grid, robots, task, then for A* the status, objective,
states expanded and stored, partial nodes, time and peak memory, then the same
for Dijkstra, then the ratios Dijkstra / A* of time and stored states (only
when both finished) and whether the objectives agree.

usage: scripts/ladder.py [--limit SECONDS] [--memory 8G] [--sizes 4,6,9]
                         [--robots 2,3] [--kinds reach-avoid,surveil3]
                         [--no-dijkstra] [--previous OTHER-BIN]
With --previous, another build (say the previous version) plans each mission
by A* as well, and the table gains its status, time and the ratio of its time
to this build's.
Large teams (plans from prioritised routing, with their gap to the bound):
  scripts/ladder.py --sizes 32 --robots 8,10,20,50 --kinds surveil4,surveil6-pair --no-dijkstra --limit 60
Build first: cargo build --release -p ltlteam
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "target", "release", "ltlteam")
KINDS = "reach-avoid,sequence,surveil2,surveil3,surveil4,paper"
FIGURES = ["status", "objective", "lower_bound", "expanded", "stored", "partial", "time_ms", "peak_mib"]


def run(mission, search, limit, memory, binary=BIN):
    """Plans one mission; returns a dict of figures."""
    with tempfile.NamedTemporaryFile("r", suffix=".mem") as mem:
        cmd = ["/usr/bin/time", "-f", "%M", "-o", mem.name, binary, "plan", mission,
               "--json", "--quiet", "--search", search, "--time-limit", str(limit),
               "--memory-limit", memory]
        p = subprocess.run(cmd, capture_output=True, text=True)
        lines = [l for l in open(mem.name).read().split("\n") if l.strip().isdigit()]
        peak = int(lines[-1]) // 1024 if lines else None
    try:
        v = json.loads(p.stdout)
    except json.JSONDecodeError:
        return {"status": "error", "peak_mib": peak}
    s = v.get("stats", {})
    return {
        "status": v["status"],
        "objective": v.get("cost", {}).get("objective"),
        "lower_bound": v.get("lower_bound"),
        "expanded": s.get("expanded"),
        "stored": s.get("product_states"),
        "partial": s.get("partial_nodes"),
        "time_ms": s.get("time_ms"),
        "peak_mib": peak,
    }


def fmt(x):
    if x is None:
        return "-"
    if isinstance(x, float):
        return f"{x:.1f}"
    return str(x)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--limit", type=float, default=60)
    ap.add_argument("--sizes", default="4,6,9,12,16,20")
    ap.add_argument("--robots", default="2,3,4,5,6")
    ap.add_argument("--kinds", default=KINDS)
    ap.add_argument("--memory", default="8G", help="--memory-limit for each run")
    ap.add_argument("--no-dijkstra", action="store_true")
    ap.add_argument("--previous", help="another ltlteam binary to time against")
    a = ap.parse_args()
    if not os.path.exists(BIN):
        sys.exit(f"{BIN} is missing: run cargo build --release -p ltlteam")
    cols = ["grid", "robots", "task"]
    for e in ["astar", "dijkstra"]:
        cols += [f"{e}_{c}" for c in FIGURES]
    cols += ["astar_objective_over_bound", "time_ratio", "stored_ratio", "same_objective"]
    if a.previous:
        cols += ["previous_status", "previous_objective", "previous_time_ms", "previous_time_ratio"]
    print("\t".join(cols), flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        for k in [int(x) for x in a.sizes.split(",")]:
            for n in [int(x) for x in a.robots.split(",")]:
                for kind in a.kinds.split(","):
                    m = os.path.join(tmp, f"g{k}_{n}_{kind}.yaml")
                    with open(m, "w") as f:
                        subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "grid_mission.py"),
                                        str(k), str(n), kind], stdout=f, check=True)
                    rows = {"astar": run(m, "astar", a.limit, a.memory)}
                    rows["dijkstra"] = ({"status": "skipped"} if a.no_dijkstra
                                        else run(m, "dijkstra", a.limit, a.memory))
                    out = [f"{k}x{k}", str(n), kind]
                    for e in ["astar", "dijkstra"]:
                        r = rows[e]
                        out += [fmt(r.get(c)) for c in FIGURES]
                    ra, rd = rows["astar"], rows["dijkstra"]
                    ob, lb = ra.get("objective"), ra.get("lower_bound")
                    out.append(fmt(ob / lb) if ob is not None and lb else "-")
                    done = ra["status"] == "found" and rd["status"] == "found"
                    out.append(fmt(rd["time_ms"] / max(ra["time_ms"], 1e-3)) if done else "-")
                    out.append(fmt(rd["stored"] / max(ra["stored"], 1)) if done else "-")
                    out.append(("yes" if ra["objective"] == rd["objective"] else "NO") if done else "-")
                    if a.previous:
                        rp = run(m, "astar", a.limit, a.memory, a.previous)
                        both = ra["status"] == "found" and rp["status"] == "found"
                        out += [rp["status"], fmt(rp.get("objective")), fmt(rp.get("time_ms")),
                                fmt(rp["time_ms"] / max(ra["time_ms"], 1e-3)) if both else "-"]
                    print("\t".join(out), flush=True)


if __name__ == "__main__":
    main()
