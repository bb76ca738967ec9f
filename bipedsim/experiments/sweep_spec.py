"""SWEEP.yaml: which runs an experiment sweep makes, validated into a frozen :class:`SweepSpec`.

A sweep is worlds x seeds x settings. Settings either vary as a cartesian product (``options``: a list of
values per dotted option key) or come as an explicit list (``runs``)::

    name: range-vs-heuristic        # optional (default: the file's stem)
    worlds: [terrain, trap]         # bundled world names or paths (relative to this file)
    seeds: [0, 1]                   # a list of seeds, or N for seeds 0..N-1
    config: base.yaml               # optional run options file applied to every run
    base_options:                   # optional options applied to every run (after config)
      max_steps: 5
      footsteps.budget_expansions: 3000
    options:                        # the cartesian product of these lists
      sensor.range_m: [2, 4]
      footsteps.heuristic: [euclidean, costtogo]
    # or instead of options:
    # runs:
    #   - {world: trap, seed: 3, options: {sensor.range_m: 2}}   # world/seed default to every worlds/seeds
    #   - {options: {subgoal.method: carrot}}

Every run is validated against :class:`RunOptions` when the file is read, so a bad value fails before any run
starts, with the file, key and line.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from bipedsim import limits
from bipedsim.errors import InputError, SweepSpecError, WorldSpecError
from bipedsim.execution.options import RunOptions, load_options
from bipedsim.resources import resolve_world
from bipedsim.specio import SpecReader, join

TOP_KEYS = ("name", "worlds", "seeds", "config", "base_options", "options", "runs")
RUN_KEYS = ("world", "seed", "options")


@dataclass(frozen=True)
class RunSpec:
    """One run of a sweep.

    Attributes:
        run_id: stable id: a hash of world, seed and overrides (the same run has the same id in every sweep).
        world: the world as written in the sweep file (a bundled name or a path).
        world_path: the world file the run loads.
        seed: the run's seed.
        overrides: every dotted-key option set on top of the defaults, sorted by key (base and varied).
        varied: the values of the sweep's varied settings for this run, in the sweep's column order.
    """

    run_id: str
    world: str
    world_path: str
    seed: int
    overrides: tuple[tuple[str, Any], ...]
    varied: tuple[tuple[str, Any], ...]

    def options(self) -> RunOptions:
        """The run's options: defaults, then the overrides, then the seed."""
        return RunOptions().with_overrides({**dict(self.overrides), "seed": self.seed})


@dataclass(frozen=True)
class SweepSpec:
    """A validated sweep file.

    Attributes:
        name: the sweep's name.
        path: the file it was read from.
        varied_keys: the settings that take more than one value across the runs, in file order.
        runs: every run, in file order (each setting combination, then world, then seed).
    """

    name: str
    path: str
    varied_keys: tuple[str, ...]
    runs: tuple[RunSpec, ...]


def run_id(world: str, seed: int, overrides: dict[str, Any]) -> str:
    """Stable 12-hex-digit id of a run."""
    blob = json.dumps({"world": world, "seed": seed, "overrides": sorted(overrides.items())},
                      sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(blob.encode()).hexdigest()[:12]


def _flatten(r: SpecReader, value: Any, key: str, prefix: str, out: dict[str, tuple[Any, str]]) -> None:
    """Dotted keys of a (possibly nested) mapping -> (value, key path in the file)."""
    for k, v in r.mapping(value, key).items():
        if not isinstance(k, str) or not k:
            r.fail(key, f"option keys must be strings, got {k!r}")
        child_key, dotted = join(key, k), f"{prefix}.{k}" if prefix else k
        if isinstance(v, dict):
            _flatten(r, v, child_key, dotted, out)
            continue
        if dotted == "seed":
            r.fail(child_key, "set seeds with the top-level seeds list")
        out[dotted] = (v, child_key)


def _canonical(options: RunOptions, dotted: str) -> Any:
    node: Any = options.to_dict()
    for part in dotted.split("."):
        node = node[part]
    return node


def _check(r: SpecReader, base: RunOptions, overrides: dict[str, Any], key: str) -> RunOptions:
    if isinstance(overrides.get("robot"), str):
        from bipedsim.resources import resolve_robot

        try:
            resolve_robot(overrides["robot"])
        except InputError as exc:
            r.fail(key, str(exc))
    try:
        return base.with_overrides(overrides)
    except (InputError, ValueError, TypeError) as exc:
        r.fail(key, str(exc))


def _worlds(r: SpecReader, d: dict[str, Any]) -> list[tuple[str, str]]:
    value = r.require(d, "worlds")
    items = [value] if isinstance(value, str) else r.sequence(value, "worlds")
    if not items:
        r.fail("worlds", "must list at least one world")
    out = []
    for i, w in enumerate(items):
        key = join("worlds", i) if not isinstance(value, str) else "worlds"
        out.append(_world(r, w, key))
    return out


def _world(r: SpecReader, w: Any, key: str) -> tuple[str, str]:
    name = r.string(w, key)
    local = r.path.parent / name
    try:
        path = local if ("/" in name or name.endswith((".yaml", ".yml"))) and local.exists() else resolve_world(name)
    except WorldSpecError as exc:
        r.fail(key, f"no such world file or bundled world: {name!r};{exc.reason.split(';', 1)[-1]}")
    if not Path(path).is_file():
        r.fail(key, f"no such world file or bundled world: {name!r}")
    return name, str(path)


def _cap_message(n: float, max_runs: int | None) -> str | None:
    """None when a sweep of ``n`` runs is allowed, else why not (the cap and how to raise it)."""
    cap = max_runs if max_runs is not None else limits.SWEEP_RUNS.value
    if n <= cap:
        return None
    return (f"the sweep would make {n:,.0f} runs, more than the cap of {cap:,.0f} (raise it with "
            f"bipedsim sweep --max-runs N or {limits.SWEEP_RUNS.env}=N)")


def _seeds(r: SpecReader, d: dict[str, Any], max_runs: int | None = None) -> list[int]:
    value = d.get("seeds", [0])
    if isinstance(value, int) and not isinstance(value, bool):
        if value < 1:
            r.fail("seeds", f"a seed count must be at least 1, got {value}")
        too_many = _cap_message(value, max_runs)
        if too_many is not None:
            r.fail("seeds", too_many)
        return list(range(value))
    items = r.sequence(value, "seeds")
    if not items:
        r.fail("seeds", "must list at least one seed")
    seeds = [r.integer(s, join("seeds", i), minimum=0) for i, s in enumerate(items)]
    if len(set(seeds)) != len(seeds):
        r.fail("seeds", "lists a seed twice")
    return seeds


def parse_sweep(r: SpecReader, max_runs: int | None = None) -> SweepSpec:
    """Validate a parsed sweep document: its keys and values, the size of the sweep (at most ``max_runs`` runs,
    default :data:`bipedsim.limits.SWEEP_RUNS`), and every world, robot and option value its runs use, before
    any run starts."""
    d = dict(r.mapping(r.data, "", TOP_KEYS))
    name = r.string(d["name"], "name") if "name" in d else r.path.stem
    worlds = _worlds(r, d)
    seeds = _seeds(r, d, max_runs)
    base = RunOptions()
    if "config" in d:
        try:
            base = load_options(r.resolve_path(d["config"], "config"))
        except InputError as exc:
            r.fail("config", str(exc))
    fixed: dict[str, tuple[Any, str]] = {}
    if "base_options" in d:
        _flatten(r, d["base_options"], "base_options", "", fixed)
    for dotted, (value, key) in fixed.items():
        _check(r, base, {dotted: value}, key)
    base = _check(r, base, {k: v for k, (v, _) in fixed.items()}, "base_options")
    config_overrides = _diff(RunOptions().to_dict(), base.to_dict(), "")

    if "options" in d and "runs" in d:
        r.fail("runs", "give either options (a cartesian product) or runs (an explicit list), not both")
    # Each setting combination: (overrides, key path of each value) to validate with line numbers.
    combos: list[tuple[dict[str, Any], dict[str, str], str | None, int | None]] = []
    order: list[str] = []
    if "runs" in d:
        items = r.sequence(d["runs"], "runs")
        if not items:
            r.fail("runs", "must list at least one run")
        for i, item in enumerate(items):
            key = join("runs", i)
            m = r.mapping(item, key, RUN_KEYS)
            world = _world(r, m["world"], join(key, "world"))[0] if "world" in m else None
            seed = r.integer(m["seed"], join(key, "seed"), minimum=0) if "seed" in m else None
            flat: dict[str, tuple[Any, str]] = {}
            if "options" in m:
                _flatten(r, m["options"], join(key, "options"), "", flat)
            order += [k for k in flat if k not in order]
            combos.append(({k: v for k, (v, _) in flat.items()}, {k: p for k, (_, p) in flat.items()}, world,
                           seed))
    else:
        lists: dict[str, tuple[Any, str]] = {}
        if "options" in d:
            _flatten(r, d["options"], "options", "", lists)
        values: list[list[tuple[Any, str]]] = []
        for dotted, (value, key) in lists.items():
            vs = value if isinstance(value, list) else [value]
            if not vs:
                r.fail(key, "must list at least one value")
            values.append([(v, join(key, j) if isinstance(value, list) else key) for j, v in enumerate(vs)])
            order.append(dotted)
        n_runs = float(len(worlds)) * len(seeds) * math.prod(float(len(v)) for v in values)
        too_many = _cap_message(n_runs, max_runs)
        if too_many is not None:
            r.fail("options" if values else "seeds", too_many)
        for combo in itertools.product(*values):
            combos.append(({k: v for k, (v, _) in zip(order, combo, strict=True)},
                           {k: p for k, (_, p) in zip(order, combo, strict=True)}, None, None))

    world_paths = dict(worlds)
    runs: list[RunSpec] = []
    canon_rows: list[dict[str, Any]] = []
    checked: set[str] = set()
    for overrides, keys, world, seed in combos:
        for dotted, value in overrides.items():
            if keys[dotted] not in checked:
                _check(r, base, {dotted: value}, keys[dotted])
                checked.add(keys[dotted])
        opts = _check(r, base, overrides, next(iter(keys.values()), "options"))
        canon = {k: _canonical(opts, k) for k in overrides}
        canon_rows.append(canon)
        full = {**config_overrides, **canon}
        for w in [world] if world is not None else [w for w, _ in worlds]:
            path = world_paths.get(w) or _world(r, w, "runs")[1]
            for s in [seed] if seed is not None else seeds:
                runs.append(RunSpec(run_id(w, s, full), w, path, s, tuple(sorted(full.items())), ()))
    too_many = _cap_message(len(runs), max_runs)
    if too_many is not None:
        r.fail("runs", too_many)
    _check_inputs(r, runs, base)
    varied = tuple(k for k in order if len({json.dumps(c.get(k), default=str) for c in canon_rows}) > 1)
    final = []
    seen: set[str] = set()
    for spec in runs:
        if spec.run_id in seen:
            continue
        seen.add(spec.run_id)
        ov = dict(spec.overrides)
        final.append(RunSpec(spec.run_id, spec.world, spec.world_path, spec.seed, spec.overrides,
                             tuple((k, ov.get(k, _canonical(base, k))) for k in varied)))
    return SweepSpec(name, str(r.path), varied, tuple(final))


def _check_inputs(r: SpecReader, runs: list[RunSpec], base: RunOptions) -> None:
    """Load every world and robot the runs use, and check each run's height map window against its cell size,
    so that a bad file stops the sweep before its first run (the error names that file and line)."""
    from bipedsim.execution.options import check_map_window
    from bipedsim.robot.spec import load_robot
    from bipedsim.world import load_world

    worlds: dict[str, Any] = {}
    robots: set[str] = set()
    cells: set[tuple[str, float, float | None]] = set()
    for spec in runs:
        if spec.world_path not in worlds:
            worlds[spec.world_path] = load_world(spec.world_path)
        opts = base.with_overrides(dict(spec.overrides))
        if opts.robot not in robots:
            load_robot(opts.robot)
            robots.add(opts.robot)
        if (spec.world_path, opts.map_cell_size_m, opts.footsteps.window_m) not in cells:
            try:
                check_map_window(opts, worlds[spec.world_path].size_xy, f"height map of {spec.world}")
            except InputError as exc:
                r.fail("", str(exc))
            cells.add((spec.world_path, opts.map_cell_size_m, opts.footsteps.window_m))


def _diff(default: dict[str, Any], actual: dict[str, Any], prefix: str) -> dict[str, Any]:
    """Dotted keys whose value in ``actual`` differs from ``default``."""
    out: dict[str, Any] = {}
    for k, v in actual.items():
        dotted = f"{prefix}.{k}" if prefix else k
        if isinstance(v, dict) and isinstance(default.get(k), dict):
            out.update(_diff(default[k], v, dotted))
        elif default.get(k) != v and dotted != "seed":
            out[dotted] = v
    return out


def load_sweep(path: str | Path, max_runs: int | None = None) -> SweepSpec:
    """Load and validate a sweep file (see :func:`parse_sweep`).

    Raises:
        SweepSpecError: the file is missing, any value is invalid or the sweep is larger than ``max_runs``
            (file, key and line in the message).
        WorldSpecError, RobotSpecError: a world or robot file the sweep names is invalid (that file's line).
    """
    return parse_sweep(SpecReader.from_file(path, SweepSpecError), max_runs)
