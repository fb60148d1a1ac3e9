#!/usr/bin/env python3
"""Writes the mission corpus of this folder: small grids, rings and random
graphs, 1 to 4 robots, tasks of every family and some infeasible ones.
Deterministic (fixed seed); run it from this folder to rebuild the corpus."""
import random

rng = random.Random(20261212)


def grid(w, h):
    names = [f"c{x}{y}" for y in range(h) for x in range(w)]
    edges = []
    for y in range(h):
        for x in range(w):
            if x + 1 < w:
                edges.append((f"c{x}{y}", f"c{x+1}{y}"))
            if y + 1 < h:
                edges.append((f"c{x}{y}", f"c{x}{y+1}"))
    return names, edges


def ring(n):
    names = [f"r{i}" for i in range(n)]
    return names, [(names[i], names[(i + 1) % n]) for i in range(n)]


def random_graph(n, extra, rng=rng):
    names = [f"q{i}" for i in range(n)]
    edges = set()
    for i in range(1, n):
        j = rng.randrange(i)
        edges.add((names[j], names[i]))
    for _ in range(extra):
        a, b = rng.sample(names, 2)
        if (a, b) not in edges and (b, a) not in edges:
            edges.add((a, b))
    return names, sorted(edges)


def tasks(names, robots):
    a, b, c, d, e, x = rng.sample(names, 6) if len(names) >= 6 else (rng.sample(names, len(names)) * 6)[:6]
    out = [
        ("reach", f"F {a}"),
        ("sequence", f"F({a} & F({b} & F {c}))"),
        ("surveillance", f"G F {a} & G F {b}"),
        ("avoid", f"G !{x} & F {a}"),
        ("until", f"!{a} U {b}"),
        ("response", f"G({a} -> F {b}) & G F {a}"),
    ]
    if robots >= 2:
        out.append(("together", f"F({a} & {b})"))
        out.append(("paper", f"F({a} & {b} & G F({c} & {d} & F({e} & {d}))) & G !{x}"))
    return out


def write(i, kind, names, edges, robots, task, weight, lasso, stay_off=(), costs=None, groups=None):
    starts = rng.sample([n for n in names], robots)
    lines = [f"# corpus mission {i}: {kind}", "environment:", "  regions:"]
    for n in names:
        if n in stay_off:
            lines.append(f"    - {{name: {n}, stay: false}}")
        else:
            lines.append(f"    - {n}")
    lines.append("  edges:")
    for (p, q) in edges:
        c = costs.get((p, q)) if costs else None
        lines.append(f"    - [{p}, {q}]" if c is None else f"    - [{p}, {q}, {c}]")
    if groups:
        lines.append("  groups:")
        for g, rs in groups.items():
            lines.append(f"    {g}: [{', '.join(rs)}]")
    lines.append("robots:")
    for k, s in enumerate(starts):
        lines.append(f"  - {{name: R{k + 1}, start: {s}}}")
    lines.append(f'task: "{task}"')
    lines.append("objective:")
    lines.append(f"  suffix_weight: {weight}")
    lines.append(f"  lasso: {lasso}")
    with open(f"m{i:03}-{kind}.yaml", "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    envs = []
    for w, h in [(2, 2), (2, 3), (3, 3), (3, 3), (4, 2)]:
        envs.append(grid(w, h))
    for n in [5, 6, 7, 8]:
        envs.append(ring(n))
    for n in [6, 7, 8, 9]:
        envs.append(random_graph(n, n // 3))
    i = 0
    while i < 110:
        names, edges = rng.choice(envs)
        robots = rng.choice([1, 2, 2, 3, 3, 4]) if len(names) <= 7 else rng.choice([1, 2, 2, 3])
        robots = min(robots, len(names) - 1)
        kind, task = rng.choice(tasks(names, robots))
        weight = rng.choice([1, 1, 1, 0.5, 2, 3])
        lasso = rng.choice(["free", "free", "accepting"])
        stay_off = set(rng.sample(names, 1)) if rng.random() < 0.2 else set()
        costs = {e: rng.choice([1, 2, 1.5, 3]) for e in edges} if rng.random() < 0.4 else None
        write(i, kind, names, edges, robots, task, weight, lasso, stay_off, costs)
        i += 1
    # Groups and infeasible missions.
    names, edges = grid(3, 3)
    for k in range(4):
        goal = rng.sample(names, 2)
        obstacles = rng.sample([n for n in names if n not in goal], 2)
        write(i, "groups", names, edges, 2, "G F goal & G !obstacles", 1, "free", groups={"goal": goal, "obstacles": obstacles})
        i += 1
    write(i, "infeasible-robots", *grid(2, 3), 2, "F(c00 & c11 & c02)", 1, "free"); i += 1
    write(i, "infeasible-robots", *ring(6), 1, "F(r0 & r3)", 1, "free"); i += 1
    write(i, "infeasible-unsat", *ring(5), 2, "G F r1 & G !r1", 1, "free"); i += 1
    write(i, "infeasible-unsat", *grid(2, 2), 1, "F c00 & G !c00", 1, "accepting"); i += 1
    split = (["a0", "a1", "a2", "b0", "b1"], [("a0", "a1"), ("a1", "a2"), ("b0", "b1")])
    for k in range(3):
        names, edges = split
        starts_task = "F b1 & F a2" if k else "G F b0"
        write(i, "infeasible-or-not-unreachable", names, edges, 1, starts_task, 1, "free")
        i += 1
    write(i, "full", ["s0", "s1"], [("s0", "s1")], 2, "F(s0 & X s1)", 1, "free"); i += 1
    write(i, "infeasible-stay", [*ring(3)[0]], ring(3)[1], 3, "G F r0 & X X X G !r0", 1, "free"); i += 1
    print(i, "missions")


if __name__ == "__main__":
    main()
