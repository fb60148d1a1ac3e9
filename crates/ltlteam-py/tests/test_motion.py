"""Controllers and traces from Python: the same documents as the command
line, arrays for plotting, and errors as values."""

import json
import subprocess

import pytest

import ltlteam


def test_controllers_hold_at_their_vertices_and_equal_the_command_line(case_study, cli, tmp_path):
    p = ltlteam.plan(case_study)
    c = ltlteam.controllers(case_study, p, speed=0.05)
    assert c["schema"] == "ltlteam/controllers/v1"
    moves = [x for x in c["controllers"] if x["exit"] is not None]
    assert moves and all(x["time_bound"] > 0 for x in moves)
    for x in c["controllers"]:
        for cell in x["cells"]:
            v, u = cell["vertices"], cell["velocities"]
            assert len(v) == len(u) and cell["interpolation"] in ("barycentric", "bilinear")
            assert all((a * a + b * b) ** 0.5 <= 0.05 * (1 + 1e-9) for a, b in u)
    plan = tmp_path / "plan.json"
    plan.write_text(p.to_json())
    out = tmp_path / "controllers.json"
    subprocess.run(
        [cli, "controllers", case_study.path, str(plan), "--speed", "0.05", "-q", "-o", str(out)],
        check=True,
    )
    assert json.loads(out.read_text()) == c


def test_a_trace_follows_the_plan_and_gives_arrays(case_study):
    np = pytest.importorskip("numpy")
    p = ltlteam.plan(case_study)
    t = ltlteam.trace(case_study, p, speed=0.05)
    assert t["checks"]["regions_follow_the_plan"] and t["checks"]["wrong_facets"] == 0
    assert isinstance(t["t"], np.ndarray)
    assert t["positions"]["R1"].shape == (len(t["t"]), 2)
    plain = ltlteam.trace(case_study, p, speed=0.05, arrays=False)
    assert isinstance(plain["t"], list) and len(plain["t"]) == len(t["t"])


def test_regions_without_outlines_and_bad_speeds_are_value_errors():
    m = ltlteam.Mission.from_dict(
        {
            "environment": {"regions": ["a", "b"], "edges": [["a", "b"]]},
            "robots": [{"name": "r1", "start": "a"}],
            "task": "G F b & G F a",
        }
    )
    p = ltlteam.plan(m)
    with pytest.raises(ValueError, match="has no polygon"):
        ltlteam.controllers(m, p)
    with pytest.raises(TypeError, match="speed must be a number"):
        ltlteam.controllers(m, p, speed="fast")


def test_unicycles_turn_within_their_bound(case_study):
    p = ltlteam.plan(case_study)
    t = ltlteam.trace(case_study, p, speed=0.05, unicycle=0.02, arrays=False)
    u = t["checks"]["unicycle"]
    assert u["max_turn_rate"] <= u["turn_rate_bound"] + 1e-9
    assert len(t["bodies"]["R1"]) == len(t["headings"]["R1"]) == len(t["t"])
    with pytest.raises(ValueError, match="offset is"):
        ltlteam.trace(case_study, p, unicycle=-1)


def test_a_safety_radius_is_named_when_it_closes_a_passage(case_study):
    p = ltlteam.plan(case_study)
    c = ltlteam.controllers(case_study, p, speed=0.05, radius=0.01)
    assert c["reach"] == 0.01 and c["closed"] == [] and c["too_small"] == []
    with pytest.raises(ValueError, match="border is closed"):
        ltlteam.controllers(case_study, p, speed=0.05, radius=0.03)


def _field_at(cell, x):
    """The document's field of a triangle cell at x (barycentric)."""
    (ax, ay), (bx, by), (cx, cy) = cell["vertices"]
    det = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay)
    l1 = ((x[0] - ax) * (cy - ay) - (cx - ax) * (x[1] - ay)) / det
    l2 = ((bx - ax) * (x[1] - ay) - (x[0] - ax) * (by - ay)) / det
    w = (1 - l1 - l2, l1, l2)
    u = cell["velocities"]
    return (sum(wi * ui[0] for wi, ui in zip(w, u)), sum(wi * ui[1] for wi, ui in zip(w, u)))


def test_the_velocity_field_is_the_controllers_and_drives_a_robot_across(case_study):
    p = ltlteam.plan(case_study)
    f = ltlteam.VelocityField(case_study, p, speed=0.05)
    assert f.speed == 0.05
    doc = ltlteam.controllers(case_study, p, speed=0.05)
    move = next(x for x in doc["controllers"] if x["exit"] is not None)
    # Inside a cell, the document's field (the cell nearest the exit
    # where two meet: a cell's centroid is in that cell alone).
    for cell in move["cells"]:
        if len(cell["vertices"]) != 3:
            continue
        centre = [sum(v[k] for v in cell["vertices"]) / 3 for k in (0, 1)]
        got = f.velocity(move["region"], move["exit"], *centre)
        want = _field_at(cell, centre)
        assert got == pytest.approx(want, abs=1e-12)
    # Sampled steps from the region's point cross into the next region
    # and no other, within the time bound (and a few steps).
    x, y = _point(case_study, move["region"])
    dt, t = 0.02, 0.0
    while not (case_study.contains(move["exit"], x, y) and not case_study.contains(move["region"], x, y)):
        assert case_study.region_at(x, y, [move["region"], move["exit"]]) in (move["region"], move["exit"])
        vx, vy = f.velocity(move["region"], move["exit"], x, y)
        x, y, t = x + vx * dt, y + vy * dt, t + dt
        assert t <= move["time_bound"] + 5 * dt
    # Outside the region, back towards it; regions not adjacent are refused.
    vx, vy = f.velocity("q1", None, 0.5, -0.2)
    assert vy > 0
    with pytest.raises(ValueError, match="not adjacent"):
        f.velocity("q1", "q12", 0.5, 0.1)
    with pytest.raises(ValueError, match="no region"):
        f.velocity("q99", None, 0.5, 0.1)


def _point(mission, region):
    g = json.loads(ltlteam._ltlteam.geometry(mission._native))
    return next(r["point"] for r in g["regions"] if r["name"] == region)
