"""Run options: one frozen object holding every setting of a run, loadable from YAML and echoed into reports.

Each component keeps its settings under its own key (``sensor``, ``costtogo``, ``footsteps`` with its nested
``footsteps.terrain``, ``subgoal``, ``route``, ``monitor``) plus top-level run settings. A dotted override such
as ``sensor.range_m=2`` changes one field (the sweep engine and ``--set`` use it).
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
from bipedsim.limits import MAX_SEED
from bipedsim.planning.costtogo import CostToGoConfig
from bipedsim.planning.footsteps import FootstepConfig
from bipedsim.planning.route import RouteConfig, SubgoalConfig
from bipedsim.sensing.raycast import SensorConfig
from bipedsim.specio import SpecReader, join


def default_max_steps(route_length_m: float) -> int:
    """Step cap when ``max_steps`` is not set: four times the steps a route of this length needs, plus 60."""
    return int(math.ceil(4.0 * route_length_m / 0.25)) + 60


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
    footsteps: FootstepConfig = field(default_factory=FootstepConfig)
    subgoal: SubgoalConfig = field(default_factory=SubgoalConfig)
    route: RouteConfig = field(default_factory=RouteConfig)
    monitor: MonitorOptions = field(default_factory=MonitorOptions)

    def __post_init__(self) -> None:
        if not 0 <= self.seed <= MAX_SEED:
            raise OptionsError(f"seed must be within 0..{MAX_SEED} (2**63 - 1), got {self.seed}")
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


def check_map_window(options: RunOptions, world_size_xy: tuple[float, float], what: str = "height map") -> None:
    """Check the largest window a run reads from its tiled height map (the footstep window; the whole world
    when ``footsteps.window_m`` is None) against :data:`bipedsim.limits.MAP_CELLS`, before the run starts.

    Raises:
        OptionsError: the window holds too many cells (the message names the size, the cell size and the
            variable that raises the limit).
    """
    from bipedsim.grid import check_cells

    side = options.footsteps.window_m
    size = (side, side) if side is not None else world_size_xy
    check_cells(size, options.map_cell_size_m, f"footstep window of the {what}")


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
