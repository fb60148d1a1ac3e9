"""The examples under examples/python run and say what they should."""

import json
import subprocess
import sys

from conftest import ROOT

EXAMPLES = ROOT / "examples" / "python"


def test_warehouse_example_plans_and_draws(tmp_path):
    out = tmp_path / "warehouse.svg"
    run = subprocess.run(
        [sys.executable, str(EXAMPLES / "warehouse.py"), str(out)],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert run.returncode == 0, run.stderr
    assert "optimal True" in run.stdout
    svg = out.read_text()
    assert svg.startswith("<svg") and "amr1" in svg


def test_ray_batch_on_a_local_ray_with_2_cpus(tmp_path):
    out = tmp_path / "plans.json"
    run = subprocess.run(
        [sys.executable, str(EXAMPLES / "ray_batch.py"), "--cpus", "2", "--limit", "8", "-o", str(out)],
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert run.returncode == 0, run.stderr[-3000:]
    assert "8 missions: 8 found" in run.stdout, run.stdout
    plans = json.loads(out.read_text())
    assert len(plans) == 8
    assert all(p["schema"] == "ltlteam/plan/v1" and p["optimal"] for p in plans)
    # Each plan is the one the package gives in this process.
    import ltlteam

    base = ltlteam.Mission.load(ROOT / "examples" / "kloetzer-belta-2006.yaml").to_dict()
    for p in plans[:3]:
        start = (p["prefix"] or p["suffix"])[0]
        m = dict(base, robots=[{"name": r, "start": s} for r, s in zip(p["robots"], start)])
        mine = ltlteam.plan(ltlteam.Mission.from_dict(m)).to_dict()
        assert mine["cost"] == p["cost"] and mine["prefix"] == p["prefix"]
