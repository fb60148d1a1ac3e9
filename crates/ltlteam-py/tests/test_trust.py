"""Trust in the Python API: wrong types raise TypeError naming the argument,
plan documents are accepted as Plan, dict or JSON text and verified before
they are drawn, automata pickle, and every output reads back."""

import json
import pickle

import pytest

import ltlteam


def test_wrong_types_raise_type_errors_that_name_the_argument(case_study):
    calls = [
        (lambda: ltlteam.plan(None), "mission"),
        (lambda: ltlteam.plan("examples/x.yaml"), "mission"),
        (lambda: ltlteam.plan(case_study, max_states="10"), "max_states"),
        (lambda: ltlteam.plan(case_study, max_states=True), "max_states"),
        (lambda: ltlteam.plan(case_study, time_limit="1"), "time_limit"),
        (lambda: ltlteam.plan(case_study, suffix_weight=[1]), "suffix_weight"),
        (lambda: ltlteam.plan(case_study, automaton="G F a"), "automaton"),
        (lambda: ltlteam.plan(case_study, search=1), "search"),
        (lambda: ltlteam.plan(case_study, memory_limit=1.5), "memory_limit"),
        (lambda: ltlteam.plan(case_study, progress=3), "progress"),
        (lambda: ltlteam.plan_many([case_study, None]), "missions[1]"),
        (lambda: ltlteam.verify(None, {}), "mission"),
        (lambda: ltlteam.verify(case_study, 3), "plan"),
        (lambda: ltlteam.render_svg(None, {}), "mission"),
        (lambda: ltlteam.waypoints(case_study, None), "plan"),
        (lambda: ltlteam.translate(None), "formula"),
        (lambda: ltlteam.Automaton.from_hoa(None), "text"),
        (lambda: ltlteam.Mission.load(None), "path"),
        (lambda: ltlteam.Mission.from_dict(None), "d"),
        (
            lambda: ltlteam.Mission.from_dict(
                {"environment": {"regions": ["a"]}, "robots": [], "task": None}
            ),
            "task",
        ),
    ]
    for call, name in calls:
        with pytest.raises(TypeError) as e:
            call()
        assert name in str(e.value), (name, str(e.value))
        assert "_native" not in str(e.value)


def test_a_group_given_as_a_string_is_refused_not_split_into_letters():
    nx = pytest.importorskip("networkx")
    G = nx.path_graph(["a", "b", "ab"])
    with pytest.raises(TypeError) as e:
        ltlteam.Mission.from_networkx(G, {"r": "a"}, "G F hub", groups={"hub": "ab"})
    assert "groups['hub']" in str(e.value)
    m = ltlteam.Mission.from_networkx(G, {"r": "a"}, "G F hub", groups={"hub": ["ab"]})
    assert ltlteam.plan(m).status == "found"


def test_a_null_task_is_an_error_not_the_formula_null():
    d = {
        "environment": {"regions": ["a", "null"], "edges": [["a", "null"]]},
        "robots": [{"name": "r", "start": "a"}],
    }
    with pytest.raises(TypeError):
        ltlteam.Mission.from_dict({**d, "task": None})


def test_integer_networkx_nodes_are_regions_in_the_task():
    nx = pytest.importorskip("networkx")
    G = nx.path_graph(5)
    m = ltlteam.Mission.from_networkx(G, {"r": 2}, "G F 1 & G F 0")
    p = ltlteam.plan(m)
    assert p.status == "found"
    assert p.cost.objective == 3


def test_plans_are_accepted_as_plan_dict_or_json_text(case_study):
    p = ltlteam.plan(case_study)
    for given in (p, p.to_dict(), p.to_json()):
        v = ltlteam.verify(case_study, given)
        assert v.valid, v.message
        assert v.cost.objective == 18


def test_drawing_a_plan_that_does_not_hold_is_refused(case_study):
    d = ltlteam.plan(case_study).to_dict()
    d["suffix"].pop()
    assert not ltlteam.verify(case_study, d).valid
    for draw in (ltlteam.render_svg, ltlteam.render_html, ltlteam.waypoints):
        with pytest.raises(ValueError) as e:
            draw(case_study, d)
        assert "does not hold" in str(e.value)


def test_automata_pickle():
    a = ltlteam.translate("G F a & F G !b")
    b = pickle.loads(pickle.dumps(a))
    assert b == a
    assert b.num_states == a.num_states and b.atoms == a.atoms


def test_an_automaton_of_another_task_is_a_value_error(case_study):
    with pytest.raises(ValueError) as e:
        ltlteam.plan(case_study, automaton=ltlteam.translate("F q5"))
    assert "does not match the task" in str(e.value)


def test_every_example_reads_back_through_the_api(root):
    examples = sorted(root.glob("examples/**/*.yaml"))
    checked = 0
    for path in examples:
        if "\ntask:" not in path.read_text():
            continue
        m = ltlteam.Mission.load(path)
        large = "warehouse-large" in str(path)
        p = ltlteam.plan(m, time_limit=2 if large else None)
        if p.suffix is None:
            continue
        again = json.loads(p.to_json())
        assert ltlteam.verify(m, again).valid, path
        assert ltlteam.render_svg(m, again).startswith("<svg")
        assert "<html" in ltlteam.render_html(m, again)
        assert p._repr_svg_() is not None
        try:
            w = ltlteam.waypoints(m, again)
            assert w["schema"] == "ltlteam/waypoints/v1"
        except ValueError as e:
            assert "has no position" in str(e), path
        checked += 1
    assert checked >= 10
