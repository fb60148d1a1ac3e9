"""The API: missions, plans, verification, pictures, automata and errors."""

import json
import pickle

import pytest

import ltlteam

TINY = {
    "environment": {
        "regions": ["a", "b", "c", "d"],
        "edges": [["a", "b"], ["b", "c"], ["c", "d", 2.5]],
        "groups": {"ends": ["a", "d"]},
    },
    "robots": [{"name": "r1", "start": "a"}, {"name": "r2", "start": "b"}],
    "task": "G F d & G F a",
}


def test_load_and_plan_the_case_study(case_study):
    m = case_study
    assert m.robots == ["R1", "R2"]
    assert len(m.regions) == 12
    assert m.path.endswith("kloetzer-belta-2006.yaml")
    p = ltlteam.plan(m)
    assert p.status == "found"
    assert p.reason is None
    assert p.robots == ["R1", "R2"]
    # The cheapest team lasso: the meeting at q10 and q12 inside the cycle.
    assert p.cost == ltlteam.Cost(prefix=6, suffix=12, suffix_weight=1, objective=18)
    assert p.optimal is True
    assert p.lower_bound == 18
    assert p.suffix_cycles == 1
    assert p.prefix[0] == ["q1", "q3"]
    assert len(p.prefix) == 3 and len(p.suffix) == 7
    assert p.stats["quotient_states"] == 66
    assert p.stats["team_states"] == 132
    assert p.stats["search"] == "astar"
    assert p.to_dict()["schema"] == "ltlteam/plan/v1"
    assert json.loads(p.to_json()) == p.to_dict()
    assert "objective 18" in repr(p)


def test_options_match_the_command_line(case_study):
    p = ltlteam.plan(case_study, suffix_weight=2.5)
    assert p.cost.suffix_weight == 2.5
    assert p.cost.objective == 22
    p = ltlteam.plan(case_study, lasso="accepting", search="dijkstra")
    assert p.stats["search"] == "dijkstra"
    assert p.cost == ltlteam.plan(case_study, lasso="accepting").cost
    p = ltlteam.plan(case_study, suboptimal=1.5)
    assert p.cost.objective <= 1.5 * p.lower_bound
    for bad, needle in [
        ({"suffix_weight": 0}, "suffix_weight must be a number above 0"),
        ({"lasso": "loose"}, "lasso takes 'free' or 'accepting'"),
        ({"search": "bfs"}, "search takes 'astar' or 'dijkstra'"),
        ({"suboptimal": 0.5}, "suboptimal takes a factor of at least 1"),
        ({"time_limit": -1}, "time_limit takes a number of seconds above 0"),
        ({"memory_limit": "lots"}, "memory_limit takes a size such as 8G"),
        ({"suboptimal": 2, "search": "dijkstra"}, 'suboptimal needs search="astar"'),
    ]:
        with pytest.raises(ValueError, match=needle.replace("(", r"\(")):
            ltlteam.plan(case_study, **bad)


def test_from_dict_and_to_dict_round_trip(tmp_path):
    m = ltlteam.Mission.from_dict(TINY)
    assert m.to_dict() == TINY
    assert m.path is None
    again = ltlteam.Mission.from_dict(m.to_dict(), base_dir=m.base_dir)
    assert ltlteam.plan(again).to_dict()["prefix"] == ltlteam.plan(m).to_dict()["prefix"]
    # A mission file's dict: numbers, quoted and unquoted scalars.
    path = tmp_path / "m.yaml"
    path.write_text(
        "environment:\n  regions: [a, b]\n  edges: [[a, b, 1.5]]\n"
        "robots: [{name: r, start: a}]\ntask: \"G F b\"\n"
        "objective: {suffix_weight: 2}\n"
    )
    loaded = ltlteam.Mission.load(path)
    d = loaded.to_dict()
    assert d["environment"]["edges"] == [["a", "b", 1.5]]
    assert d["objective"] == {"suffix_weight": 2}
    assert ltlteam.plan(ltlteam.Mission.from_dict(d)).to_dict()["cost"] == ltlteam.plan(
        loaded
    ).to_dict()["cost"]


def test_maps_are_read_relative_to_the_mission(root):
    m = ltlteam.Mission.load(root / "examples" / "warehouse" / "mission.yaml")
    d = m.to_dict()
    # The map is still named by path; from_dict reads it from base_dir.
    again = ltlteam.Mission.from_dict(d, base_dir=m.base_dir)
    assert again.regions == m.regions
    with pytest.raises(ltlteam.MissionError, match="cannot read"):
        ltlteam.Mission.from_dict(d, base_dir=str(root / "testdata"))


def test_missions_pickle(case_study):
    m = pickle.loads(pickle.dumps(case_study))
    assert m.regions == case_study.regions
    assert ltlteam.plan(m).cost == ltlteam.plan(case_study).cost


def test_infeasible_and_limit_are_statuses(root, case_study):
    d = dict(TINY, task="F (a & b & c)")
    p = ltlteam.plan(ltlteam.Mission.from_dict(d))
    assert p.status == "infeasible"
    assert "at least 3 robots" in p.reason
    assert p.cost is None and p.prefix is None and p._repr_svg_() is None
    big = ltlteam.Mission.load(root / "testdata" / "ladder" / "grid16x16-3robots-paper.yaml")
    p = ltlteam.plan(big, max_states=2000)
    assert p.status == "limit"
    assert "2000 states" in p.reason
    # The paper's pattern: the product search's bound is no bound on team
    # runs, but the bound at the start is (the robots walking independently;
    # docs/plan-format.md, "The objective"): above 0, at most any plan.
    assert p.lower_bound > 0
    if p.cost is not None:
        assert p.lower_bound <= p.cost.objective
    p = ltlteam.plan(big, time_limit=0.3)
    assert p.status == "limit"
    assert "time limit" in p.reason


def test_progress_is_reported(root):
    big = ltlteam.Mission.load(root / "testdata" / "ladder" / "grid16x16-3robots-paper.yaml")
    seen = []
    p = ltlteam.plan(big, time_limit=1.0, progress=seen.append)
    assert p.status == "limit"
    # About 10 a second for 1 second.
    assert 5 <= len(seen) <= 15, len(seen)
    last = seen[-1]
    assert set(last) >= {"states", "states_per_second", "bytes", "elapsed", "bound", "best"}
    assert last["states"] > 0 and last["bound"] > 0
    # An exception in the callback stops the search and propagates.
    def fail(_):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        ltlteam.plan(big, time_limit=10, progress=fail)


def test_verify_accepts_plans_and_catches_tampering(case_study):
    p = ltlteam.plan(case_study, suffix_weight=2.5)
    v = ltlteam.verify(case_study, p)
    assert v.valid, v.message
    assert v.cost == ltlteam.Cost(prefix=17, suffix=2, suffix_weight=2.5, objective=22)
    d = p.to_dict()
    d["prefix"][1][0] = "q12"
    v = ltlteam.verify(case_study, d)
    assert not v.valid
    assert "not adjacent" in v.message
    assert v.cost is None
    d = p.to_dict()
    d["cost"]["prefix"] = 16
    assert not ltlteam.verify(case_study, d).valid
    with pytest.raises(ValueError, match="not a plan document"):
        ltlteam.verify(case_study, {"status": "found"})
    # An infeasible document that carries a plan contradicts itself.
    with pytest.raises(ValueError, match="has no prefix, suffix or cost"):
        ltlteam.verify(case_study, dict(d, status="infeasible"))
    bare = {k: v for k, v in d.items() if k not in ("prefix", "suffix", "suffix_cycles", "cost", "lower_bound", "optimal")}
    with pytest.raises(ValueError, match="nothing to verify"):
        ltlteam.verify(case_study, dict(bare, status="infeasible"))


def test_verify_checks_the_cut_of_lasso_accepting_on_the_plans_automaton(root, case_study):
    hoa = (root / "testdata" / "case-study" / "ltl2ba-automaton.hoa").read_text()
    paper = ltlteam.Automaton.from_hoa(hoa)
    p = ltlteam.plan(case_study, lasso="accepting", automaton=paper)
    assert ltlteam.verify(case_study, p).valid
    assert ltlteam.verify(case_study, p, lasso="accepting", automaton=paper).valid
    # The cut of our own automaton is another: the plan breaks it.
    v = ltlteam.verify(case_study, p, lasso="accepting")
    assert not v.valid
    assert "breaks the cut of `lasso: accepting`" in v.message
    assert "automaton=" in v.message
    ours = ltlteam.plan(case_study, lasso="accepting")
    assert ltlteam.verify(case_study, ours, lasso="accepting").valid
    # The cycle cut one step later: the same word, the cut broken.
    d = p.to_dict()
    first, second = d["suffix"]
    d["prefix"].append(first)
    d["suffix"] = [second, first]
    d["cost"]["prefix"] += 1
    d["cost"]["objective"] += 1
    d["optimal"] = False
    assert ltlteam.verify(case_study, d).valid
    v = ltlteam.verify(case_study, d, lasso="accepting", automaton=paper)
    assert not v.valid
    assert "no run of the automaton is in an accepting state" in v.message
    with pytest.raises(ValueError, match="lasso='accepting'"):
        ltlteam.verify(case_study, p, automaton=paper)
    with pytest.raises(ValueError, match="lasso"):
        ltlteam.verify(case_study, p, lasso="sometimes")
    with pytest.raises(TypeError, match="automaton"):
        ltlteam.verify(case_study, p, lasso="accepting", automaton=hoa)


def test_pictures_and_waypoints(case_study):
    p = ltlteam.plan(case_study)
    svg = ltlteam.render_svg(case_study, p)
    assert svg.startswith("<svg") and "R1" in svg
    assert p._repr_svg_() == svg
    html = ltlteam.render_html(case_study, p.to_dict())
    assert html.lstrip().lower().startswith("<!doctype html")
    w = ltlteam.waypoints(case_study, p)
    assert w["schema"] == "ltlteam/waypoints/v1"
    assert [r["name"] for r in w["robots"]] == ["R1", "R2"]
    assert w["robots"][0]["prefix"][0]["region"] == "q1"
    assert len(w["robots"][1]["suffix"]) == 7


def test_translate_and_automata(root, case_study):
    a = ltlteam.translate("G F a & G !b")
    assert a.num_states >= 1 and a.num_edges >= 1
    assert sorted(a.atoms) == ["a", "b"]
    assert a.to_hoa().startswith("HOA: v1")
    assert a.to_spin().startswith("never {")
    assert a.to_dot().startswith("digraph")
    # HOA out and back in: the reader adds a fresh initial state, the
    # language stays, so the plan does.
    task = ltlteam.translate(case_study.task)
    again = ltlteam.Automaton.from_hoa(task.to_hoa())
    assert sorted(again.atoms) == sorted(task.atoms)
    assert again.num_states <= task.num_states + 1
    assert ltlteam.plan(case_study, automaton=again).cost == ltlteam.plan(case_study).cost
    # Spot's reading and LTL2BA's differ on unparenthesised text.
    assert (
        ltlteam.translate("a -> b -> c", syntax="ltl2ba").to_hoa()
        == ltlteam.translate("(a -> b) -> c").to_hoa()
    )
    with pytest.raises(ValueError, match="syntax takes"):
        ltlteam.translate("a", syntax="spin")
    # The paper's own automaton, as the planner's input.
    hoa = (root / "testdata" / "case-study" / "ltl2ba-automaton.hoa").read_text()
    paper = ltlteam.Automaton.from_hoa(hoa)
    assert paper.num_states == 6
    p = ltlteam.plan(case_study, automaton=paper, lasso="accepting")
    assert p.cost.prefix == 18 and p.cost.suffix == 2
    assert p.stats["automaton_states"] == 6


def test_errors_carry_their_place(root, tmp_path):
    with pytest.raises(ltlteam.FormulaError) as e:
        ltlteam.translate("G (a & & b)")
    assert (e.value.line, e.value.column) == (1, 8)
    assert "^" in str(e.value)
    assert isinstance(e.value, ValueError)
    text = (root / "examples" / "kloetzer-belta-2006.yaml").read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace("start: q3", "start: q13"))
    with pytest.raises(ltlteam.MissionError) as e:
        ltlteam.Mission.load(bad)
    err = e.value
    assert (err.line, err.column) == (45, 23)
    assert err.path == str(bad)
    assert "unknown region 'q13'" in err.message
    assert "^" in str(err) and str(bad) in str(err)
    # An unknown atom in the task: found when planning, with its place.
    bad.write_text(text.replace("q6 & q8))", "q6 & q88))"))
    m = ltlteam.Mission.load(bad)
    with pytest.raises(ltlteam.MissionError) as e:
        ltlteam.plan(m)
    assert (e.value.line, e.value.column) == (46, 43)
    assert e.value.help and "q8" in e.value.help
    # A task that does not parse.
    bad.write_text(text.replace("task: \"F(q10 &", "task: \"F(q10 & &"))
    with pytest.raises(ltlteam.MissionError) as e:
        ltlteam.plan(ltlteam.Mission.load(bad))
    assert (e.value.line, e.value.column) == (46, 16)
    assert "does not parse" in e.value.message
    # From a dict: the place is in the dict's JSON text, which is shown.
    with pytest.raises(ltlteam.MissionError) as e:
        ltlteam.Mission.from_dict(dict(TINY, robots=[{"name": "r1", "start": "z"}]))
    assert e.value.line is not None and e.value.path is None
    assert "unknown region 'z'" in str(e.value)
    with pytest.raises(TypeError, match="the task must be a formula"):
        ltlteam.Mission.from_dict(dict(TINY, task=object()))
    with pytest.raises(ltlteam.MissionError, match="not JSON"):
        ltlteam.Mission.from_dict(dict(TINY, objective={"suffix_weight": object()}))
    with pytest.raises(ltlteam.MissionError, match="cannot read"):
        ltlteam.Mission.load(tmp_path / "missing.yaml")
    with pytest.raises(ltlteam.AutomatonError) as e:
        ltlteam.Automaton.from_hoa("HOA: v1\nStates: x\n")
    assert e.value.line == 2
    # Exceptions survive pickling (for process pools and Ray).
    again = pickle.loads(pickle.dumps(err))
    assert (again.line, again.column, again.path) == (45, 23, str(bad))


def test_plan_many_keeps_the_order(root, case_study):
    tiny = ltlteam.Mission.from_dict(TINY)
    missions = [case_study, tiny, case_study, tiny]
    plans = ltlteam.plan_many(missions, workers=2)
    assert [p.status for p in plans] == ["found"] * 4
    assert [p.robots for p in plans] == [["R1", "R2"], ["r1", "r2"]] * 2
    one = [ltlteam.plan(m).to_dict() for m in missions]
    strip = lambda d: {k: v for k, v in d.items() if k != "stats"}
    assert [strip(p.to_dict()) for p in plans] == [strip(d) for d in one]
    assert ltlteam.plan_many([]) == []
    with pytest.raises(ValueError, match="workers must be at least 1"):
        ltlteam.plan_many(missions, workers=0)
    with pytest.raises(ValueError, match="suffix_weight"):
        ltlteam.plan_many(missions, suffix_weight=-1)


def test_points_are_located_in_the_regions_polygons(case_study):
    geometry = case_study.geometry()
    # Every region's own point (its polygon's centroid) lies in it, and
    # region_at finds it there, whatever the hint.
    for r in geometry["regions"]:
        x, y = r["point"]
        assert case_study.contains(r["name"], x, y), r["name"]
        assert case_study.region_at(x, y) == r["name"]
        assert case_study.region_at(x, y, hint=["q12", "q1"]) == r["name"]
    # A vertex shared by q1 and q2 lies in both: the hint decides.
    assert case_study.contains("q1", 0.7291, 0) and case_study.contains("q2", 0.7291, 0)
    assert case_study.region_at(0.7291, 0, hint=["q2"]) == "q2"
    assert case_study.region_at(0.7291, 0, hint=["q1"]) == "q1"
    # Outside the workspace.
    assert case_study.region_at(2.0, 2.0) is None
    assert not case_study.contains("q1", 2.0, 2.0)
    with pytest.raises(ValueError, match="no region 'q13'.*did you mean"):
        case_study.contains("q13", 0.5, 0.5)


def test_schedules_read_as_objects(case_study):
    plan = ltlteam.plan(case_study)
    doc = ltlteam.schedule(case_study, plan)
    s = ltlteam.Schedule(doc)
    assert s.robots == case_study.robots
    assert s.prefix_steps == len(plan.prefix) and s.cycle_steps == len(plan.suffix)
    # The paths are the plan's, the cycle repeated.
    configs = plan.prefix + plan.suffix
    for r in range(len(s.robots)):
        for g in range(s.prefix_steps + 2 * s.cycle_steps):
            assert s.region(r, g) == configs[s.step(g)][r]
    assert s.occurrence(s.prefix_steps + s.cycle_steps) == 1
    # Every ordering of the document is kept, by index.
    count = sum(len(v) for v in s.before.values())
    assert count == len(doc["before"])
    for b in doc["before"]:
        then = (s.robots.index(b["then"][0]), b["then"][1])
        first = (s.robots.index(b["first"][0]), b["first"][1], b.get("lag", 0))
        assert first in s.before[then]
    with pytest.raises(ValueError, match="ltlteam/schedule/v1"):
        ltlteam.Schedule({"schema": "ltlteam/plan/v1"})
