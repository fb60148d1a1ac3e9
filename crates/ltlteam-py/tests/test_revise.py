"""Revising a plan from Python: ``Plan.revise`` and ``Plan.revision``, the
revised plan read back by verify, the pictures and waypoints, the command
line's answer on the same revision, and errors."""

import json
import subprocess

import pytest

import ltlteam
from conftest import ROOT

GRID = ROOT / "examples" / "grid4x4-3robots.yaml"


@pytest.fixture(scope="module")
def grid():
    m = ltlteam.Mission.load(GRID)
    return m, ltlteam.plan(m)


def test_a_revision_is_planned_from_where_the_team_stands(grid):
    m, p = grid
    q = p.revise(m, at=4, lose=["R2"], at_region={"R1": "r5"})
    assert q.status == "found"
    assert q.optimal
    r = q.revision
    assert r["at"] == 4 and r["method"] == "replan" and r["of"] is None
    assert len(r["history"]) == 4
    assert r["history"] == [c for c in (p.prefix + p.suffix * 3)[:4]]
    assert [c["kind"] for c in r["changes"]] == ["at_region", "lose"]
    first = (q.prefix or q.suffix)[0]
    assert first[0] == "r5"
    # R2 stays where it was lost, in every configuration of the plan.
    lost_at = (p.prefix + p.suffix * 3)[4][1]
    assert all(c[1] == lost_at for c in (q.prefix or []) + q.suffix)
    assert ltlteam.verify(m, q).valid
    assert 'id="history"' in ltlteam.render_svg(m, q)
    assert "<html" in ltlteam.render_html(m, q).lower()
    assert ltlteam.plan(m).revision is None


def test_a_revision_of_a_revision_appends(grid):
    m, p = grid
    q = p.revise(m, at=5, block=["r14"])
    r = q.revise(m, at=2, block_edges=[("r15", "r16")], repair=True, time_limit=5)
    assert r.status == "found"
    assert len(r.revision["history"]) == 7
    assert [c["from"] for c in r.revision["changes"]] == [5, 7]
    assert ltlteam.verify(m, r).valid
    # Tampering with the history is caught.
    doc = r.to_dict()
    doc["revision"]["history"][6][0] = "r14"
    assert not ltlteam.verify(m, doc).valid


def test_python_and_the_command_line_agree(grid, cli, tmp_path):
    m, p = grid
    plan_file = tmp_path / "plan.json"
    plan_file.write_text(p.to_json())
    out = tmp_path / "revised.json"
    subprocess.run(
        [cli, "revise", str(GRID), str(plan_file), "--at", "6", "--block", "r12", "-q", "-o", str(out)],
        check=True,
    )
    from_cli = json.loads(out.read_text())
    from_python = p.revise(m, at=6, block=["r12"]).to_dict()
    for key in ("status", "prefix", "suffix", "cost", "optimal"):
        assert from_cli.get(key) == from_python.get(key), key
    assert from_cli["revision"]["changes"] == from_python["revision"]["changes"]


def test_an_infeasible_revision_says_why(case_study):
    p = ltlteam.plan(case_study)
    q = p.revise(case_study, at=5, block=["q8"])
    assert q.status == "infeasible"
    assert "q8" in q.reason
    # An infeasible answer carries no run: revising it again is bad input.
    with pytest.raises(ltlteam.RevisionError, match="no run to revise"):
        q.revise(case_study, at=1, block=["q7"])


@pytest.mark.parametrize(
    "kwargs, words",
    [
        ({"block": ["r99"]}, ["block=", "r99", "did you mean"]),
        ({"lose": ["R9"]}, ["lose=", "R9"]),
        ({"block_edges": [("r1", "r16")]}, ["block_edges=", "not adjacent"]),
        ({"at_region": {"R1": "r2"}}, ["at_region=", "both be in r2"]),
        ({"task": "G F (r1 & "}, ["task=", "does not parse", "^"]),
        ({"task": "G F r77"}, ["task=", "r77", "^"]),
    ],
)
def test_bad_revisions_raise_revision_error(grid, kwargs, words):
    m, p = grid
    with pytest.raises(ltlteam.RevisionError) as e:
        p.revise(m, at=0, **kwargs)
    for w in words:
        assert w in str(e.value), str(e.value)


def test_the_arguments_are_checked(grid):
    m, p = grid
    with pytest.raises(ltlteam.RevisionError):
        p.revise(m, at=-1)
    with pytest.raises(TypeError):
        p.revise(m, at="3")
    with pytest.raises(TypeError):
        p.revise("mission", at=0)
