#!/usr/bin/env python3
"""Byte comparison of two ltlteam builds: `plan --json` of every mission of
the corpora (testdata/missions, testdata/mixed, testdata/case-study,
testdata/ladder, examples/) and of seeded fleet missions on the MovingAI
maps, times left out (`time_ms` fields, the improvements' times), so that
a change that should not change plans can be shown not to.

Usage: compare_plans.py OLD-BIN NEW-BIN [--max-states N] [--fleet-states N] [--jobs J]
                        [--fleet-robots 1000] [--save-old DIR]

With --save-old DIR the old build's answers are kept in DIR and read from
there on the next call (the old build need not run twice).

Missions that would run long run under a state limit, which makes them
stop at the same place in both builds: the ladder under `--max-states`
(default 200000), the examples and the fleets under `--fleet-states`
(default 20000); the rest run to the end. Prints one line a mission that
differs, then `N same, M differ`. Exit code 1 when any differs.
"""
import argparse
import concurrent.futures as cf
import glob
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def strip_times(x):
    if isinstance(x, dict):
        return {k: strip_times(v) for k, v in x.items() if k != "time_ms"}
    if isinstance(x, list):
        return [strip_times(v) for v in x]
    return x


def run(binary, mission, extra):
    try:
        p = subprocess.run(
            [binary, "plan", mission, "--json", "--quiet"] + extra,
            capture_output=True,
            text=True,
            timeout=600,
        )
    except subprocess.TimeoutExpired:
        return -1, "timed out after 600 s", []
    try:
        doc = strip_times(json.loads(p.stdout))
        out = json.dumps(doc, sort_keys=True)
    except json.JSONDecodeError:
        out = p.stdout
    return p.returncode, out, p.stderr.strip().splitlines()[-1:] if p.returncode == 2 else []


def missions(args, tmp):
    out = []
    for pat in ["testdata/missions/*.yaml", "testdata/mixed/*.yaml",
                "testdata/case-study/*.yaml", "examples/*.yaml"]:
        for m in sorted(glob.glob(os.path.join(ROOT, pat))):
            out.append((m, []))
    for pat in ["examples/*/mission.yaml", "examples/ros/*.yaml"]:
        for m in sorted(glob.glob(os.path.join(ROOT, pat))):
            if not m.endswith("office.yaml"):
                out.append((m, ["--max-states", str(args.fleet_states)]))
    for m in sorted(glob.glob(os.path.join(ROOT, "testdata/ladder/*.yaml"))):
        out.append((m, ["--max-states", str(args.max_states)]))
    gen = os.path.join(HERE, "movingai_mission.py")
    maps = sorted(glob.glob(os.path.join(ROOT, "examples/movingai/*.map")))
    for mp in maps:
        for form, n in [("labeled", args.fleet_robots), ("anonymous", args.fleet_robots),
                        ("visits", 200), ("ltl", 20)]:
            for seed in (2, 3):
                name = f"{os.path.basename(mp)[:-4]}-{form}-{n}-{seed}.yaml"
                path = os.path.join(tmp, name)
                with open(path, "w") as f:
                    subprocess.run([sys.executable, gen, mp, str(n), str(seed), form,
                                    "--map-name", os.path.abspath(mp)], stdout=f, check=True)
                out.append((path, ["--max-states", str(args.fleet_states)]))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--max-states", type=int, default=200000)
    ap.add_argument("--fleet-states", type=int, default=20000,
                    help="the state limit of the examples and the fleets")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--fleet-robots", type=int, default=1000)
    ap.add_argument("--save-old", help="keep the old build's answers here, and reuse them")
    args = ap.parse_args()
    tmp = tempfile.mkdtemp()
    todo = missions(args, tmp)
    same = differ = 0
    with cf.ThreadPoolExecutor(args.jobs) as ex:
        def both(m, e):
            name = os.path.relpath(m, ROOT) if m.startswith(ROOT) else os.path.basename(m)
            key = name.replace("/", "+") + ("-" + "-".join(e) if e else "") + ".json"
            cached = os.path.join(args.save_old, key) if args.save_old else None
            if cached and os.path.exists(cached):
                with open(cached) as f:
                    old = tuple(json.load(f))
            else:
                old = run(args.old, m, e)
                if cached:
                    os.makedirs(args.save_old, exist_ok=True)
                    with open(cached, "w") as f:
                        json.dump(old, f)
            return tuple(old), run(args.new, m, e)

        futs = {ex.submit(both, m, e): m for m, e in todo}
        for fut in futs:
            (a, b) = fut.result()
            m = os.path.relpath(futs[fut], ROOT) if futs[fut].startswith(ROOT) else os.path.basename(futs[fut])
            if a[:2] == b[:2]:
                same += 1
            else:
                differ += 1
                print(f"DIFFER {m}: exit {a[0]} / {b[0]}", flush=True)
    print(f"{same} same, {differ} differ")
    sys.exit(1 if differ else 0)


if __name__ == "__main__":
    main()
