"""The binding's overhead: ltlteam.plan on the case study, timed with timeit,
to set beside the criterion bench `plan/kloetzer-belta-2006`
(`cargo bench -p ltlteam --bench plan -- plan/kloetzer`).

usage: python crates/ltlteam-py/bench/plan_case_study.py [REPEATS]
"""

import pathlib
import statistics
import sys
import timeit

import ltlteam

ROOT = pathlib.Path(__file__).resolve().parents[3]
mission = ltlteam.Mission.load(ROOT / "examples" / "kloetzer-belta-2006.yaml")
repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 20
number = 200
ltlteam.plan(mission)  # warm up
times = timeit.repeat(lambda: ltlteam.plan(mission), number=number, repeat=repeats)
per_call = [t / number * 1e3 for t in times]
print(
    f"ltlteam.plan(case study): median {statistics.median(per_call):.4f} ms, "
    f"min {min(per_call):.4f} ms over {repeats} x {number} calls"
)
