"""ltlteam: plan the motion of a robot team from a task in Linear Temporal Logic.

A mission describes a workspace as regions and adjacencies, where each robot
starts, and a task in LTL over the regions. :func:`plan` returns, for every
robot, a finite prefix of regions and then a suffix repeated forever,
together satisfying the task, never two robots in one region, never two
robots swapping across a border, at minimum cost. Every plan has passed an
independent verifier.

>>> import ltlteam
>>> m = ltlteam.Mission.load("examples/kloetzer-belta-2006.yaml")
>>> p = ltlteam.plan(m)
>>> p.status, p.cost.objective
('found', 19)

The semantics and outputs are those of the ``ltlteam`` command:
``Plan.to_dict()`` equals what ``ltlteam plan --json`` prints.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from typing import (
    Any,
    Callable,
    Dict,
    Iterable,
    List,
    Mapping,
    Optional,
    Sequence,
    Tuple,
    Union,
)

from . import _ltlteam
from ._errors import AutomatonError, FormulaError, MissionError, RevisionError

__version__: str = _ltlteam.__version__

__all__ = [
    "Automaton",
    "AutomatonError",
    "Cost",
    "FormulaError",
    "Mission",
    "MissionError",
    "Plan",
    "RevisionError",
    "Schedule",
    "Verification",
    "VelocityField",
    "controllers",
    "plan",
    "plan_many",
    "render_html",
    "render_svg",
    "schedule",
    "trace",
    "translate",
    "verify",
    "waypoints",
]

PathLike = Union[str, "os.PathLike[str]"]
Number = Union[int, float]


def _plain(value: Any) -> Any:
    """A value made of JSON types: tuples and arrays become lists, number
    types of other libraries (numpy) become floats."""
    if value is None or isinstance(value, (bool, int, float, str)):
        return value
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)) or hasattr(value, "tolist"):
        seq = value.tolist() if hasattr(value, "tolist") else value
        if isinstance(seq, (list, tuple)):
            return [_plain(v) for v in seq]
        return _plain(seq)
    if hasattr(value, "__float__"):
        return float(value)
    return value


def _expect(value: Any, name: str, types: Any, what: str) -> None:
    """Raises TypeError naming the argument when ``value`` is not of ``types``."""
    allowed = types if isinstance(types, tuple) else (types,)
    # bool is an int to isinstance; a flag is no number of states.
    if not isinstance(value, allowed) or (isinstance(value, bool) and bool not in allowed):
        raise TypeError(f"{name} must be {what}, not {type(value).__name__}")


def _optional(value: Any, name: str, types: Any, what: str) -> None:
    if value is not None:
        _expect(value, name, types, what)


def _nodes(nodes: Any, name: str) -> List[str]:
    """The members of a group or a class's regions: an iterable of nodes,
    never a string (whose letters would become regions)."""
    if isinstance(nodes, (str, bytes)):
        raise TypeError(
            f"{name} must be a list of nodes, not a string; write [{nodes!r}] for one node"
        )
    try:
        return [str(n) for n in nodes]
    except TypeError:
        raise TypeError(f"{name} must be a list of nodes, not {type(nodes).__name__}") from None


class Mission:
    """A checked mission: workspace, robots, task and objective.

    Make one with :meth:`load` (a YAML or JSON mission file),
    :meth:`from_dict` (the same keys as a file) or :meth:`from_networkx`.
    Bad input raises :class:`MissionError` with the line and column.
    """

    __slots__ = ("_native", "_source")

    def __init__(self, native: _ltlteam.NativeMission, source: Dict[str, Any]) -> None:
        self._native = native
        self._source = source

    @classmethod
    def load(cls, path: PathLike) -> "Mission":
        """Reads a mission file (YAML or JSON, docs/mission-format.md).

        Maps the file names (grid maps, GeoJSON) are read relative to it.

        >>> m = ltlteam.Mission.load("examples/kloetzer-belta-2006.yaml")
        >>> m.robots
        ['R1', 'R2']
        """
        _expect(path, "path", (str, os.PathLike), "a path (str or os.PathLike)")
        native = _ltlteam.NativeMission.load(os.fspath(path))
        return cls(native, json.loads(native.source_json()))

    @classmethod
    def from_dict(
        cls, d: Mapping[str, Any], *, base_dir: Optional[PathLike] = None
    ) -> "Mission":
        """A mission from a dict with the keys of a mission file.

        Maps it names by path are read relative to ``base_dir`` (default:
        the current directory). Errors point into the dict's JSON text,
        which the message shows.

        >>> m = ltlteam.Mission.from_dict({
        ...     "environment": {"regions": ["a", "b"], "edges": [["a", "b"]]},
        ...     "robots": [{"name": "r", "start": "a"}],
        ...     "task": "G F b"})
        """
        _expect(d, "d", Mapping, "a mapping with the keys of a mission file")
        if "task" in d and not isinstance(d["task"], str):
            raise TypeError(f"the task must be a formula (str), not {type(d['task']).__name__}")
        try:
            text = json.dumps(_plain(dict(d)), indent=2, allow_nan=False)
        except (TypeError, ValueError) as e:
            raise MissionError(
                f"the mission holds a value that is not JSON: {e}", str(e)
            ) from None
        base = os.fspath(base_dir) if base_dir is not None else os.getcwd()
        native = _ltlteam.NativeMission.from_json(text, base)
        return cls(native, json.loads(text))

    @classmethod
    def from_networkx(
        cls,
        G: Any,
        robots: Mapping[str, Any],
        task: str,
        *,
        groups: Optional[Mapping[str, Iterable[Any]]] = None,
        cost: Optional[str] = "weight",
        objective: Optional[Mapping[str, Any]] = None,
        syntax: Optional[str] = None,
        classes: Optional[Mapping[str, Mapping[str, Any]]] = None,
    ) -> "Mission":
        """A mission on a networkx graph.

        Nodes are regions, named ``str(node)``; the node attributes
        ``stay``, ``at`` and ``polygon`` are honoured. Edges are undirected
        adjacencies whose cost is the edge attribute ``cost`` (default
        ``"weight"``; 1 where absent, or everywhere with ``cost=None``).
        ``robots`` maps a robot's name to its start node, or to a mapping
        ``{"start": node, "class": name}``; ``groups`` maps a group name to
        nodes, ``classes`` a class name to its ``regions`` (nodes or
        groups), ``edges`` (extra ``(u, v)`` or ``(u, v, cost)``) and
        ``cost_factor``, as in a mission file; ``objective`` is the
        mission's ``objective`` mapping and ``syntax`` its ``syntax``
        (``"spot"`` or ``"ltl2ba"``).

        >>> import networkx as nx
        >>> G = nx.path_graph(["a", "b", "c"])
        >>> m = ltlteam.Mission.from_networkx(G, {"r1": "a"}, "G F c")
        """
        _expect(task, "task", str, "a formula (str)")
        _expect(robots, "robots", Mapping, "a mapping from robot names to start nodes")
        _optional(groups, "groups", Mapping, "a mapping from group names to lists of nodes")
        if not hasattr(G, "is_directed") or not hasattr(G, "edges"):
            raise TypeError(f"G must be a networkx graph, not {type(G).__name__}")
        if G.is_directed():
            raise MissionError(
                "from_networkx takes an undirected graph (adjacency goes both "
                "ways); pass G.to_undirected()",
                "the graph is directed",
            )
        if G.is_multigraph():
            raise MissionError(
                "from_networkx takes a simple graph; merge parallel edges first "
                "(nx.Graph(G))",
                "the graph has parallel edges",
            )
        regions: List[Any] = []
        for node, data in G.nodes(data=True):
            region: Dict[str, Any] = {"name": str(node)}
            for key in ("stay", "at", "polygon"):
                if key in data:
                    region[key] = _plain(data[key])
            regions.append(region if len(region) > 1 else str(node))
        edges: List[List[Any]] = []
        for u, v, data in G.edges(data=True):
            edge: List[Any] = [str(u), str(v)]
            if cost is not None and cost in data:
                edge.append(_plain(data[cost]))
            edges.append(edge)
        environment: Dict[str, Any] = {"regions": regions, "edges": edges}
        if groups:
            environment["groups"] = {
                str(name): _nodes(nodes, f"groups[{name!r}]") for name, nodes in groups.items()
            }
        def robot(name: Any, start: Any) -> Dict[str, Any]:
            if isinstance(start, Mapping):
                r = {"name": str(name), "start": str(start.get("start"))}
                if "class" in start:
                    r["class"] = str(start["class"])
                return r
            return {"name": str(name), "start": str(start)}

        d: Dict[str, Any] = {
            "environment": environment,
            "robots": [robot(name, start) for name, start in robots.items()],
            "task": task,
        }
        if classes is not None:
            d["classes"] = {
                str(c): {
                    k: ([[str(x) if j < 2 else _plain(x) for j, x in enumerate(e)] for e in v]
                        if k == "edges" else _nodes(v, f"classes[{c!r}]['regions']") if k == "regions" else _plain(v))
                    for k, v in spec.items()
                }
                for c, spec in classes.items()
            }
        if syntax is not None:
            d["syntax"] = syntax
        if objective is not None:
            d["objective"] = dict(objective)
        return cls.from_dict(d)

    def to_dict(self) -> Dict[str, Any]:
        """The mission as a dict with the keys of a mission file, as written
        (maps still named by path). ``Mission.from_dict(m.to_dict(),
        base_dir=m.base_dir)`` is the same mission."""
        return json.loads(json.dumps(self._source))

    @property
    def robots(self) -> List[str]:
        """The robots' names, in the order of every configuration."""
        return self._native.robots

    @property
    def regions(self) -> List[str]:
        """The regions' names."""
        return self._native.regions

    @property
    def task(self) -> str:
        """The task, as written."""
        return self._native.task

    @property
    def path(self) -> Optional[str]:
        """The file the mission was read from, if any."""
        return self._native.path

    @property
    def base_dir(self) -> str:
        """The folder the mission's maps are read from."""
        return self._native.base_dir

    def geometry(self) -> Dict[str, Any]:
        """The workspace's geometry: ``regions``, each ``{"name", "point",
        "polygon"}`` (the point is the region's ``at``, else its polygon's
        centroid, else ``None``), ``edges`` as pairs of names, and
        ``robots``, each ``{"name", "start"}``."""
        return json.loads(_ltlteam.geometry(self._native))

    def contains(self, region: str, x: float, y: float) -> bool:
        """Whether the point ``(x, y)`` (map coordinates) lies in the
        region's polygon; its border counts as inside. A ``ValueError``
        for an unknown region (with the nearest name) or one without a
        polygon.

        >>> m.contains("q1", 0.55, 0.1)
        True
        """
        return _ltlteam.contains(self._native, str(region), float(x), float(y))

    def region_at(self, x: float, y: float, hint: Sequence[str] = ()) -> Optional[str]:
        """The region whose polygon holds the point ``(x, y)``, the
        ``hint`` regions tried first (where a robot was and where it goes),
        or ``None`` when none does.

        >>> m.region_at(0.55, 0.1)
        'q1'
        """
        return _ltlteam.region_at(self._native, float(x), float(y), [str(h) for h in hint])

    def __reduce__(self):  # type: ignore[no-untyped-def]
        # Missions cross process boundaries (multiprocessing, Ray) as their
        # source, read again on the other side.
        return (_restore_mission, (self._source, self.base_dir))

    def __repr__(self) -> str:
        where = f" from {self.path!r}" if self.path else ""
        return (
            f"<ltlteam.Mission{where}: {len(self.regions)} regions, "
            f"robots {self.robots}, task {self.task!r}>"
        )


def _restore_mission(source: Dict[str, Any], base_dir: str) -> Mission:
    return Mission.from_dict(source, base_dir=base_dir)


@dataclass(frozen=True)
class Cost:
    """A plan's costs: ``objective = prefix + suffix_weight * suffix``.

    Costs are exact decimals in the mission (thousandths); they read as
    ``int`` when whole.
    """

    prefix: Number
    """The cost of the steps from the start up to the first suffix
    configuration."""
    suffix: Number
    """The cost of one traversal of the cycle."""
    suffix_weight: Number
    """The weight of the suffix in the objective."""
    objective: Number
    """prefix + suffix_weight × suffix."""


class Plan:
    """The result of :func:`plan`.

    ``status`` is ``"found"`` (a verified plan), ``"infeasible"`` (no plan
    exists; ``reason`` says why) or ``"limit"`` (a limit stopped the search;
    ``reason`` says which, and the best verified plan so far may be there
    with its ``lower_bound`` and ``gap``). ``prefix`` and ``suffix`` are
    lists of configurations, each a list of region names in the order of
    ``robots``; the suffix repeats forever.
    """

    def __init__(self, document: Dict[str, Any], mission: Mission) -> None:
        self._doc = document
        self._mission = mission

    @property
    def status(self) -> str:
        """``"found"``, ``"infeasible"`` or ``"limit"``."""
        return self._doc["status"]

    @property
    def reason(self) -> Optional[str]:
        """Why there is no plan, or which limit stopped the search."""
        return self._doc.get("reason")

    @property
    def robots(self) -> List[str]:
        """The robots, in the order of every configuration."""
        return list(self._doc["robots"])

    @property
    def improvements(self) -> List[Dict[str, Any]]:
        """Each better verified plan of an anytime run (a time limit, or a
        team too large for the exact search): ``time_ms``, ``objective``,
        ``lower_bound``."""
        return [dict(i) for i in self._doc.get("improvements", [])]

    @property
    def classes(self) -> Optional[List[str]]:
        """Each robot's class, in the order of ``robots``, for missions with
        classes."""
        c = self._doc.get("classes")
        return None if c is None else list(c)

    @property
    def prefix(self) -> Optional[List[List[str]]]:
        """The configurations before the cycle (the start first)."""
        p = self._doc.get("prefix")
        return None if p is None else [list(c) for c in p]

    @property
    def suffix(self) -> Optional[List[List[str]]]:
        """The configurations repeated forever."""
        s = self._doc.get("suffix")
        return None if s is None else [list(c) for c in s]

    @property
    def suffix_cycles(self) -> Optional[int]:
        """How many traversals of the cycle of occupied sets the listed
        suffix holds (more than 1 when one traversal leaves the robots
        permuted)."""
        return self._doc.get("suffix_cycles")

    @property
    def cost(self) -> Optional[Cost]:
        """The plan's costs, when there is a plan."""
        c = self._doc.get("cost")
        return None if c is None else Cost(**c)

    @property
    def optimal(self) -> bool:
        """Whether the plan is proven optimal."""
        return bool(self._doc.get("optimal", False))

    @property
    def lower_bound(self) -> Optional[Number]:
        """A proven lower bound on the optimal objective."""
        return self._doc.get("lower_bound")

    @property
    def gap(self) -> Optional[Number]:
        """With status ``"limit"`` and a plan: its objective minus the lower
        bound."""
        return self._doc.get("gap")

    @property
    def revision(self) -> Optional[Dict[str, Any]]:
        """For a revised plan (:meth:`revise`): ``of``, ``at``, ``history``
        (the configurations before this plan), ``changes`` (each with its
        ``kind`` and the configuration ``from`` which it holds), ``method``
        (``"repair"`` or ``"replan"``) and ``time_ms``; ``None`` otherwise."""
        return self._doc.get("revision")

    def revise(
        self,
        mission: Mission,
        *,
        at: int,
        block: Sequence[str] = (),
        block_edges: Sequence[Tuple[str, str]] = (),
        lose: Sequence[str] = (),
        at_region: Optional[Mapping[str, str]] = None,
        task: Optional[str] = None,
        repair: bool = False,
        time_limit: Optional[float] = None,
        max_states: Optional[int] = None,
        memory_limit: Union[int, str, None] = None,
        suffix_weight: Optional[float] = None,
        search: str = "astar",
    ) -> "Plan":
        """Revises this plan while the team runs, as ``ltlteam revise``
        does: the team has reached configuration ``at`` of the plan's run
        (prefix, then the cycle repeated); from then on the regions of
        ``block`` are closed, the passages of ``block_edges`` too, the
        robots of ``lose`` stand still for good, the robots of
        ``at_region`` are in the regions given, and ``task``, if given,
        replaces the task (the history does not count for it). The answer
        is the cheapest continuation (or, with ``repair``, the old plan
        kept or rejoined by a detour where that holds), verified with the
        history before it; ``status`` ``"infeasible"`` says why none
        exists. Bad input raises :class:`RevisionError`.

        >>> q = p.revise(m, at=4, block=["q7"], lose=["R2"])
        >>> q.revision["changes"][0]["kind"]
        'block'
        """
        _expect(mission, "mission", Mission, "an ltlteam.Mission")
        if self.suffix is None:
            raise RevisionError(
                f'the plan\'s status is "{self.status}" and it carries no plan: there is no run to revise'
            )
        _expect(at, "at", int, "a configuration number (an int, 0 or more)")
        if isinstance(at, bool) or at < 0:
            raise RevisionError(f"at= must be a configuration number, 0 or more; found {at!r}")
        block = [str(_plain(q)) for q in block]
        lose = [str(_plain(r)) for r in lose]
        edges = []
        for e in block_edges:
            pair = list(e)
            if len(pair) != 2:
                raise RevisionError(f"block_edges= takes pairs of regions (a, b); found {e!r}")
            edges.append((str(pair[0]), str(pair[1])))
        placed = [(str(r), str(q)) for r, q in (at_region or {}).items()]
        _optional(task, "task", str, "a formula (a str)")
        _expect(repair, "repair", bool, "a bool")
        settings = {
            "time_limit": time_limit,
            "max_states": max_states,
            "memory_limit": memory_limit,
            "suffix_weight": suffix_weight,
            "search": search,
        }
        document = _ltlteam.revise(
            mission._native,
            json.dumps(self._doc),
            at,
            block,
            edges,
            lose,
            placed,
            task,
            repair,
            **settings,
        )
        return Plan(json.loads(document), mission)

    @property
    def stats(self) -> Dict[str, Any]:
        """The run's figures (sizes of the team, quotient, automaton and
        product, states expanded, bytes, the search, the time)."""
        return dict(self._doc.get("stats") or {})

    @property
    def mission(self) -> Mission:
        """The mission planned."""
        return self._mission

    def to_dict(self) -> Dict[str, Any]:
        """The plan document (schema ``ltlteam/plan/v1``), equal to what
        ``ltlteam plan --json`` prints for the same mission."""
        return json.loads(json.dumps(self._doc))

    def to_json(self, indent: Optional[int] = 2) -> str:
        """The plan document as JSON text."""
        return json.dumps(self._doc, indent=indent)

    def _repr_svg_(self) -> Optional[str]:
        """The plan drawn over its workspace, for Jupyter."""
        if self._doc.get("suffix"):
            return render_svg(self._mission, self)
        return None

    def __repr__(self) -> str:
        if self.cost is not None:
            return (
                f"<ltlteam.Plan {self.status}: objective {self.cost.objective}, "
                f"{len(self.prefix or [])} prefix and {len(self.suffix or [])} suffix "
                f"configurations>"
            )
        return f"<ltlteam.Plan {self.status}: {self.reason}>"


@dataclass(frozen=True)
class Verification:
    """The verdict of :func:`verify`."""

    valid: bool
    """Whether the plan holds."""
    message: str
    """What was found: the costs when valid, the first problem when not."""
    cost: Optional[Cost]
    """The recomputed costs, when valid."""


class Automaton:
    """A Büchi automaton: from :func:`translate` or :meth:`from_hoa`, and
    usable as ``plan(..., automaton=...)``."""

    __slots__ = ("_native",)

    def __init__(self, native: _ltlteam.NativeAutomaton) -> None:
        self._native = native

    @classmethod
    def from_hoa(cls, text: str) -> "Automaton":
        """Reads a state-based Büchi automaton in HOA v1; raises
        :class:`AutomatonError` with the line and column."""
        _expect(text, "text", str, "HOA text (str)")
        return cls(_ltlteam.NativeAutomaton.from_hoa(text))

    @property
    def num_states(self) -> int:
        """The number of states."""
        return self._native.num_states

    @property
    def num_edges(self) -> int:
        """The number of edges."""
        return self._native.num_edges

    @property
    def atoms(self) -> List[str]:
        """The atomic propositions."""
        return self._native.atoms

    def to_hoa(self) -> str:
        """The automaton in HOA v1."""
        return self._native.to_hoa()

    def to_spin(self) -> str:
        """The automaton as a Spin never claim."""
        return self._native.to_spin()

    def to_dot(self) -> str:
        """The automaton in Graphviz DOT."""
        return self._native.to_dot()

    def __reduce__(self):  # type: ignore[no-untyped-def]
        # Pickled as its HOA text (for process pools and Ray).
        return (Automaton.from_hoa, (self.to_hoa(),))

    def _shape(self) -> str:
        # The HOA text without its name line: the states, edges and atoms.
        return "\n".join(l for l in self.to_hoa().splitlines() if not l.startswith("name:"))

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Automaton) and self._shape() == other._shape()

    def __hash__(self) -> int:
        return hash(self._shape())

    def __repr__(self) -> str:
        return f"<ltlteam.Automaton: {self.num_states} states, {self.num_edges} edges>"


def translate(formula: str, *, syntax: str = "spot") -> Automaton:
    """Translates an LTL formula into a Büchi automaton.

    ``syntax`` is ``"spot"`` (Spot's precedence) or ``"ltl2ba"``. A formula
    that does not parse raises :class:`FormulaError` with its column.

    >>> ltlteam.translate("G F a").num_states
    2
    """
    _expect(formula, "formula", str, "a formula (str)")
    _expect(syntax, "syntax", str, "'spot' or 'ltl2ba'")
    return Automaton(_ltlteam.translate(formula, syntax))


# The planning settings, one table shared with ``ltlteam plan``'s flags:
# (name, kind, default, help, what). The signatures of ``plan`` and
# ``plan_many`` list them in this order; a test holds them to it.
_SETTINGS = _ltlteam.SETTINGS
_KIND_TYPES: Dict[str, Any] = {
    "number": (int, float),
    "count": int,
    "size": (int, str),
    "automaton": Automaton,
}


def _options(given: Dict[str, Any]) -> Dict[str, Any]:
    """The planning settings among ``given`` (a function's arguments),
    their types checked as the table says, for the native functions."""
    out: Dict[str, Any] = {}
    for name, kind, default, _help, what in _SETTINGS:
        value = given[name]
        types = str if kind.startswith("choice:") else _KIND_TYPES[kind]
        if default is None:
            _optional(value, name, types, what)
        else:
            _expect(value, name, types, what)
        out[name] = value._native if isinstance(value, Automaton) else value
    return out


def plan(
    mission: Mission,
    *,
    automaton: Optional[Automaton] = None,
    suffix_weight: Optional[float] = None,
    lasso: Optional[str] = None,
    max_states: Optional[int] = None,
    time_limit: Optional[float] = None,
    memory_limit: Union[int, str, None] = None,
    suboptimal: Optional[float] = None,
    search: str = "astar",
    progress: Optional[Callable[[Dict[str, Any]], Any]] = None,
) -> Plan:
    """Plans a mission: an optimal, verified plan, or why there is none.

    The options are those of ``ltlteam plan``: ``suffix_weight`` and
    ``lasso`` (``"free"`` or ``"accepting"``) override the mission's
    objective; ``automaton`` plans with a given automaton; ``max_states``,
    ``time_limit`` (seconds) and ``memory_limit`` (bytes, or a size such as
    ``"8G"``) stop the search with status ``"limit"``; ``suboptimal`` (W ≥ 1)
    accepts a plan proven within W of the optimum; ``search`` is ``"astar"``
    or ``"dijkstra"``. ``progress``, when given, is called about 10 times a
    second with a dict of the figures so far (``states``,
    ``states_per_second``, ``bytes``, ``elapsed``, ``bound``, ``best``).

    The search runs without the GIL, so threads plan in parallel; Ctrl-C
    stops it and raises ``KeyboardInterrupt``.

    >>> p = ltlteam.plan(m, time_limit=10)
    >>> p.status
    'found'
    """
    given = dict(locals())
    _expect(mission, "mission", Mission, "an ltlteam.Mission")
    if progress is not None and not callable(progress):
        raise TypeError(f"progress must be callable, not {type(progress).__name__}")
    settings = _options(given)
    document = _ltlteam.plan(mission._native, progress=progress, **settings)
    return Plan(json.loads(document), mission)


def plan_many(
    missions: Sequence[Mission],
    *,
    workers: Optional[int] = None,
    automaton: Optional[Automaton] = None,
    suffix_weight: Optional[float] = None,
    lasso: Optional[str] = None,
    max_states: Optional[int] = None,
    time_limit: Optional[float] = None,
    memory_limit: Union[int, str, None] = None,
    suboptimal: Optional[float] = None,
    search: str = "astar",
) -> List[Plan]:
    """Plans many missions with the same options on ``workers`` Rust
    threads (default: one per core); the plans come back in order.

    >>> plans = ltlteam.plan_many([m1, m2, m3], workers=2)
    """
    given = dict(locals())
    missions = list(missions)
    for i, m in enumerate(missions):
        _expect(m, f"missions[{i}]", Mission, "an ltlteam.Mission")
    _optional(workers, "workers", int, "an int")
    settings = _options(given)
    documents = _ltlteam.plan_many([m._native for m in missions], workers=workers, **settings)
    return [Plan(json.loads(d), m) for d, m in zip(documents, missions)]


def _document(plan: Union[Plan, Mapping[str, Any], str], mission: Any) -> str:
    """The plan document's JSON text, from a Plan, a dict or JSON text,
    once ``mission`` is checked to be a Mission."""
    _expect(mission, "mission", Mission, "an ltlteam.Mission")
    if isinstance(plan, Plan):
        return json.dumps(plan._doc)
    if isinstance(plan, str):
        return plan
    if isinstance(plan, Mapping):
        return json.dumps(_plain(dict(plan)))
    raise TypeError(
        f"plan must be an ltlteam.Plan, a plan document (dict) or its JSON text, "
        f"not {type(plan).__name__}"
    )


def schedule(
    mission: Mission, plan: Union[Plan, Mapping[str, Any], str], *, lockstep: bool = False
) -> Dict[str, Any]:
    """A schedule for executing the plan without lockstep, as ``ltlteam
    schedule`` writes it (schema ``ltlteam/schedule/v1``): the minimal one,
    or with ``lockstep=True`` the full barrier. The plan is verified first.

    >>> s = ltlteam.schedule(m, p)
    >>> s["before"][0]
    {'first': ['R2', 0], 'then': ['R1', 1], 'lag': 0}
    """
    doc = _document(plan, mission)
    _expect(lockstep, "lockstep", bool, "a bool")
    return json.loads(_ltlteam.schedule(mission._native, doc, lockstep))


class Schedule:
    """A schedule document (schema ``ltlteam/schedule/v1``, as
    :func:`schedule` returns it) as objects, by robot index: each robot's
    path through the plan's steps (``prefix_steps`` configurations, then
    the ``cycle_steps`` of the cycle, repeated), the orderings between
    moves and the moves made together.

    ``before[(r, t)]`` lists ``(a, s, lag)``: robot ``r`` starts its move
    into step ``t`` only after robot ``a`` has made its move into step
    ``s`` (``lag`` cycles earlier); ``together[(r, t)]`` lists the moves
    (robot, step) made at once with robot ``r``'s into step ``t``.

    >>> s = ltlteam.Schedule(ltlteam.schedule(m, p))
    >>> s.region(0, 0)
    'q1'
    """

    def __init__(self, document: Mapping[str, Any]) -> None:
        if not isinstance(document, Mapping) or document.get("schema") != "ltlteam/schedule/v1":
            raise ValueError("a schedule document has the schema 'ltlteam/schedule/v1'")
        self.robots: List[str] = list(document["robots"])
        index = {r: i for i, r in enumerate(self.robots)}
        self.prefix_steps: int = int(document["prefix_steps"])
        self.cycle_steps: int = int(document["cycle_steps"])
        if self.cycle_steps < 1:
            raise ValueError("a schedule's cycle has at least one step")
        self.paths: List[List[str]] = [list(p) for p in document["paths"]]
        self.before: Dict[Tuple[int, int], List[Tuple[int, int, int]]] = {}
        for b in document.get("before", []):
            a, s = index[b["first"][0]], int(b["first"][1])
            r, t = index[b["then"][0]], int(b["then"][1])
            self.before.setdefault((r, t), []).append((a, s, int(b.get("lag", 0))))
        self.together: Dict[Tuple[int, int], List[Tuple[int, int]]] = {}
        for group in document.get("together", []):
            members = [(index[m[0]], int(m[1])) for m in group]
            for m in members:
                self.together[m] = members

    def step(self, g: int) -> int:
        """The plan step of a robot's ``g``-th configuration (the cycle
        repeated)."""
        P, C = self.prefix_steps, self.cycle_steps
        return g if g < P else P + (g - P) % C

    def occurrence(self, g: int) -> int:
        """Which pass of the cycle the ``g``-th configuration is in (0 in
        the prefix)."""
        P, C = self.prefix_steps, self.cycle_steps
        return 0 if g < P else (g - P) // C

    def region(self, r: int, g: int) -> str:
        """Robot ``r``'s region at its ``g``-th configuration."""
        return self.paths[r][self.step(g)]

    def moves(self, r: int, g: int) -> bool:
        """Whether robot ``r`` moves from its ``g``-th configuration to the
        next."""
        return self.region(r, g) != self.region(r, g + 1)

    def cycle_moves(self, r: int) -> bool:
        """Whether robot ``r`` moves at all in the cycle."""
        P = self.prefix_steps
        return any(self.moves(r, g) for g in range(P, P + self.cycle_steps))

    def __repr__(self) -> str:
        return (
            f"Schedule(robots={len(self.robots)}, prefix_steps={self.prefix_steps}, "
            f"cycle_steps={self.cycle_steps}, orderings={sum(map(len, self.before.values()))})"
        )


def verify(
    mission: Mission,
    plan: Union[Plan, Mapping[str, Any], str],
    *,
    lasso: Optional[str] = None,
    automaton: Optional[Automaton] = None,
) -> Verification:
    """Checks a plan (a :class:`Plan` or a plan document as a dict) against
    the mission, as ``ltlteam verify`` does: the start, every step
    (adjacency, staying, collisions, swaps), the task on the lasso, and the
    stated costs. Under ``lasso="accepting"`` (the mission's, or given
    here) the paper's cut is checked too: on the task's own automaton, or
    on ``automaton``, the one the plan was made with.

    >>> ltlteam.verify(m, p).valid
    True
    """
    if automaton is not None:
        _expect(automaton, "automaton", Automaton, "an ltlteam.Automaton")
    doc = _document(plan, mission)
    settings = {}
    if lasso is not None:
        settings["lasso"] = lasso
    if automaton is not None:
        settings["automaton"] = automaton._native
    v = json.loads(_ltlteam.verify(mission._native, doc, **settings))
    cost = None if v["cost"] is None else Cost(**v["cost"])
    return Verification(valid=v["valid"], message=v["message"], cost=cost)


def _number(value: Any, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        try:
            return float(value)  # numpy scalars
        except (TypeError, ValueError):
            raise TypeError(f"{name} must be a number, not {type(value).__name__}") from None
    return float(value)


def controllers(
    mission: Mission,
    plan: Union[Plan, Mapping[str, Any]],
    *,
    speed: Number = 1.0,
    radius: Number = 0.0,
) -> Dict[str, Any]:
    """The feedback controllers of the plan's moves and waits, as ``ltlteam
    controllers`` writes them (schema ``ltlteam/controllers/v1``,
    docs/motion.md): per region and next region, cells tiling the region
    with their vertex velocities, each checked at its vertices, and the
    time bound. ``radius`` moves the regions' walls in by the robots'
    safety radius. The regions need outlines; the plan is verified first.
    """
    doc = _document(plan, mission)
    return json.loads(
        _ltlteam.controllers(mission._native, doc, _number(speed, "speed"), _number(radius, "radius"))
    )


class VelocityField:
    """The plan's feedback controllers as a velocity field, for driving
    robots by velocity (the ROS 2 executor's ``--velocity`` mode):
    ``field.velocity(region, next, x, y)`` is the velocity that the
    controller of the move from ``region`` into ``next`` (``None``:
    staying in ``region``) gives at the point, at most ``speed`` fast;
    ``(0, 0)`` outside the region. The same controllers as
    :func:`controllers` (docs/motion.md); a move or wait the plan does not
    make gets its controller when first asked for. ``radius`` moves the
    regions' walls in by the robots' reach. The plan is verified first.
    """

    def __init__(
        self,
        mission: Mission,
        plan: Union[Plan, Mapping[str, Any]],
        *,
        speed: Number = 1.0,
        radius: Number = 0.0,
    ) -> None:
        doc = _document(plan, mission)
        self._native = _ltlteam.NativeField(
            mission._native, doc, _number(speed, "speed"), _number(radius, "radius")
        )

    @property
    def speed(self) -> float:
        """The speed bound the controllers were made for."""
        return self._native.speed

    def velocity(self, region: str, next: Optional[str], x: Number, y: Number) -> Tuple[float, float]:
        """The velocity at ``(x, y)`` while moving from ``region`` into
        ``next`` (or staying, ``next=None``)."""
        return self._native.velocity(region, next, float(x), float(y))


def trace(
    mission: Mission,
    plan: Union[Plan, Mapping[str, Any]],
    *,
    speed: Number = 1.0,
    dt: Optional[Number] = None,
    unicycle: Optional[Number] = None,
    radius: Number = 0.0,
    arrays: bool = True,
) -> Dict[str, Any]:
    """The team run through the plan under its controllers in continuous
    time, as ``ltlteam trace`` writes it (schema ``ltlteam/trace/v1``,
    docs/motion.md): ``t``, per robot ``positions`` and ``regions``, and
    the ``checks``; with ``unicycle=L``, unicycles driven at a point ``L``
    ahead of the axle, with ``headings`` and ``bodies`` (the axles). With
    numpy installed and ``arrays`` true, ``t`` is an array and each
    robot's positions (and axles) an ``(n, 2)`` array, ready to plot.
    """
    doc = _document(plan, mission)
    step = None if dt is None else _number(dt, "dt")
    offset = None if unicycle is None else _number(unicycle, "unicycle")
    out = json.loads(
        _ltlteam.trace(
            mission._native, doc, _number(speed, "speed"), step, offset, _number(radius, "radius")
        )
    )
    if arrays:
        try:
            import numpy  # type: ignore[import-not-found]
        except ImportError:
            return out
        out["t"] = numpy.asarray(out["t"], dtype=float)
        out["positions"] = {r: numpy.asarray(p, dtype=float) for r, p in out["positions"].items()}
        if "bodies" in out:
            out["bodies"] = {r: numpy.asarray(p, dtype=float) for r, p in out["bodies"].items()}
            out["headings"] = {r: numpy.asarray(h, dtype=float) for r, h in out["headings"].items()}
    return out


def render_svg(mission: Mission, plan: Union[Plan, Mapping[str, Any]]) -> str:
    """The plan drawn over its workspace as SVG text, as ``ltlteam render
    -o plan.svg`` writes it."""
    doc = _document(plan, mission)
    return _ltlteam.render_svg(mission._native, doc)


def render_html(mission: Mission, plan: Union[Plan, Mapping[str, Any]]) -> str:
    """A self-contained HTML page that animates the plan, as ``ltlteam
    render -o plan.html`` writes it."""
    doc = _document(plan, mission)
    return _ltlteam.render_html(mission._native, doc)


def waypoints(mission: Mission, plan: Union[Plan, Mapping[str, Any]]) -> Dict[str, Any]:
    """Each robot's waypoints in map coordinates (schema
    ``ltlteam/waypoints/v1``, docs/waypoints.md)."""
    doc = _document(plan, mission)
    return json.loads(_ltlteam.waypoints(mission._native, doc))
