#!/usr/bin/env python3
"""Writes the heterogeneous mission corpus of this folder: small grids,
rings and random graphs, 1 to 4 robots of up to three classes (restricted
regions, extra edges, cost factors), tasks with robot atoms (R@q), class
atoms (C@q) and counting atoms (q>=n, C@q>=n), and some infeasible ones.
Deterministic (fixed seed); run it from this folder to rebuild the corpus.
Sizes are kept so that the ordered team stays small enough for the
brute force of crates/ltlteam-plan/tests/mixed.rs."""
import os
import random
import sys

# The grid, ring and random-graph shapes of the other corpus.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "missions"))
import generate as corpus  # noqa: E402

grid, ring = corpus.grid, corpus.ring
rng = random.Random(20261216)


def random_graph(n, extra):
    return corpus.random_graph(n, extra, rng)


def max_regions(robots):
    return {1: 16, 2: 12, 3: 9, 4: 7}[robots]


def environments(robots):
    out = []
    for w, h in [(2, 2), (2, 3), (3, 3), (4, 2), (4, 3), (4, 4), (3, 2)]:
        out.append(grid(w, h))
    for n in [5, 6, 7, 8, 10]:
        out.append(ring(n))
    for n in [6, 7, 8, 9, 12]:
        out.append(random_graph(n, n // 3))
    return [e for e in out if len(e[0]) <= max_regions(robots) and len(e[0]) > robots]


def make_classes(names, edges):
    """Up to two classes besides the default one."""
    classes = {}
    kinds = rng.sample(["ground", "drone", "cart"], rng.choice([1, 1, 2]))
    for c in kinds:
        spec = {}
        if c in ("ground", "cart") and rng.random() < 0.8:
            keep = rng.sample(names, max(2, len(names) - rng.choice([1, 1, 2])))
            spec["regions"] = sorted(keep, key=names.index)
        if c == "drone" or rng.random() < 0.3:
            allowed = spec.get("regions", names)
            pairs = [(a, b) for a in allowed for b in allowed if names.index(a) < names.index(b)]
            extra = rng.sample(pairs, min(len(pairs), rng.choice([1, 2])))
            spec["edges"] = [(a, b, rng.choice([None, 0.5, 2])) for a, b in extra]
        if rng.random() < 0.6:
            spec["cost_factor"] = rng.choice([0.5, 1.5, 2, 0.75, 1.25])
        classes[c] = spec
    return classes


def tasks(names, robots, classes, group, robot_classes):
    """Task families; R-names and class names are those of the mission."""
    a, b, c, d, x = (rng.sample(names, 5) if len(names) >= 5 else (names * 5)[:5])
    rs = [f"R{k + 1}" for k in range(robots)]
    # Class atoms name a class some robot has (mostly), or any class.
    have = sorted({c or "default" for c in robot_classes})
    cls = have if rng.random() < 0.9 else (list(classes) or have)
    r = rng.choice(rs)
    k = rng.choice(cls)
    out = [
        ("robot-surveil", f"G F {r}@{a} & G F {b}"),
        ("class-surveil", f"G F {k}@{a} & G F {k}@{b}"),
        ("robot-reach", f"F ({r}@{a} & X {r}@{b})"),
        ("class-avoid", f"G !{k}@{x} & F {k}@{a}"),
        ("robot-until", f"!{r}@{a} U {b}"),
        ("response", f"G ({r}@{a} -> F {k}@{b}) & G F {r}@{a}"),
        ("tautology", f"G ({r}@{a} | !{r}@{a}) & G F {a} & G F {b}"),
        ("mixed", f"F {r}@{a} & G F {k}@{b} & G !{x}"),
    ]
    if robots >= 2:
        out += [
            ("count", f"F ({group}>=2) & G F {a}"),
            ("count-class", f"G F {k}@{group}>=1 & F {a}>=1"),
            ("count-surveil", f"G F ({group}>=2) & G !({r}@{x})"),
            ("two-robots", f"G F {rs[0]}@{a} & G F {rs[1]}@{b}"),
            ("together", f"F ({rs[0]}@{a} & {k}@{b})"),
            ("count-avoid", f"G !({group}>=2) & G F {a} & G F {b}"),
        ]
    if robots >= 3:
        out += [
            ("count-three", f"F ({group}>=3) | G F {rs[2]}@{a}"),
            ("class-count", f"G F ({k}@{group}>=2) & F {rs[0]}@{c}"),
        ]
    return out


def write(i, kind, names, edges, robots, task, weight, lasso, classes, group, costs=None, stay_off=(), force=None):
    lines = [f"# mixed corpus mission {i}: {kind}", "environment:", "  regions:"]
    for n in names:
        lines.append(f"    - {{name: {n}, stay: false}}" if n in stay_off else f"    - {n}")
    lines.append("  edges:")
    for (p, q) in edges:
        cost = costs.get((p, q)) if costs else None
        lines.append(f"    - [{p}, {q}]" if cost is None else f"    - [{p}, {q}, {cost}]")
    lines.append("  groups:")
    lines.append(f"    {group[0]}: [{', '.join(group[1])}]")
    if classes:
        lines.append("classes:")
        for c, spec in classes.items():
            lines.append(f"  {c}:")
            if not spec:
                lines.append("    cost_factor: 1")
            if "regions" in spec:
                lines.append(f"    regions: [{', '.join(spec['regions'])}]")
            if "edges" in spec:
                lines.append("    edges:")
                for a, b, cost in spec["edges"]:
                    lines.append(f"      - [{a}, {b}]" if cost is None else f"      - [{a}, {b}, {cost}]")
            if "cost_factor" in spec:
                lines.append(f"    cost_factor: {spec['cost_factor']}")
    lines.append("robots:")
    used = set()
    for k in range(robots):
        cls = rng.choice([None] + list(classes)) if classes else None
        if force is not None:
            cls = force[k]
        allowed = classes[cls].get("regions", names) if cls else names
        free = [n for n in allowed if n not in used]
        if not free:
            cls, free = None, [n for n in names if n not in used]
        s = rng.choice(free)
        used.add(s)
        tail = f", class: {cls}" if cls else ""
        lines.append(f"  - {{name: R{k + 1}, start: {s}{tail}}}")
    lines.append(f'task: "{task}"')
    lines.append("objective:")
    lines.append(f"  suffix_weight: {weight}")
    lines.append(f"  lasso: {lasso}")
    with open(f"x{i:03}-{kind}.yaml", "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    i = 0
    while i < 150:
        robots = rng.choice([1, 2, 2, 3, 3, 4])
        envs = environments(robots)
        names, edges = rng.choice(envs)
        classes = make_classes(names, edges) if rng.random() < 0.9 else {}
        group = ("grp", rng.sample(names, min(len(names), rng.choice([2, 3]))))
        force = [rng.choice([None] + list(classes)) if classes else None for _ in range(robots)]
        kind, task = rng.choice(tasks(names, robots, classes, "grp", force))
        weight = rng.choice([1, 1, 1, 0.5, 2])
        lasso = rng.choice(["free", "free", "accepting"])
        costs = {e: rng.choice([1, 2, 1.5]) for e in edges} if rng.random() < 0.3 else None
        stay_off = set(rng.sample(names, 1)) if rng.random() < 0.15 else set()
        write(i, kind, names, edges, robots, task, weight, lasso, classes, group, costs, stay_off, force)
        i += 1
    # Infeasible by construction: a class that may not enter a region, a
    # count above what the team has, a class with no robot.
    names, edges = grid(3, 2)
    walled = {"ground": {"regions": ["c00", "c10", "c01", "c11"]}, "drone": {"cost_factor": 0.5}}
    write(i, "infeasible-class-region", names, edges, 2, "F ground@c20", 1, "free", walled, ("grp", ["c20", "c21"])); i += 1
    write(i, "infeasible-count", names, edges, 2, "F (grp>=3)", 1, "free", walled, ("grp", ["c00", "c10", "c20"])); i += 1
    write(i, "infeasible-empty-class", names, edges, 1, "G F cart@c00", 1, "free", {"cart": {}}, ("grp", ["c00", "c10"]), force=[None]); i += 1
    write(i, "infeasible-group-capacity", names, edges, 3, "F (grp>=3)", 1, "free", {}, ("grp", ["c00", "c10"])); i += 1
    print(i, "missions")


main()
