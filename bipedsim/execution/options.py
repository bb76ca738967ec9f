"""Run options: one frozen object holding every setting of a run, loadable from YAML and echoed into reports.

Each component keeps its settings under its own key (``sensor``, ``costtogo``, ``footsteps``, ``subgoal``,
``route``, ``monitor``) plus top-level run settings. A dotted override such as ``sensor.range_m=2`` changes
one field (the sweep engine and ``--set`` use it).
"""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, get_args, get_origin

from bipedsim.errors import OptionsError, SpecError
from bipedsim.planning.costtogo import CostToGoConfig
from bipedsim.planning.footsteps import SearchBudget
from bipedsim.planning.route import RouteConfig, SubgoalConfig
from bipedsim.sensing.raycast import SensorConfig
from bipedsim.specio import SpecReader, join

HeuristicName = Literal["costtogo", "euclidean"]


def default_max_steps(route_length_m: float) -> int:
    """Step cap when ``max_steps`` is not set: four times the steps a route of this length needs, plus 60."""
    return int(math.ceil(4.0 * route_length_m / 0.25)) + 60


@dataclass(frozen=True)
class FootstepOptions:
    """How the executive calls the footstep planner each cycle.

    Attributes:
        heuristic: ``costtogo`` (the mid tier) or ``euclidean`` (straight line to the subgoal).
        budget_s: wall-clock planning budget per cycle [s]; the best partial plan is used when it runs out.
        budget_expansions: if set, an expansion budget replaces the wall-clock budget (deterministic mode).
        window_m: side of the square window around the robot the search may use [m].
        horizon_m: the search goal is a point this far ahead along the cost-to-go descent when the subgoal is
            farther [m] (receding horizon: every cycle replans anyway).
        goal_tolerance_m: tolerance of the final goal for the feet midpoint [m].
        heuristic_weight: weight of the heuristic in the A* priority (1 = plain A*). Above 1 the search,
            seeded with the previous plan, only extends that plan from its end (its deepest state always has
            the lowest priority), so the walk keeps every lateral detour of earlier plans and zigzags.
        far_heuristic_weight: the weight when the search aims at a subgoal beyond the horizon (the sensed
            frontier is at the robot's feet, so there is no local goal): only a partial plan can come back,
            and a greedier search reaches farther within the budget.
        local_goal_tolerance_m: goal radius of a search towards anything but the final goal (a route subgoal
            or a receding-horizon local goal) [m].
        min_local_goal_distance_m: a local goal closer than this to the robot (the sensed frontier is at its
            feet) is not used; the search then aims at the subgoal with ``far_heuristic_weight`` [m].
    """

    heuristic: HeuristicName = "costtogo"
    budget_s: float = 1.0
    budget_expansions: int | None = None
    window_m: float = 6.0
    horizon_m: float = 2.0
    goal_tolerance_m: float = 0.25
    heuristic_weight: float = 1.0
    far_heuristic_weight: float = 1.5
    local_goal_tolerance_m: float = 0.4
    min_local_goal_distance_m: float = 0.6

    @property
    def budget(self) -> SearchBudget:
        """The per-cycle search budget: expansions when ``budget_expansions`` is set, else seconds."""
        if self.budget_expansions is not None:
            return SearchBudget.of_expansions(self.budget_expansions)
        return SearchBudget.of_seconds(self.budget_s)

    def __post_init__(self) -> None:
        if self.heuristic not in ("costtogo", "euclidean"):
            raise OptionsError(f"footsteps.heuristic must be costtogo or euclidean, got {self.heuristic!r}")
        for name in ("budget_s", "window_m", "horizon_m", "goal_tolerance_m", "local_goal_tolerance_m"):
            if not getattr(self, name) > 0:
                raise OptionsError(f"footsteps.{name} must be positive, got {getattr(self, name)}")
        if not self.min_local_goal_distance_m >= 0:
            raise OptionsError(
                f"footsteps.min_local_goal_distance_m must be >= 0, got {self.min_local_goal_distance_m}")
        if self.budget_expansions is not None and self.budget_expansions < 1:
            raise OptionsError(f"footsteps.budget_expansions must be at least 1, got {self.budget_expansions}")
        for name in ("heuristic_weight", "far_heuristic_weight"):
            if not getattr(self, name) >= 1.0:
                raise OptionsError(f"footsteps.{name} must be >= 1, got {getattr(self, name)}")


@dataclass(frozen=True)
class MonitorOptions:
    """Execution monitoring and escalation (paper section 3.5).

    Attributes:
        window_steps: progress is measured over this many steps.
        min_progress_m: a drop in route cost-to-go below this over the window is "no progress" [m].
        longer_search_factor: the first escalation multiplies the planning budget by this.
    """

    window_steps: int = 6
    min_progress_m: float = 0.3
    longer_search_factor: float = 4.0

    def __post_init__(self) -> None:
        if self.window_steps < 2:
            raise OptionsError(f"monitor.window_steps must be at least 2, got {self.window_steps}")
        if not self.min_progress_m > 0:
            raise OptionsError(f"monitor.min_progress_m must be positive, got {self.min_progress_m}")
        if not self.longer_search_factor >= 1:
            raise OptionsError(f"monitor.longer_search_factor must be >= 1, got {self.longer_search_factor}")


@dataclass(frozen=True)
class RunOptions:
    """Every setting of a run.

    ``max_steps=None`` scales the step cap to the route length (:func:`default_max_steps`); every new route
    raises it to the steps so far plus the new route's cap.
    """

    seed: int = 0
    step_duration_s: float = 1.0
    max_steps: int | None = None
    map_cell_size_m: float = 0.02
    robot: str = "biped"
    sensor: SensorConfig = field(default_factory=SensorConfig)
    costtogo: CostToGoConfig = field(default_factory=CostToGoConfig)
    footsteps: FootstepOptions = field(default_factory=FootstepOptions)
    subgoal: SubgoalConfig = field(default_factory=SubgoalConfig)
    route: RouteConfig = field(default_factory=RouteConfig)
    monitor: MonitorOptions = field(default_factory=MonitorOptions)

    def __post_init__(self) -> None:
        if not self.step_duration_s > 0:
            raise OptionsError(f"step_duration_s must be positive, got {self.step_duration_s}")
        if self.max_steps is not None and self.max_steps < 1:
            raise OptionsError(f"max_steps must be at least 1, got {self.max_steps}")
        if not 0.005 <= self.map_cell_size_m <= 0.1:
            raise OptionsError(f"map_cell_size_m must be within 0.005-0.1 m, got {self.map_cell_size_m}")

    @property
    def deterministic(self) -> bool:
        """True when planning does not depend on wall-clock time (an expansion budget is set)."""
        return self.footsteps.budget_expansions is not None

    def to_dict(self) -> dict[str, Any]:
        """Plain JSON-ready dict of every setting (angles in radians, lengths in metres)."""
        return dataclasses.asdict(self)

    def with_overrides(self, overrides: dict[str, Any]) -> RunOptions:
        """A copy with dotted-key overrides applied, e.g. ``{"sensor.range_m": 2.0}``."""
        data = self.to_dict()
        for key, value in overrides.items():
            node = data
            parts = key.split(".")
            for part in parts[:-1]:
                if part not in node or not isinstance(node[part], dict):
                    raise OptionsError(f"unknown option {key!r}")
                node = node[part]
            if parts[-1] not in node:
                raise OptionsError(f"unknown option {key!r}")
            node[parts[-1]] = value
        return options_from_dict(data)


def _coerce(r: SpecReader | None, value: Any, tp: Any, key: str) -> Any:
    """Check ``value`` against the annotation ``tp`` and convert ints to floats where a float is wanted."""

    def fail(msg: str) -> typing.NoReturn:
        if r is not None:
            r.fail(key, msg)
        raise OptionsError(f"{key}: {msg}")

    origin = get_origin(tp)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in get_args(tp) if a is not type(None)]
        if value is None:
            if type(None) in get_args(tp):
                return None
            fail("must not be null")
        return _coerce(r, value, args[0], key)
    if origin is Literal:
        if value not in get_args(tp):
            fail(f"must be one of {', '.join(map(str, get_args(tp)))}; got {value!r}")
        return value
    if tp is bool:
        if not isinstance(value, bool):
            fail(f"expected true or false, got {value!r}")
        return value
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            fail(f"expected an integer, got {value!r}")
        return value
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(float(value)):
            fail(f"expected a number, got {value!r}")
        return float(value)
    if tp is str:
        if not isinstance(value, str):
            fail(f"expected a string, got {value!r}")
        return value
    if dataclasses.is_dataclass(tp):
        return _build(r, tp, value, key)
    return value


def _build(r: SpecReader | None, cls: Any, data: Any, key: str) -> Any:
    if not isinstance(data, dict):
        if r is not None:
            r.fail(key, f"expected a mapping, got {data!r}")
        raise OptionsError(f"{key or 'options'}: expected a mapping")
    hints = typing.get_type_hints(cls)
    names = [f.name for f in dataclasses.fields(cls) if f.init]
    kwargs = {}
    for k, v in data.items():
        if k not in names:
            msg = f"unknown option (expected one of: {', '.join(names)})"
            if r is not None:
                r.fail(join(key, str(k)), msg)
            raise OptionsError(f"{join(key, str(k))}: {msg}")
        kwargs[k] = _coerce(r, v, hints[k], join(key, k))
    try:
        return cls(**kwargs)
    except OptionsError as exc:
        if r is not None:
            r.fail(_culprit(cls, kwargs, str(exc), key), str(exc))
        raise


def _culprit(cls: Any, kwargs: dict[str, Any], message: str, key: str) -> str:
    """Key path of the option a section's validation refused, so the error names that key's own line.

    The option that fails on its own (the others at their defaults) is the culprit; when none does (a rule
    joining several options), the given option the message names (the longest such name); else the section.
    """
    for k, v in kwargs.items():
        try:
            cls(**{k: v})
        except OptionsError:
            return join(key, k)
        except Exception:  # noqa: BLE001 - any other failure says nothing about which key is at fault
            continue
    named = [k for k in kwargs if k in message]
    return join(key, max(named, key=len)) if named else key


def options_from_dict(data: dict[str, Any]) -> RunOptions:
    """Build and validate :class:`RunOptions` from a (possibly partial) nested dict."""
    out: RunOptions = _build(None, RunOptions, data, "")
    return out


def load_options(path: str | Path) -> RunOptions:
    """Load run options from a YAML file (any subset of the keys of :class:`RunOptions`).

    Raises:
        SpecError: the file is missing or a value is invalid (file, key and line in the message).
    """
    r = SpecReader.from_file(path, SpecError)
    out: RunOptions = _build(r, RunOptions, r.data, "")
    return out
