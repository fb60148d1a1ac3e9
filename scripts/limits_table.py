#!/usr/bin/env python3
"""Each limit asked against what was observed: time (1 s, 10 s, and 60 s
with --long), memory (256M, 1G, 4G), states and Ctrl-C, on hard rungs, a
slow-translation task and general fleet missions (200 and 500 robots on
the warehouse, seeded), with both engines; --load N keeps N busy
processes running beside each run. Prints a Markdown table with the
observed figure over the asked one.

    cargo build --release -p ltlteam
    python3 scripts/limits_table.py --bin target/release/ltlteam --load 1
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

RUNGS = [
    "testdata/ladder/grid16x16-4robots-surveil4.yaml",
    "testdata/ladder/grid16x16-3robots-paper.yaml",
    "testdata/ladder/grid32x32-10robots-surveil6-pair.yaml",
]


def slow_translation(path):
    """The case study with a 12-way xor of G F as its task."""
    text = open("examples/kloetzer-belta-2006.yaml").read()
    task = " xor ".join(f"G F q{i}" for i in range(1, 13))
    lines = [f'task: "{task}"' if l.startswith("task:") else l for l in text.splitlines()]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def fleet(path, n, seed, template):
    """A general mission of n robots on the warehouse map
    (general_mission.py)."""
    here = os.path.dirname(os.path.abspath(__file__))
    text = subprocess.run(
        [sys.executable, os.path.join(here, "general_mission.py"),
         os.path.join(here, "..", "examples", "movingai", "warehouse-10-20-10-2-1.map"),
         str(n), str(seed), template, "--map-dir", os.path.dirname(path)],
        check=True, capture_output=True, text=True,
    ).stdout
    with open(path, "w") as f:
        f.write(text)
    return path


def run(cmd, interrupt_after=None):
    start = time.monotonic()
    p = subprocess.Popen(["/usr/bin/time", "-f", "%M", *cmd], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    if interrupt_after is not None:
        time.sleep(interrupt_after)
        # /usr/bin/time forwards nothing: signal its child, the planner.
        subprocess.run(["pkill", "-INT", "-P", str(p.pid)])
    out, err = p.communicate(timeout=900)
    wall = time.monotonic() - start
    rss_kb = int(err.strip().splitlines()[-1]) if err.strip() else 0
    try:
        doc = json.loads(out)
    except json.JSONDecodeError:
        doc = {}
    return p.returncode, wall, rss_kb, doc


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default="target/release/ltlteam")
    ap.add_argument("--load", type=int, default=0, help="busy processes beside each run")
    ap.add_argument("--long", action="store_true", help="also --time-limit 60")
    ap.add_argument("--seed", type=int, default=17, help="the fleet missions' seed")
    ap.add_argument("--fleets-only", action="store_true", help="only the fleet missions")
    args = ap.parse_args()
    tmp = tempfile.mkdtemp()
    missions = RUNGS + [slow_translation(os.path.join(tmp, "xor.yaml"))]
    fleets = [fleet(os.path.join(tmp, f"fleet{n}-{t}.yaml"), n, args.seed, t)
              for n, t in [(200, "exclusive-next"), (500, "paper")]]
    limits = [
        ("time 1 s", ["--time-limit", "1"], None, 1.0, None),
        ("time 10 s", ["--time-limit", "10"], None, 10.0, None),
        ("memory 256M", ["--memory-limit", "256M"], None, None, 256),
        ("memory 1G", ["--memory-limit", "1G"], None, None, 1024),
        ("memory 4G", ["--memory-limit", "4G", "--time-limit", "40"], None, None, 4096),
        ("states 10000", ["--max-states", "10000"], None, None, None),
        ("Ctrl-C after 2 s", [], 2.0, 2.0, None),
    ]
    if args.long:
        limits.insert(2, ("time 60 s", ["--time-limit", "60"], None, 60.0, None))
    load = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(args.load)]
    try:
        print(f"busy processes beside each run: {args.load}")
        print("| mission | engine | limit | exit | status | wall s | wall / asked | peak RSS MiB | RSS / asked | stored states | reason |")
        print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
        runs = [] if args.fleets_only else [(m, e, l) for m in missions for e in ["astar", "dijkstra"] for l in limits]
        runs += [(m, "astar", l) for m in fleets for l in limits if l[0].startswith(("time", "Ctrl"))]
        for m, engine, (label, opts, intr, secs, mib) in runs:
            name = os.path.basename(m)
            cmd = [args.bin, "plan", m, "--json", "--quiet", "--search", engine, *opts]
            code, wall, rss, doc = run(cmd, intr)
            stats = doc.get("stats", {})
            t_ratio = f"{wall / secs:.3f}" if secs else ""
            m_ratio = f"{rss / 1024 / mib:.3f}" if mib else ""
            print(f"| {name} | {engine} | {label} | {code} | {doc.get('status', '-')} | "
                  f"{wall:.2f} | {t_ratio} | {rss / 1024:.0f} | {m_ratio} | {stats.get('product_states', '-')} | "
                  f"{(doc.get('reason') or '')[:70]} |", flush=True)
    finally:
        for p in load:
            p.kill()


if __name__ == "__main__":
    main()
