"""Plan a batch of missions with Ray: one task per mission, plans back as
dicts (schema ltlteam/plan/v1).

The batch here is every start of two robots on the case study's map that
the task allows (a study of how the cost depends on where the robots
start). On one machine:

    python examples/python/ray_batch.py --cpus 2

On a Ray cluster, start the cluster (``ray start --head`` on one node,
``ray start --address=HEAD:6379`` on the others, with ltlteam installed
on every node) and run the same script with ``--address auto``; nothing
else changes.
"""

from __future__ import annotations

import argparse
import itertools
import json
import pathlib
import sys
from typing import Any, Dict, List

import ray

import ltlteam

HERE = pathlib.Path(__file__).resolve().parent
CASE_STUDY = HERE.parent / "kloetzer-belta-2006.yaml"


@ray.remote
def plan_remote(mission: Dict[str, Any], options: Dict[str, Any]) -> Dict[str, Any]:
    """Plans one mission on a Ray worker; the mission travels as a dict."""
    return ltlteam.plan(ltlteam.Mission.from_dict(mission), **options).to_dict()


def batch(limit: int) -> List[Dict[str, Any]]:
    """Missions from the case study, one per pair of starts outside the
    regions the task avoids."""
    base = ltlteam.Mission.load(CASE_STUDY).to_dict()
    avoid = {"q4", "q7", "q9"}
    names = [r["name"] if isinstance(r, dict) else r for r in base["environment"]["regions"]]
    starts = [n for n in names if n not in avoid]
    missions = []
    for a, b in itertools.islice(itertools.combinations(starts, 2), limit):
        m = json.loads(json.dumps(base))
        m["robots"] = [{"name": "R1", "start": a}, {"name": "R2", "start": b}]
        missions.append(m)
    return missions


def main(argv: List[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--address", help="a Ray cluster's address (default: a local Ray)")
    parser.add_argument("--cpus", type=int, default=None, help="CPUs of the local Ray")
    parser.add_argument("--limit", type=int, default=1000, help="plan at most this many missions")
    parser.add_argument("--time-limit", type=float, default=60.0, help="seconds per mission")
    parser.add_argument("-o", "--output", help="write the plans here (JSON list)")
    args = parser.parse_args(argv)
    if args.address:
        ray.init(address=args.address)
    else:
        ray.init(num_cpus=args.cpus, include_dashboard=False, log_to_driver=False)
    try:
        missions = batch(args.limit)
        options = {"time_limit": args.time_limit}
        plans = ray.get([plan_remote.remote(m, options) for m in missions])
    finally:
        ray.shutdown()
    found = [p for p in plans if p["status"] == "found"]
    print(f"{len(plans)} missions: {len(found)} found, "
          f"{sum(p['status'] == 'infeasible' for p in plans)} infeasible, "
          f"{sum(p['status'] == 'limit' for p in plans)} limit")
    if found:
        best = min(found, key=lambda p: p["cost"]["objective"])
        print(f"cheapest: starts {best['prefix'][0] if best['prefix'] else best['suffix'][0]}, "
              f"objective {best['cost']['objective']}")
    if args.output:
        pathlib.Path(args.output).write_text(json.dumps(plans, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
