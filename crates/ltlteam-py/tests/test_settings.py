"""The planning settings have one table (Rust's ``ltlteam::settings``);
the Python signatures, the stub and the command line's flags follow it."""
import ast
import inspect
import os
import subprocess
from pathlib import Path

import pytest

import ltlteam
from ltlteam import _ltlteam

STUB = Path(ltlteam.__file__).with_name("_ltlteam.pyi")
NAMES = [row[0] for row in _ltlteam.SETTINGS]


def test_the_table_has_every_setting_once():
    assert len(NAMES) == len(set(NAMES))
    assert {"suffix_weight", "time_limit", "automaton", "search"} <= set(NAMES)
    for name, kind, default, help_, what in _ltlteam.SETTINGS:
        assert kind in ("number", "count", "size", "automaton") or kind.startswith("choice:")
        assert help_ and what, name


@pytest.mark.parametrize("function, leading", [(ltlteam.plan, ["mission"]),
                                               (ltlteam.plan_many, ["missions", "workers"])])
def test_python_signatures_follow_the_table(function, leading):
    params = inspect.signature(function).parameters
    names = [n for n in params if n not in leading and n != "progress"]
    assert names == NAMES
    for name, _kind, default, _help, _what in _ltlteam.SETTINGS:
        assert params[name].kind is inspect.Parameter.KEYWORD_ONLY
        assert params[name].default == default, name


@pytest.mark.parametrize("function", ["plan", "plan_many"])
def test_the_stub_follows_the_table(function):
    tree = ast.parse(STUB.read_text())
    (node,) = [n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == function]
    assert [a.arg for a in node.args.kwonlyargs] == NAMES


def test_an_unknown_setting_is_refused_by_the_native_module():
    m = ltlteam.Mission.from_dict({
        "environment": {"regions": ["a", "b"], "edges": [["a", "b"]]},
        "robots": [{"name": "R1", "start": "a"}],
        "task": "F b",
    })
    with pytest.raises(TypeError, match="unexpected keyword argument 'speed'"):
        _ltlteam.plan(m._native, speed=2)
    with pytest.raises(TypeError, match="max_states must be an int"):
        _ltlteam.plan(m._native, max_states="many")
    assert '"status":"found"' in _ltlteam.plan(m._native, time_limit=5, search="astar").replace(" ", "")


def test_the_command_line_flags_follow_the_table():
    binary = os.environ.get("LTLTEAM_BIN")
    if not binary:
        pytest.skip("LTLTEAM_BIN is not set")
    text = subprocess.run([binary, "plan", "--help"], capture_output=True, text=True,
                          check=True).stdout
    for name, _kind, _default, help_, _what in _ltlteam.SETTINGS:
        flag = "--" + name.replace("_", "-")
        (line,) = [l for l in text.splitlines() if l.strip().startswith(flag + " ")]
        assert help_ in line
