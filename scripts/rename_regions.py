#!/usr/bin/env python3
"""Renames a mission's regions by a seeded random permutation of their
names (environment, groups, robots' starts and the task alike) and prints
the renamed mission: the objective of a plan must not change.

    scripts/rename_regions.py MISSION.yaml SEED > renamed.yaml
"""
import random
import re
import sys

import yaml


def main():
    path, seed = sys.argv[1], int(sys.argv[2])
    m = yaml.safe_load(open(path))
    env = m["environment"]
    names = [r if isinstance(r, str) else r["name"] for r in env["regions"]]
    shuffled = names[:]
    random.Random(seed).shuffle(shuffled)
    new = dict(zip(names, shuffled))
    env["regions"] = [new[r] if isinstance(r, str) else {**r, "name": new[r["name"]]} for r in env["regions"]]
    env["edges"] = [[new[e[0]], new[e[1]], *e[2:]] for e in env.get("edges", [])]
    for g, members in (env.get("groups") or {}).items():
        env["groups"][g] = [new[r] for r in members]
    for r in m["robots"]:
        r["start"] = new[r["start"]]
    pattern = re.compile(r"\b(" + "|".join(map(re.escape, sorted(names, key=len, reverse=True))) + r")\b")
    m["task"] = pattern.sub(lambda x: new[x.group(1)], m["task"])
    yaml.safe_dump(m, sys.stdout, sort_keys=False)


if __name__ == "__main__":
    main()
