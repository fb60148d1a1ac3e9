#!/usr/bin/env python3
"""Plans a corpus of general missions (general_mission.py: templates x maps
x team sizes x seeds) with `ltlteam plan --time-limit T` and reports, by
team size and by template, how many get a verified plan within 1 s, 10 s
and the limit (the time of the first improvement), the objective/bound
ratio (median and worst) and the peak RSS.

Usage: general_table.py [--sizes 10,20] [--maps grid16,warehouse-10-20-10-2-1]
         [--templates all] [--seeds 1] [--time-limit 10] [--out rows.tsv]
The MovingAI maps are read from examples/movingai/; gridK is an open grid.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..")
sys.path.insert(0, HERE)
from general_mission import TEMPLATES  # noqa: E402


def run(binary, mission, limit):
    cmd = ["/usr/bin/time", "-f", "%e %M", binary, "plan", "-q", "--json", "--time-limit", str(limit), mission]
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall, rss = p.stderr.strip().split("\n")[-1].split()
    row = {"rc": p.returncode, "wall": float(wall), "rss_mb": int(rss) / 1024}
    try:
        d = json.loads(p.stdout)
    except json.JSONDecodeError:
        row.update(status="error", first=None, objective=None, bound=None)
        return row
    imp = d.get("improvements") or []
    cost = d.get("cost") or {}
    row.update(
        status=d["status"],
        first=imp[0]["time_ms"] / 1e3 if imp else (d["stats"]["time_ms"] / 1e3 if cost else None),
        objective=cost.get("objective"),
        bound=d.get("lower_bound"),
        reason=d.get("reason", "")[:80],
        by=imp[-1].get("by", "") if imp else ("exact" if cost else ""),
        monotone=all(b["lower_bound"] >= a["lower_bound"] for a, b in zip(imp, imp[1:]))
        and (d.get("lower_bound") is None or not imp or d["lower_bound"] >= imp[-1]["lower_bound"]),
    )
    return row


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", default="10,20,50")
    ap.add_argument("--maps", default="grid16,grid32")
    ap.add_argument("--templates", default="all")
    ap.add_argument("--seeds", default="1")
    ap.add_argument("--time-limit", type=float, default=10)
    ap.add_argument("--binary", default=os.path.join(ROOT, "target", "release", "ltlteam"))
    ap.add_argument("--out")
    a = ap.parse_args()
    templates = sorted(TEMPLATES) if a.templates == "all" else a.templates.split(",")
    rows = []
    work = tempfile.mkdtemp(prefix="general-")
    out = open(a.out, "w") if a.out else None
    cols = ["map", "n", "template", "seed", "status", "rc", "first", "objective", "bound", "wall", "rss_mb", "by", "monotone", "reason"]
    if out:
        out.write("\t".join(cols) + "\n")
    for m in a.maps.split(","):
        mp = m if m.startswith("grid") else os.path.join(ROOT, "examples", "movingai", m + ".map")
        for n in map(int, a.sizes.split(",")):
            for t in templates:
                for seed in map(int, a.seeds.split(",")):
                    path = os.path.join(work, f"{m}-{n}-{t}-{seed}.yaml")
                    text = subprocess.run(
                        [sys.executable, os.path.join(HERE, "general_mission.py"), mp, str(n), str(seed), t, "--map-dir", work],
                        capture_output=True, text=True, check=True,
                    ).stdout
                    with open(path, "w") as f:
                        f.write(text)
                    row = {"map": m, "n": n, "template": t, "seed": seed, **run(a.binary, path, a.time_limit)}
                    rows.append(row)
                    line = "\t".join(str(row.get(c, "")) for c in cols)
                    print(line, flush=True)
                    if out:
                        out.write(line + "\n")
                        out.flush()
    summary(rows, a.time_limit)


def summary(rows, limit):
    def stats(rs):
        planned = [r for r in rs if r["objective"] is not None]
        within = lambda s: sum(1 for r in planned if r["first"] is not None and r["first"] <= s)
        ratios = [r["objective"] / r["bound"] for r in planned if r["bound"]]
        med = statistics.median(ratios) if ratios else float("nan")
        worst = max(ratios) if ratios else float("nan")
        rss = max(r["rss_mb"] for r in rs)
        return f"{len(rs)}\t{within(1)}\t{within(10)}\t{len(planned)}\t{med:.3f}\t{worst:.3f}\t{rss:.0f}"

    print(f"\nkey\tmissions\tplanned<=1s\tplanned<=10s\tplanned<={limit:g}s\tratio_median\tratio_worst\trss_max_mb")
    for n in sorted({r["n"] for r in rows}):
        print(f"N={n}\t" + stats([r for r in rows if r["n"] == n]))
    for t in sorted({r["template"] for r in rows}):
        print(f"{t}\t" + stats([r for r in rows if r["template"] == t]))
    print("all\t" + stats(rows))
    by = {}
    for r in rows:
        by[r.get("by") or "none"] = by.get(r.get("by") or "none", 0) + 1
    print("the answer's planner: " + ", ".join(f"{k} {v}" for k, v in sorted(by.items())))
    print("bounds that went down: " + str(sum(1 for r in rows if r.get("monotone") is False)))


if __name__ == "__main__":
    main()
