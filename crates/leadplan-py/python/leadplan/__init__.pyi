"""Type stubs of leadplan (the native module leadplan._leadplan, re-exported)."""

import os
from typing import Dict, List, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

_Path = Union[str, "os.PathLike[str]"]

class SceneError(ValueError):
    """A scene that cannot be loaded or planned on: unknown name, unreadable file,
    malformed TOML (the message names the file, line and column) or an impossible item,
    start or goal."""

class InvalidPlan(Exception):
    """The independent validator rejected a plan: the message is its first violation (or
    says that the plan holds no path)."""

def scenes() -> List[str]:
    """The names of the shipped scenes (``Setup(name)`` loads one)."""

def load_plan(path: _Path) -> Plan:
    """Reads a plan file (written by ``Plan.save`` or ``leadplan solve --plan``).

    Raises ``OSError`` when it cannot be read and ``ValueError`` when it is malformed."""

class Plan:
    """A plan: the path a solve found (or none, with the reason) and its statistics.

    Segment ``i`` is ``configurations[start:stop]`` for ``(start, stop) = segments[i]``,
    in mode ``modes[i]``."""

    @property
    def solved(self) -> bool:
        """Whether a path was found."""
    @property
    def failure(self) -> Optional[str]:
        """Why there is no path (None when solved)."""
    @property
    def scene(self) -> str:
        """The scene's name."""
    @property
    def planner(self) -> str:
        """The lead strategy that planned it: "augmented", "dijkstra" or "uniform"."""
    @property
    def seed(self) -> int:
        """The seed of the solve."""
    @property
    def configurations(self) -> npt.NDArray[np.float64]:
        """Every configuration of the path in order: a new (N, dof) float64 array
        ((0, dof) when unsolved)."""
    @property
    def segments(self) -> List[Tuple[int, int]]:
        """The index range ``(start, stop)`` of each segment in ``configurations``."""
    @property
    def modes(self) -> List[Tuple[str, Tuple[float, ...]]]:
        """The mode of each segment: ``(family name, co-parameters)``."""
    @property
    def stats(self) -> Dict[str, Union[int, float]]:
        """Work counts (ints: ``iterations``, ``tree_nodes``, ``transitions_attempted``,
        ``mode_changes``, ...) and, for a solve, times in seconds (floats: keys ending in
        ``_time``). A plan read by ``load_plan`` has only the counts its file records."""
    def to_json(self) -> str:
        """The plan file's text (JSON)."""
    def save(self, path: _Path) -> None:
        """Writes the plan file to ``path``."""

class Setup:
    """A scene ready to be solved: a shipped scene by name (``scenes()``) or the path of a
    scene TOML file, with the scene's planner settings (its ``[planner]`` table over the
    defaults).

    Raises ``SceneError`` when the scene is unknown or its file is unreadable or
    malformed."""

    def __init__(self, scene: _Path) -> None: ...
    @staticmethod
    def from_toml(text: str, file: str = "<string>") -> Setup:
        """A scene given as TOML text; ``file`` names it in error messages."""
    @property
    def name(self) -> str:
        """The scene's name."""
    @property
    def description(self) -> str:
        """The scene's one-line description."""
    @property
    def digest(self) -> str:
        """The digest of the scene file, as plan files record it."""
    @property
    def dof(self) -> int:
        """Degrees of freedom: the length of one configuration."""
    @property
    def families(self) -> List[str]:
        """The names of the scene's mode families."""
    def read_config(self, path: _Path) -> None:
        """Reads planner settings from a TOML file (fields of ``PlannerConfig``), merged
        key by key onto the scene's own ``[planner]`` settings."""
    def solve(
        self,
        planner: str = "augmented",
        seed: int = 1,
        time_limit: Optional[float] = None,
        simplify: bool = True,
    ) -> Plan:
        """Solves the scene with the lead strategy ``planner`` ("augmented", "dijkstra"
        or "uniform") and ``seed`` (the same seed gives the same plan). ``time_limit``
        (seconds) bounds this solve, else the settings' limit (60 s by default).
        ``simplify`` (default True) shortens the first solution with the multi-modal path
        simplifier, as ``leadplan solve`` does; False returns the first solution as found.

        Runs without the interpreter lock; Ctrl-C stops it and raises
        ``KeyboardInterrupt``. Running out of time or iterations returns an unsolved plan.
        Raises ``ValueError`` for a bad argument and ``SceneError`` when the scene cannot
        be planned on."""
    def preflight(self, tries: Optional[int] = None) -> List[Dict[str, Union[str, List[str]]]]:
        """The scene's preflight warnings (what ``leadplan solve`` and ``leadplan info``
        print): dicts with "warning" ("impossible_edge", "goal_box_unreachable" or
        "start_touching"), "message", "fix" and "families"; empty when there are none.
        ``tries`` (default 512, as ``--probe-tries``) sets the probe's seeded tries per
        family edge and for the goal box for this call; 0 raises ``ValueError``."""
    def validate(self, plan: Plan) -> None:
        """Runs the independent validator; returns None when the plan is valid.

        Raises ``InvalidPlan`` with the first violation (or when the plan holds no path)
        and ``ValueError`` for a plan of another scene."""
    def render_svg(self, plan: Optional[Plan], path: _Path) -> None:
        """Writes the SVG picture of ``plan`` (the scene alone when None) to ``path``."""
    def render_html(self, plan: Plan, path: _Path) -> None:
        """Writes the self-contained HTML page animating ``plan`` to ``path``."""
