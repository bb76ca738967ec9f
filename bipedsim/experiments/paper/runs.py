"""The executed runs of the paper's experiments: the worlds made for them, their run specs, one sweep over all.

Every experiment module adds its worlds and runs to one :class:`PaperRuns`; :func:`run_executed` then runs them
all through the sweep engine on local workers, with the deterministic expansion budget, so that their paths do
not depend on the machine (their timings do). The sweep records go under the work folder and are reused by a
later call (a resumed reproduction).
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from bipedsim.experiments import world_variants as wv
from bipedsim.experiments.sweep import load_records, run_sweep
from bipedsim.experiments.sweep_engines import LocalEngine
from bipedsim.experiments.sweep_spec import RunSpec, SweepSpec, run_id
from bipedsim.resources import resolve_world
from bipedsim.world import World, load_world

log = logging.getLogger(__name__)

#: Seed of every run.
SEED = 1
#: Footstep expansions per cycle (deterministic planning; about 50 ms of search at 200k expansions/s).
BUDGET_EXPANSIONS = 10_000
#: Steps per run in ``quick`` mode.
QUICK_MAX_STEPS = 4

#: A run's report in its JSON form (``RunReport.to_dict()``).
Report = dict[str, Any]
#: Run key -> its report, None where the run failed with an error.
Reports = dict[str, Report | None]


@dataclass
class PaperRuns:
    """The worlds (label -> world and file) and the executed runs (key -> spec) of a reproduction.

    Attributes:
        quick: the small version (every run capped at :data:`QUICK_MAX_STEPS` steps).
        work: folder of the generated worlds (``worlds/``) and the sweep records (``sweep/``).
        worlds: world label -> the loaded world.
        paths: world label -> its file.
        runs: run key -> its spec; several keys may share one spec (one run).
    """

    quick: bool
    work: Path
    worlds: dict[str, World] = field(default_factory=dict)
    paths: dict[str, Path] = field(default_factory=dict)
    runs: dict[str, RunSpec] = field(default_factory=dict)

    def world(self, label: str, doc: dict[str, Any]) -> str:
        """Write the world document ``doc`` as ``work/worlds/<label>.yaml``, load it, and return ``label``."""
        path = self.work / "worlds" / f"{label}.yaml"
        self.worlds[label] = wv.write_world(doc, path)
        self.paths[label] = path
        return label

    def bundled(self, name: str) -> str:
        """Use the bundled world ``name`` as is; returns ``name`` as its label."""
        self.worlds[name] = load_world(name)
        self.paths[name] = Path(resolve_world(name))
        return name

    def run(self, key: str, world: str, overrides: dict[str, Any] | None = None) -> None:
        """Add the run ``key``: world label ``world`` with option ``overrides`` (dotted keys), seed :data:`SEED`."""
        full: dict[str, Any] = {"footsteps.budget_expansions": BUDGET_EXPANSIONS, **(overrides or {})}
        if self.quick:
            full["max_steps"] = QUICK_MAX_STEPS
        full = dict(sorted(full.items()))
        self.runs[key] = RunSpec(run_id(world, SEED, full), world, str(self.paths[world]), SEED,
                                 tuple(full.items()), ())

    def alias(self, key: str, existing: str) -> None:
        """Make ``key`` name the same run as ``existing``."""
        self.runs[key] = self.runs[existing]

    def unique(self) -> tuple[RunSpec, ...]:
        """The distinct runs, in the order they were first added."""
        specs: dict[str, RunSpec] = {}
        for spec in self.runs.values():
            specs.setdefault(spec.run_id, spec)
        return tuple(specs.values())


def run_executed(runs: PaperRuns, jobs: int) -> tuple[Reports, float]:
    """Run every distinct run through the sweep engine on ``jobs`` local workers.

    Returns:
        Run key -> report (None where the run ended in an error), and the sweep's wall time [s].
    """
    sweep = SweepSpec("paper", "", (), runs.unique())
    t0 = time.perf_counter()

    def progress(rec: dict[str, Any], done: int, total: int) -> None:
        rep = rec.get("report") or {}
        log.info("  [%d/%d] %s: %s, reached %s, %s steps, %s s", done, total, rec["world"], rec["status"],
                 rep.get("reached_goal"), rep.get("steps"), rep.get("wall_time_s"))

    result = run_sweep(sweep, runs.work / "sweep", LocalEngine(jobs), observer=progress)
    wall_s = time.perf_counter() - t0
    log.info("executed runs: %d done, %d errors, %d reused, %.0f s", result.done, result.errors, result.skipped,
             wall_s)
    records = load_records(runs.work / "sweep", sweep)
    out: Reports = {}
    for key, spec in runs.runs.items():
        rec = records.get(spec.run_id)
        out[key] = rec["report"] if rec is not None and rec["status"] == "done" else None
    return out, wall_s
