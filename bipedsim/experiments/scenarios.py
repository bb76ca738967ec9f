"""Running a MovingAI benchmark scenario file: one headless run per selected scenario, recorded as each finishes.

The runs go to an engine of :mod:`bipedsim.experiments.sweep_engines` (local worker processes: PyBullet never
releases the GIL). Outputs in the folder ``DIR``:

- ``results.csv``: one row per finished scenario (see :mod:`bipedsim.experiments.scenario_results`), rewritten
  atomically after each, in scenario order.
- ``summary.json``: success rate, median ratio to the benchmark's optimal length and median costs.

Running the same selection into the same folder again keeps every row recorded ``done`` and runs the rest
(errors included), so an interrupted runner loses nothing it finished.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from bipedsim.errors import MapError, OptionsError
from bipedsim.execution.options import RunOptions
from bipedsim.experiments import scenario_results
from bipedsim.experiments.sweep import Engine
from bipedsim.experiments.sweep_engines import LocalEngine
from bipedsim.experiments.sweep_spec import RunSpec, run_id
from bipedsim.maps.movingai import Scenario, check_scenarios, read_movingai_map, read_scenarios
from bipedsim.maps.scenario_world import ScenarioMap

log = logging.getLogger(__name__)

#: Called after every finished scenario with its row, scenarios finished so far (kept ones included), total.
RowObserver = Callable[[dict[str, str], int, int], None]

_MAPS: dict[tuple[str, float], ScenarioMap] = {}


@dataclass(frozen=True)
class ScenarioRun(RunSpec):
    """One scenario as a run: a :class:`RunSpec` (id, seed, option overrides) with its map and cells.

    Attributes:
        scenario: the scenario as read from the ``.scen`` file.
        map_path: the MovingAI ``.map`` file.
        cell_size_m: metres per map cell.
    """

    scenario: Scenario
    map_path: str
    cell_size_m: float

    @property
    def optimal_m(self) -> float:
        """The benchmark's optimal length in metres (cells x cell size)."""
        return self.scenario.optimal_length * self.cell_size_m

    def info(self) -> dict[str, Any]:
        """The scenario's own columns of its table row."""
        s = self.scenario
        return {"run_id": self.run_id, "line": s.line, "bucket": s.bucket, "start_cell": s.start_cell,
                "goal_cell": s.goal_cell, "optimal_m": round(self.optimal_m, 6)}


def _flat(d: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in d.items():
        key = f"{prefix}.{k}" if prefix else k
        out.update(_flat(v, key) if isinstance(v, dict) else {key: v})
    return out


def option_overrides(options: RunOptions) -> dict[str, Any]:
    """The dotted-key settings of ``options`` that differ from the defaults (the seed left out)."""
    default = _flat(RunOptions().to_dict())
    return {k: v for k, v in sorted(_flat(options.to_dict()).items()) if k != "seed" and default.get(k) != v}


def select_scenarios(scen_path: str | Path, map_path: str | Path, cell_size_m: float = 1.0,
                     limit: int | None = None, min_optimal_m: float = 0.0,
                     options: RunOptions | None = None) -> tuple[ScenarioRun, ...]:
    """The runs for a scenario file on its map: in file order, optimal length at least ``min_optimal_m``.

    Args:
        scen_path: a ``version 1`` ``.scen`` file.
        map_path: the MovingAI ``.map`` file its lines name.
        cell_size_m: metres per cell.
        limit: at most this many (the first ones).
        min_optimal_m: least optimal length, in metres (cells x ``cell_size_m``).
        options: run options of every scenario (default: the defaults).

    Raises:
        MapError: a bad map or scenario file, a scenario naming another map, of another size or with a
            blocked start or goal cell (file and line named).
        OptionsError: a bad cell size or limit, or no scenario left.
    """
    if not cell_size_m > 0:
        raise OptionsError(f"--cell-size must be positive, got {cell_size_m:g}")
    if limit is not None and limit < 1:
        raise OptionsError(f"--limit must be at least 1, got {limit}")
    map_file = Path(map_path)
    if map_file.suffix.lower() != ".map":
        raise OptionsError(f"--map {map_file}: expected a MovingAI .map file")
    amap = read_movingai_map(map_file)
    scenarios = read_scenarios(scen_path)
    for s in scenarios:
        if Path(s.map_name.replace("\\", "/")).name != map_file.name:
            raise MapError(str(scen_path), "", f"scenario is for map {s.map_name!r}, not {map_file.name}", s.line)
    check_scenarios(scenarios, amap, scen_path)
    picked = [s for s in scenarios if s.optimal_length * cell_size_m >= min_optimal_m - 1e-9]
    picked = picked[:limit] if limit is not None else picked
    if not picked:
        raise OptionsError(f"{scen_path}: no scenario with an optimal length of at least {min_optimal_m:g} m "
                           f"(of {len(scenarios)})")
    opts = options or RunOptions()
    overrides = option_overrides(opts)
    runs = []
    for s in picked:
        key = f"{map_file.name}:{s.line}:{s.start_cell}:{s.goal_cell}:{cell_size_m:g}"
        runs.append(ScenarioRun(run_id(key, opts.seed, overrides), f"{map_file.stem}:{s.line}", str(map_file),
                                opts.seed, tuple(overrides.items()), (), s, str(map_file), float(cell_size_m)))
    return tuple(runs)


def execute_scenario(spec: RunSpec) -> dict[str, Any]:
    """Run one scenario headless and return its report dict, without the per-cycle records.

    The map's walls are built once per process and map.
    """
    from bipedsim.execution.executive import run

    if not isinstance(spec, ScenarioRun):
        raise TypeError(f"expected a ScenarioRun, got {type(spec).__name__}")
    key = (spec.map_path, spec.cell_size_m)
    smap = _MAPS.get(key)
    if smap is None:
        smap = _MAPS[key] = ScenarioMap(read_movingai_map(spec.map_path), spec.cell_size_m)
    report = run(smap.world(spec.scenario), spec.options()).to_dict()
    for bulky in ("cycles", "footholds"):
        report.pop(bulky, None)
    return report


@dataclass(frozen=True)
class ScenarioResult:
    """What a scenario runner did.

    Attributes:
        summary: the contents of ``summary.json``.
        kept: scenarios already done in the folder, not run again.
        ran: scenarios run now.
        wall_time_s: wall-clock time [s].
        out_dir: the output folder.
    """

    summary: dict[str, Any]
    kept: int
    ran: int
    wall_time_s: float
    out_dir: Path


def run_scenarios(runs: tuple[ScenarioRun, ...], out_dir: str | Path, engine: Engine | None = None,
                  info: dict[str, Any] | None = None, observer: RowObserver | None = None) -> ScenarioResult:
    """Run every scenario of ``runs`` not yet done in ``out_dir`` and record it as it finishes.

    An interrupt (``KeyboardInterrupt``) stops the engine; the rows finished so far and their summary are on
    disk before it propagates.

    Raises:
        OptionsError: ``out_dir`` cannot be created.
    """
    t0 = time.monotonic()
    directory = Path(out_dir)
    try:
        directory.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OptionsError(f"--out {directory}: cannot create folder ({exc.strerror})") from None
    table, summary_path = directory / "results.csv", directory / "summary.json"
    ids = {r.run_id for r in runs}
    rows = {row["run_id"]: row for row in scenario_results.read_rows(table)
            if row["run_id"] in ids and row["status"] == "done"}
    kept = len(rows)
    if kept:
        log.info("%d of %d scenarios already done in %s", kept, len(runs), directory)
    head = dict(info or {})

    def save() -> dict[str, Any]:
        ordered = [rows[r.run_id] for r in runs if r.run_id in rows]
        scenario_results.write_rows(table, ordered)
        s = scenario_results.summary(ordered, len(runs), head)
        scenario_results.write_summary(summary_path, s)
        return s

    summary = save()
    todo: list[RunSpec] = [r for r in runs if r.run_id not in rows]
    by_id = {r.run_id: r for r in runs}
    ran = 0
    eng: Engine = engine or LocalEngine(1, runner=execute_scenario)
    try:
        for spec, report, error in eng.map(todo):
            run_spec = by_id[spec.run_id]
            if error is not None:
                log.warning("scenario on line %d failed: %s", run_spec.scenario.line, error)
            rows[spec.run_id] = scenario_results.result_row(run_spec.info(), report, error)
            ran += 1
            summary = save()
            if observer is not None:
                observer(rows[spec.run_id], len(rows), len(runs))
    finally:
        summary = save()
    return ScenarioResult(summary, kept, ran, time.monotonic() - t0, directory)
