#!/usr/bin/env python3
"""Plans many small random missions under several option sets and counts
the outcomes: exit codes (70 is an internal error and must never happen),
and every written plan read back by `verify`.

    python3 scripts/trust_sweep.py --bin target/release/ltlteam --count 2000 --seed 1
"""
import argparse
import collections
import json
import os
import random
import subprocess
import tempfile

TASKS = [
    "G F {a} & G({b} -> F {c})",
    "G F {a} & G F {b}",
    "G F {a} & G F {b} & G F {c}",
    "F({a} & F {b}) & G !{c}",
    "G F ({a} & {b})",
    "F G {a} & G F {b}",
    "G({a} -> X !{a}) & G F {b}",
    "({a} U {b}) & G F {c}",
    "F({a} & {b} & G F({c} & F {d}))",
]


def mission(rng):
    n = rng.randint(3, 7)
    names = [f"q{i}" for i in range(n)]
    edges = set()
    for i in range(1, n):
        edges.add((rng.randrange(i), i))
    for _ in range(rng.randint(0, n)):
        a, b = rng.sample(range(n), 2)
        edges.add((min(a, b), max(a, b)))
    robots = rng.randint(1, min(3, n - 1))
    starts = rng.sample(names, robots)
    atoms = [rng.choice(names) for _ in range(4)]
    task = rng.choice(TASKS).format(a=atoms[0], b=atoms[1], c=atoms[2], d=atoms[3])
    costs = rng.random() < 0.3
    lines = ["environment:", f"  regions: [{', '.join(names)}]", "  edges:"]
    for a, b in sorted(edges):
        c = f", {rng.randint(1, 5)}" if costs else ""
        lines.append(f"    - [q{a}, q{b}{c}]")
    lines.append("robots:")
    for i, s in enumerate(starts):
        lines.append(f"  - {{name: R{i + 1}, start: {s}}}")
    lines.append(f'task: "{task}"')
    w = rng.choice(["0.5", "1", "2"])
    lines.append(f"objective: {{suffix_weight: {w}}}")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", default="target/release/ltlteam")
    ap.add_argument("--count", type=int, default=200)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--options", default="--time-limit 5;--suboptimal 3;--suboptimal 1.5")
    args = ap.parse_args()
    rng = random.Random(args.seed)
    option_sets = [o.split() for o in args.options.split(";")]
    codes = collections.Counter()
    bad = []
    dropped = 0
    with tempfile.TemporaryDirectory() as d:
        for k in range(args.count):
            m = os.path.join(d, f"m{k}.yaml")
            with open(m, "w") as f:
                f.write(mission(rng))
            for opts in option_sets:
                p = os.path.join(d, "p.json")
                r = subprocess.run([args.bin, "plan", m, "--json", "-o", p, "--quiet", *opts],
                                   capture_output=True, text=True, timeout=120)
                codes[(" ".join(opts), r.returncode)] += 1
                if r.returncode not in (0, 1, 3):
                    bad.append((k, opts, r.returncode, r.stderr.strip()[:300], open(m).read()))
                    continue
                doc = json.load(open(p))
                dropped += doc.get("stats", {}).get("dropped_candidates", 0)
                if doc.get("suffix") is not None:
                    v = subprocess.run([args.bin, "verify", m, p], capture_output=True, text=True)
                    if v.returncode != 0:
                        bad.append((k, opts, "verify", v.stdout + v.stderr, open(m).read()))
    for (opts, code), n in sorted(codes.items()):
        print(f"{opts:20s} exit {code}: {n}")
    print(f"dropped candidates: {dropped}")
    print(f"bad: {len(bad)}")
    for b in bad[:10]:
        print(b)
    raise SystemExit(1 if bad else 0)


if __name__ == "__main__":
    main()
