"""``Plan.to_dict()`` equals ``ltlteam plan --json`` (all but the time), on
the case study and on every mission of the planner's corpus; a networkx
mission plans as the same mission written in YAML."""

import json
import subprocess

import pytest

import ltlteam

from conftest import ROOT

CORPUS = sorted((ROOT / "testdata" / "missions").glob("*.yaml"))
MIXED = sorted((ROOT / "testdata" / "mixed").glob("*.yaml"))[::5] + [
    ROOT / "examples" / "mixed-team" / "mission.yaml"
]


def without_time(d):
    d = json.loads(json.dumps(d))
    d.get("stats", {}).pop("time_ms", None)
    for i in d.get("improvements", []):
        i["time_ms"] = None
    return d


def cli_plan(cli, path, *args):
    out = subprocess.run(
        [cli, "plan", str(path), "--json", "--quiet", *args],
        capture_output=True,
        text=True,
    )
    assert out.returncode in (0, 1, 3), out.stderr
    return json.loads(out.stdout)


def test_the_corpus_is_there():
    assert len(CORPUS) >= 100


@pytest.mark.parametrize(
    "path", [ROOT / "examples" / "kloetzer-belta-2006.yaml"] + CORPUS + MIXED, ids=lambda p: p.name
)
def test_to_dict_equals_the_cli_json(cli, path):
    mine = ltlteam.plan(ltlteam.Mission.load(path)).to_dict()
    assert without_time(mine) == without_time(cli_plan(cli, path))


def test_options_give_the_same_json(cli):
    path = ROOT / "examples" / "kloetzer-belta-2006.yaml"
    hoa = ROOT / "testdata" / "case-study" / "ltl2ba-automaton.hoa"
    m = ltlteam.Mission.load(path)
    mine = ltlteam.plan(
        m,
        suffix_weight=2.5,
        lasso="accepting",
        automaton=ltlteam.Automaton.from_hoa(hoa.read_text()),
    ).to_dict()
    theirs = cli_plan(
        cli, path, "--suffix-weight", "2.5", "--lasso", "accepting", "--automaton", str(hoa)
    )
    assert without_time(mine) == without_time(theirs)
    big = ROOT / "testdata" / "ladder" / "grid16x16-3robots-paper.yaml"
    mine = ltlteam.plan(ltlteam.Mission.load(big), max_states=3000).to_dict()
    assert mine["status"] == "limit"
    assert without_time(mine) == without_time(cli_plan(cli, big, "--max-states", "3000"))


def grid_from_yaml_mission(path):
    """The grid of a mission from scripts/grid_mission.py, as networkx."""
    import networkx as nx

    d = ltlteam.Mission.load(path).to_dict()
    G = nx.Graph()
    G.add_nodes_from(d["environment"]["regions"])
    G.add_edges_from(tuple(e) for e in d["environment"]["edges"])
    robots = {r["name"]: r["start"] for r in d["robots"]}
    return G, robots, d["task"], d["environment"]["groups"]


def test_networkx_grid_plans_as_the_yaml_mission(cli):
    import networkx as nx

    path = ROOT / "testdata" / "ladder" / "grid9x9-3robots-surveil3.yaml"
    G, robots, task, groups = grid_from_yaml_mission(path)
    m = ltlteam.Mission.from_networkx(G, robots, task, groups=groups)
    mine = ltlteam.plan(m).to_dict()
    assert mine["status"] == "found"
    assert without_time(mine) == without_time(cli_plan(cli, path))
    # Edge weights and node attributes are honoured.
    H = nx.Graph()
    H.add_node("a", at=(0.0, 0.0))
    H.add_node("b", at=(1.0, 0.0), stay=False)
    H.add_node("c", at=(2.0, 0.0))
    H.add_edge("a", "b", weight=2.5)
    H.add_edge("b", "c", cost=4, weight=0.5)
    m = ltlteam.Mission.from_networkx(H, {"r": "a"}, "F c")
    assert m.to_dict()["environment"]["regions"][1] == {"name": "b", "at": [1.0, 0.0], "stay": False}
    assert ltlteam.plan(m).cost.prefix == 3
    m = ltlteam.Mission.from_networkx(H, {"r": "a"}, "F c", cost="cost")
    assert ltlteam.plan(m).cost.prefix == 5
    m = ltlteam.Mission.from_networkx(H, {"r": "a"}, "F c", cost=None)
    assert ltlteam.plan(m).cost.prefix == 2
    # Tuple nodes (networkx's own grids) are named by str(); quote them in the task.
    g = nx.grid_2d_graph(3, 3)
    m = ltlteam.Mission.from_networkx(g, {"r": (0, 0)}, 'G F "(2, 2)" & G F "(0, 0)"')
    p = ltlteam.plan(m)
    assert p.status == "found" and p.cost.suffix == 8
    with pytest.raises(ltlteam.MissionError, match="undirected"):
        ltlteam.Mission.from_networkx(nx.DiGraph(H), {"r": "a"}, "F c")


def test_networkx_mixed_team_plans_as_the_yaml_mission(cli):
    import networkx as nx

    G = nx.grid_2d_graph(4, 3)
    G = nx.relabel_nodes(G, {(x, y): f"c{x}_{y}" for x, y in G.nodes})
    classes = {"ground": {"regions": ["c0_0", "c1_0", "c0_1", "c1_1", "c0_2", "c1_2"]},
               "drone": {"cost_factor": 0.5, "edges": [("c0_0", "c3_2", 2)]}}
    robots = {"g1": {"start": "c0_0", "class": "ground"}, "d1": {"start": "c3_0", "class": "drone"}}
    task = "G F g1@c1_2 & G F drone@c0_0 & F (pair>=2)"
    m = ltlteam.Mission.from_networkx(G, robots, task, classes=classes, groups={"pair": ["c1_1", "c2_1"]})
    p = ltlteam.plan(m)
    assert p.status == "found" and p.classes == ["ground", "drone"]
    assert p.stats["interchangeable"] == [["g1"], ["d1"]]
    assert ltlteam.verify(m, p).valid


def test_a_large_team_gets_a_routed_plan_and_its_bound(cli, tmp_path):
    import networkx as nx

    G = nx.grid_2d_graph(8, 8)
    G = nx.relabel_nodes(G, {(x, y): f"c{x}_{y}" for x, y in G.nodes})
    robots = {f"R{i}": f"c{i % 8}_{i // 8}" for i in range(12)}
    m = ltlteam.Mission.from_networkx(G, robots, "G F c7_7 & G F c0_7 & G F c7_0 & F c5_6 & G F (c2_7 & c6_2)")
    p = ltlteam.plan(m, max_states=500)
    # Past the explicit search's states: the routed plan first, then
    # cheaper ones; the last meets the bound (21: a shorter way into the
    # visits' cycle), so the answer is proven without the search.
    assert p.improvements[0]["by"] == "routed"
    assert p.improvements[-1]["objective"] == p.cost.objective
    assert p.status == "found" and p.optimal and p.gap is None
    assert p.lower_bound == p.cost.objective == 21
    assert ltlteam.verify(m, p).valid
    path = tmp_path / "large.json"
    path.write_text(json.dumps(m.to_dict()))
    assert without_time(p.to_dict()) == without_time(cli_plan(cli, path, "--max-states", "500"))
