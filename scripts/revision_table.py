#!/usr/bin/env python3
"""Revisions of fleets on the MovingAI maps: for each map and team size,
two missions (movingai_mission.py, seeded): labelled goals held for good
and surveillance (visits), each planned under a time limit, then revised
at step 10 from that plan: a cell blocked on a robot's way (the first
cell of the run after step 10 where a robot stands that no robot starts
in, stands in at step 10 or ends in, and the task does not name) on both, and a robot lost on the
visits (a lost robot of labelled goals leaves its goal unreachable: the
task becomes infeasible). Each revision under the same time limit; the
revised plan is verified (`ltlteam verify`); for a block, a fresh `plan`
of the changed mission (the team starting where it stands, the cell
forbidden) under the same limit gives the objective to compare with.

usage: revision_table.py [--maps M,...] [--sizes N,...] [--seed S]
                         [--time-limit T] [--bin PATH] [--at K]

Prints a Markdown table: the plan's time and objective, then per
revision its exit, status, wall time, objective, bound, the document's
size and whether verify accepts it.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
MAPS = os.path.join(HERE, "..", "examples", "movingai")


def timed(cmd):
    start = time.monotonic()
    p = subprocess.run(["/usr/bin/time", "-f", "%M", *cmd], capture_output=True, text=True)
    rss = p.stderr.strip().splitlines()[-1] if p.stderr.strip() else "0"
    return p.returncode, time.monotonic() - start, int(rss) if rss.isdigit() else 0, p


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--maps", default="warehouse-10-20-10-2-1,room-64-64-8,random-64-64-10,den312d")
    ap.add_argument("--sizes", default="200,500,1000")
    ap.add_argument("--seed", type=int, default=41)
    ap.add_argument("--time-limit", type=float, default=10)
    ap.add_argument("--at", type=int, default=10)
    ap.add_argument("--bin", default="target/release/ltlteam")
    args = ap.parse_args()
    tmp = tempfile.mkdtemp()
    print(f"seed {args.seed}, --time-limit {args.time_limit}, revised --at {args.at}")
    print("| map | N | plan s | plan objective | change | exit | status | wall s | RSS MiB | objective | bound | fresh plan | doc KB | verify |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for name in args.maps.split(","):
        for n, form in [(int(n), f) for n in args.sizes.split(",") for f in ("labeled", "visits")]:
            mission = os.path.join(tmp, f"{name}-{n}-{form}.yaml")
            text = subprocess.run(
                [sys.executable, os.path.join(HERE, "movingai_mission.py"),
                 os.path.join(MAPS, name + ".map"), str(n), str(args.seed), form,
                 "--map-name", os.path.abspath(os.path.join(MAPS, name + ".map"))],
                check=True, capture_output=True, text=True).stdout
            with open(mission, "w") as f:
                f.write(text)
            plan = os.path.join(tmp, f"{name}-{n}-{form}.plan.json")
            code, wall, rss, _ = timed([args.bin, "plan", mission, "--time-limit", str(args.time_limit),
                                        "-q", "-o", plan])
            if code not in (0, 3) or not os.path.exists(plan):
                print(f"| {name} | {n} {form} | {wall:.2f} | no plan (exit {code}) | | | | | | | | | |")
                continue
            doc = json.load(open(plan))
            configs = (doc.get("prefix") or []) + doc["suffix"]
            robots = doc["robots"]
            k = min(args.at, len(configs) - 1)
            # A cell on a robot's way: where some robot stands after step
            # k, and no robot starts or ends.
            fixed = set(configs[0]) | set(configs[-1]) | set(configs[k])
            # Not a cell the task names (blocking one it visits makes it
            # infeasible, which is not what this measures).
            named = set(re.findall(r"c\d+_\d+", text.split("task:", 1)[1]))
            block = next((q for c in configs[k + 1:] for q in c if q not in fixed and q not in named), None)
            changes = [("lose " + robots[0], ["--lose", robots[0]])] if form == "visits" else []
            if block is not None:
                changes.insert(0, ("block " + block, ["--block", block]))
            for label, opts in changes:
                out = os.path.join(tmp, f"{name}-{n}-{form}.revised.json")
                if os.path.exists(out):
                    os.remove(out)
                code, wall_r, rss_r, p = timed([args.bin, "revise", mission, plan, "--at", str(k), *opts,
                                                "--time-limit", str(args.time_limit), "-q", "-o", out])
                if not os.path.exists(out):
                    reason = (p.stderr.strip().splitlines() or [""])[0][:60]
                    print(f"| {name} | {n} {form} | {wall:.2f} | {doc['cost']['objective']} | {label} | {code} | "
                          f"{reason} | {wall_r:.2f} | {rss_r // 1024} | | | | | |", flush=True)
                    continue
                r = json.load(open(out))
                v = subprocess.run([args.bin, "verify", mission, out, "-q"], capture_output=True, text=True)
                # A fresh plan of the changed mission, same limit: the team
                # starting where it stands at step k, the blocked cell
                # forbidden (`& G !cell`). (For a lost robot there is no
                # mission that says it: left out.)
                fresh = ""
                if opts[0] == "--block":
                    starts = {robots[i]: q for i, q in enumerate(configs[k])}
                    lines = []
                    for line in text.splitlines():
                        m = re.match(r"  - \{name: (\S+), start: \S+\}", line)
                        if m:
                            line = f"  - {{name: {m.group(1)}, start: {starts[m.group(1)]}}}"
                        elif line.startswith("task: "):
                            body = line[len("task: "):].strip().strip('"')
                            line = f'task: "({body}) & G !{opts[1]}"'
                        lines.append(line)
                    changed = os.path.join(tmp, f"{name}-{n}-{form}.changed.yaml")
                    with open(changed, "w") as f:
                        f.write("\n".join(lines) + "\n")
                    fc, fw, _, fp = timed([args.bin, "plan", changed, "--time-limit", str(args.time_limit),
                                           "-q", "--json"])
                    try:
                        fd = json.loads(fp.stdout)
                        fresh = f"{(fd.get('cost') or {}).get('objective')} ({fw:.1f} s)"
                    except json.JSONDecodeError:
                        fresh = f"exit {fc}"
                cost = (r.get("cost") or {}).get("objective")
                ok = "-" if r.get("suffix") is None else ("yes" if v.returncode == 0 else "NO")
                print(f"| {name} | {n} {form} | {wall:.2f} | {doc['cost']['objective']} | {label} | {code} | "
                      f"{r.get('status')} | {wall_r:.2f} | {rss_r // 1024} | {cost} | {r.get('lower_bound')} | "
                      f"{fresh} | {os.path.getsize(out) // 1024} | {ok} |", flush=True)


if __name__ == "__main__":
    main()
