#!/usr/bin/env python3
"""Each limit asked against what was observed: time, memory (256M, 1G,
4G), states and Ctrl-C, on hard rungs and a slow-translation task, with
both engines. Prints a Markdown table.

    cargo build --release -p ltlteam
    python3 scripts/limits_table.py --bin target/release/ltlteam
"""
import argparse
import json
import os
import signal
import subprocess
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
    args = ap.parse_args()
    tmp = tempfile.mkdtemp()
    missions = RUNGS + [slow_translation(os.path.join(tmp, "xor.yaml"))]
    limits = [
        ("time 2 s", ["--time-limit", "2"], None),
        ("memory 256M", ["--memory-limit", "256M"], None),
        ("memory 1G", ["--memory-limit", "1G"], None),
        ("memory 4G", ["--memory-limit", "4G", "--time-limit", "120"], None),
        ("states 10000", ["--max-states", "10000"], None),
        ("Ctrl-C after 2 s", [], 2.0),
    ]
    print("| mission | engine | limit | exit | status | wall s | peak RSS MB | stored states | reason |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for m in missions:
        name = os.path.basename(m)
        for engine in ["astar", "dijkstra"]:
            for label, opts, intr in limits:
                cmd = [args.bin, "plan", m, "--json", "--quiet", "--search", engine, *opts]
                code, wall, rss, doc = run(cmd, intr)
                stats = doc.get("stats", {})
                print(f"| {name} | {engine} | {label} | {code} | {doc.get('status', '-')} | "
                      f"{wall:.2f} | {rss / 1024:.0f} | {stats.get('product_states', '-')} | "
                      f"{(doc.get('reason') or '')[:70]} |", flush=True)


if __name__ == "__main__":
    main()
