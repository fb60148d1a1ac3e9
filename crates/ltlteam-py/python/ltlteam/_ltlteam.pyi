"""Type stubs of the native module. Use the package ``ltlteam`` instead."""

from typing import Any, Callable, Dict, List, Optional, Tuple, Union

__version__: str

class NativeMission:
    @staticmethod
    def load(path: str) -> NativeMission: ...
    @staticmethod
    def from_json(text: str, base_dir: Optional[str] = None) -> NativeMission: ...
    def source_json(self) -> str: ...
    @property
    def path(self) -> Optional[str]: ...
    @property
    def base_dir(self) -> str: ...
    @property
    def robots(self) -> List[str]: ...
    @property
    def regions(self) -> List[str]: ...
    @property
    def task(self) -> str: ...

class NativeAutomaton:
    @staticmethod
    def from_hoa(text: str) -> NativeAutomaton: ...
    @property
    def num_states(self) -> int: ...
    @property
    def num_edges(self) -> int: ...
    @property
    def atoms(self) -> List[str]: ...
    def to_hoa(self) -> str: ...
    def to_spin(self) -> str: ...
    def to_dot(self) -> str: ...

def translate(formula: str, syntax: str = "spot") -> NativeAutomaton: ...
# The planning settings: (name, kind, default, help, what), one row each,
# in the order of the keyword arguments below.
SETTINGS: List[Tuple[str, str, Optional[str], str, str]]

def plan(
    mission: NativeMission,
    progress: Optional[Callable[[Dict[str, Any]], Any]] = None,
    *,
    automaton: Optional[NativeAutomaton] = None,
    suffix_weight: Optional[float] = None,
    lasso: Optional[str] = None,
    max_states: Optional[int] = None,
    time_limit: Optional[float] = None,
    memory_limit: Union[int, str, None] = None,
    suboptimal: Optional[float] = None,
    search: Optional[str] = None,
) -> str: ...
def plan_many(
    missions: List[NativeMission],
    workers: Optional[int] = None,
    *,
    automaton: Optional[NativeAutomaton] = None,
    suffix_weight: Optional[float] = None,
    lasso: Optional[str] = None,
    max_states: Optional[int] = None,
    time_limit: Optional[float] = None,
    memory_limit: Union[int, str, None] = None,
    suboptimal: Optional[float] = None,
    search: Optional[str] = None,
) -> List[str]: ...
def verify(mission: NativeMission, plan: str) -> str: ...
def revise(
    mission: NativeMission,
    plan: str,
    at: int,
    block: List[str],
    block_edges: List[Tuple[str, str]],
    lose: List[str],
    at_region: List[Tuple[str, str]],
    task: Optional[str],
    repair: bool,
    **settings: Any,
) -> str: ...
def render_svg(mission: NativeMission, plan: str) -> str: ...
def render_html(mission: NativeMission, plan: str) -> str: ...
def waypoints(mission: NativeMission, plan: str) -> str: ...
def schedule(mission: NativeMission, plan: str, lockstep: bool = False) -> str: ...
def geometry(mission: NativeMission) -> str: ...
