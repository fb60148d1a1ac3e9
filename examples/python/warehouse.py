# %% [markdown]
# # A warehouse team with ltlteam and networkx
#
# A small warehouse floor as a networkx graph: aisles between shelf rows,
# a packing station on each side, a charging dock. Three robots keep
# serving both packing stations and the dock, and two of them must meet at
# the two pick faces of the middle aisle together now and then. Run it as a
# script (`python examples/python/warehouse.py`, which writes
# `warehouse.svg`) or cell by cell in Jupyter, where the plan draws itself.

# %%
import sys

import networkx as nx

import ltlteam

COLUMNS, ROWS = 9, 7
# Shelf rows: cells robots cannot enter.
SHELVES = {(x, y) for x in (2, 3, 5, 6) for y in range(1, 6)}

G = nx.Graph()
for y in range(ROWS):
    for x in range(COLUMNS):
        if (x, y) not in SHELVES:
            G.add_node(f"c{x}_{y}", at=(x + 0.5, y + 0.5))
for y in range(ROWS):
    for x in range(COLUMNS):
        for dx, dy in ((1, 0), (0, 1)):
            a, b = f"c{x}_{y}", f"c{x + dx}_{y + dy}"
            if a in G and b in G:
                G.add_edge(a, b, weight=1.0)

groups = {
    "pack_west": ["c0_3"],
    "pack_east": ["c8_3"],
    "dock": ["c4_0"],
    "pick_faces": ["c4_2", "c4_4"],
}
robots = {"amr1": "c0_0", "amr2": "c8_0", "amr3": "c4_6"}
task = "G F pack_west & G F pack_east & G F dock & G F (c4_2 & c4_4)"

mission = ltlteam.Mission.from_networkx(G, robots, task, groups=groups)
mission

# %%
# The exact search proves the optimum (20 to 35 s on a 2-core machine);
# the progress line says how far it is.
print(f"planning {len(robots)} robots on {len(G)} cells: {task}", flush=True)


def show(figures):
    print(f"\r  {figures['elapsed']:.0f} s: {figures['states']} states, bound {figures['bound']}, "
          f"best {figures['best']}", end="", flush=True)


plan = ltlteam.plan(mission, time_limit=60, progress=show)
print()
print(plan)
print("objective", plan.cost.objective, "optimal", plan.optimal)
for step, config in enumerate(plan.prefix + plan.suffix):
    print(step, dict(zip(plan.robots, config)))

# %%
assert ltlteam.verify(mission, plan).valid
plan  # In Jupyter, the plan shows as its SVG.

# %%
if __name__ == "__main__":
    out = sys.argv[1] if len(sys.argv) > 1 else "warehouse.svg"
    with open(out, "w") as f:
        f.write(ltlteam.render_svg(mission, plan))
    print("wrote", out)
