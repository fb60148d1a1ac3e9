#!/usr/bin/env python3
"""Big fleets on MovingAI maps: for each map, team size and goal form, a
mission from movingai_mission.py (seeded), planned by ltlteam under a time
limit; and, given --lacam3, LaCAM3 on the same starts and goals.

usage: fleet_table.py [--maps M,...] [--sizes N,...] [--forms F,...]
                      [--seed S] [--time-limit T] [--ltlteam PATH]
                      [--lacam3 PATH] [--jsonl OUT]

Prints a Markdown table: status, time to the first verified plan,
objective (moves), bound, gap, peak RSS; for LaCAM3 (labelled goals; the
per-robot form is the same instance) the time to its first solution, its
moves (position changes, as ltlteam counts them) at the first solution and
at the time limit, and ltlteam's moves over LaCAM3's final moves.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
MAPS = os.path.join(HERE, "..", "examples", "movingai")


def run_ltlteam(binary, mission, limit, out):
    if os.path.exists(out):
        os.remove(out)
    p = subprocess.run(
        ["/usr/bin/time", "-f", "%M", binary, "plan", mission, "--time-limit", str(limit), "-o", out],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    rss = int(p.stderr.strip().split("\n")[-1]) // 1024
    if not os.path.exists(out):
        return {"status": "error", "rss_mb": rss, "stderr": p.stderr[-300:]}
    d = json.load(open(out))
    row = {"status": d["status"], "rss_mb": rss, "time_ms": d["stats"]["time_ms"]}
    imp = d.get("improvements") or []
    if d.get("cost"):
        row["objective"] = d["cost"]["objective"]
        row["first_ms"] = imp[0]["time_ms"] if imp else d["stats"]["time_ms"]
        row["first_objective"] = imp[0]["objective"] if imp else d["cost"]["objective"]
    if d.get("lower_bound") is not None:
        row["bound"] = d["lower_bound"]
    return row


def run_lacam3(binary, mapfile, scen, n, limit, out):
    p = subprocess.run(
        [binary, "-m", mapfile, "-i", scen, "-N", str(n), "-t", str(limit), "-o", out],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    if p.returncode != 0 or not os.path.exists(out):
        return {"lacam3": "error"}
    keys = {}
    solution = []
    with open(out) as f:
        lines = f.read().split("\n")
    for i, l in enumerate(lines):
        if l.startswith("solution="):
            solution = [x.split(":", 1)[1] for x in lines[i + 1 :] if ":" in x]
            break
        if "=" in l:
            k, v = l.split("=", 1)
            keys[k] = v
    if keys.get("solved") != "1":
        return {"lacam3": "unsolved"}
    configs = [c.strip().strip(",").split("),(") for c in solution]
    moves = sum(sum(1 for a, b in zip(x, y) if a != b) for x, y in zip(configs, configs[1:]))
    return {
        "lacam3_first_ms": int(keys["comp_time_initial_solution"]),
        "lacam3_first_loss": int(keys["cost_initial_solution"]),
        "lacam3_moves": moves,
        "lacam3_soc": int(keys["soc"]),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--maps", default="warehouse-10-20-10-2-1,random-64-64-10,room-64-64-8,den312d")
    ap.add_argument("--sizes", default="10,50,100,200,500,1000")
    ap.add_argument("--forms", default="labeled,per-robot,anonymous,counting")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--time-limit", type=float, default=10)
    ap.add_argument("--ltlteam", default=os.path.join(HERE, "..", "target", "release", "ltlteam"))
    ap.add_argument("--lacam3")
    ap.add_argument("--jsonl")
    a = ap.parse_args()
    log = open(a.jsonl, "w") if a.jsonl else None
    print("| map | N | form | status | first plan ms | first | objective | bound | gap | RSS MB | LaCAM3 first ms | LaCAM3 moves | moves / LaCAM3 |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for m in a.maps.split(","):
            mapfile = os.path.abspath(os.path.join(MAPS, m + ".map"))
            for n in map(int, a.sizes.split(",")):
                lacam = None
                for form in a.forms.split(","):
                    mission = os.path.join(tmp, f"{m}-{n}-{form}.yaml")
                    scen = os.path.join(tmp, f"{m}-{n}.scen")
                    with open(mission, "w") as f:
                        subprocess.run(
                            [sys.executable, os.path.join(HERE, "movingai_mission.py"), mapfile, str(n), str(a.seed), form,
                             "--map-name", mapfile, "--scen", scen],
                            stdout=f,
                            check=True,
                        )
                    row = run_ltlteam(a.ltlteam, mission, a.time_limit, os.path.join(tmp, "plan.json"))
                    if a.lacam3 and form in ("labeled", "per-robot"):
                        if lacam is None:
                            lacam = run_lacam3(a.lacam3, mapfile, scen, n, a.time_limit, os.path.join(tmp, "l3.txt"))
                        row.update(lacam)
                    row.update({"map": m, "n": n, "form": form})
                    if log:
                        log.write(json.dumps(row) + "\n")
                        log.flush()
                    obj, lb = row.get("objective"), row.get("bound")
                    gap = f"{obj / lb:.3f}" if obj and lb else "-"
                    lm = row.get("lacam3_moves")
                    ratio = f"{obj / lm:.3f}" if obj and lm else "-"
                    print(
                        f"| {m} | {n} | {form} | {row['status']} | {row.get('first_ms', '-') if row.get('first_ms') is None else round(row['first_ms'])} "
                        f"| {row.get('first_objective', '-')} | {obj if obj is not None else '-'} | {lb if lb is not None else '-'} | {gap} | {row['rss_mb']} "
                        f"| {row.get('lacam3_first_ms', '-')} | {lm if lm is not None else '-'} | {ratio} |"
                    )
                    sys.stdout.flush()


if __name__ == "__main__":
    main()
