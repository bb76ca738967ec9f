"""The executed runs of the paper's experiments: the worlds made for them, their run specs, one sweep over all.

Every experiment module adds its worlds and runs to one :class:`PaperRuns`; :func:`run_executed` then runs them
all through the sweep engine on local workers, with the deterministic expansion budget, so that their paths do
not depend on the machine (their timings do). The sweep records go under the work folder and are reused by a
later call (a resumed reproduction).

Seeds: every run is repeated over :func:`seeds` (10, or 3 in the quick version). A seed changes two things:
the start yaw, jittered uniformly within :data:`YAW_JITTER_RAD` (each seed has its own copy of the world file),
and the sensor's Gaussian range noise (:data:`NOISE_STD_M`, drawn from the run's seeded generator). The
footstep planner breaks ties by its heap order, which is deterministic: it adds no randomness of its own.
"""

from __future__ import annotations

import copy
import logging
import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from bipedsim.experiments import world_variants as wv
from bipedsim.experiments.sweep import load_records, run_sweep
from bipedsim.experiments.sweep_engines import LocalEngine, execute_run
from bipedsim.experiments.sweep_spec import RunSpec, SweepSpec, run_id
from bipedsim.resources import resolve_world
from bipedsim.world import World, load_world

log = logging.getLogger(__name__)

#: Seeds of the full reproduction and of the quick version.
SEEDS = tuple(range(1, 11))
QUICK_SEEDS = (1, 2, 3)
#: Half-width of the uniform start-yaw jitter of a seed [rad] (3 degrees).
YAW_JITTER_RAD = math.radians(3.0)
#: Standard deviation of the sensor's range noise in every run unless an experiment sets it [m].
NOISE_STD_M = 0.005
#: Footstep expansions per cycle (deterministic planning; about 50 ms of search at 200k expansions/s).
BUDGET_EXPANSIONS = 10_000
#: Steps per run in ``quick`` mode: runs of the full setups stop after a few steps; the short (cropped) setups of
#: the quick version walk to their goal, within a cap.
QUICK_MAX_STEPS = 4
QUICK_SETUP_MAX_STEPS = 60

#: A run's report in its JSON form (``RunReport.to_dict()``).
Report = dict[str, Any]
#: Run key -> its report per seed (in :attr:`PaperRuns.seeds` order), None where a run failed with an error.
Reports = dict[str, list[Report | None]]


def seeds(quick: bool) -> tuple[int, ...]:
    """The seeds of every run: :data:`SEEDS`, or :data:`QUICK_SEEDS` in the quick version."""
    return QUICK_SEEDS if quick else SEEDS


def yaw_jitter_rad(seed: int) -> float:
    """The start-yaw offset of ``seed`` [rad], uniform within :data:`YAW_JITTER_RAD` (0 for seed 0)."""
    if seed == 0:
        return 0.0
    return float(np.random.default_rng([seed, 21]).uniform(-YAW_JITTER_RAD, YAW_JITTER_RAD))


def with_yaw_jitter(doc: dict[str, Any], name: str, seed: int) -> dict[str, Any]:
    """A copy of the world document ``doc`` named ``name`` whose start yaw is offset by :func:`yaw_jitter_rad`."""
    out = copy.deepcopy(doc)
    out["name"] = name
    start = dict(out.get("start") or {})
    start["yaw"] = round(float(start.get("yaw", 0.0)) + yaw_jitter_rad(seed), 5)
    out["start"] = start
    return out


@dataclass
class PaperRuns:
    """The worlds (label -> world and file) and the executed runs (key -> spec) of a reproduction.

    Attributes:
        quick: the small version (:data:`QUICK_SEEDS`; short setups, every run capped, see :meth:`run`).
        work: folder of the generated worlds (``worlds/``) and the sweep records (``sweep/``).
        seeds: the seeds every run is repeated over.
        worlds: world label -> the loaded world (its nominal start yaw: the one the full-knowledge plans use).
        paths: world label -> its file.
        seed_paths: world label -> its file per seed (start yaw jittered), in :attr:`seeds` order.
        geometries: world label -> the label of its building geometry (worlds of one geometry share a
            ground-truth map).
        short: the world labels of short setups (walked to the goal in the quick version too).
        runs: run key -> its spec per seed; several keys may share specs (the same runs).
    """

    quick: bool
    work: Path
    seeds: tuple[int, ...] = ()
    worlds: dict[str, World] = field(default_factory=dict)
    paths: dict[str, Path] = field(default_factory=dict)
    seed_paths: dict[str, list[Path]] = field(default_factory=dict)
    geometries: dict[str, str] = field(default_factory=dict)
    short: set[str] = field(default_factory=set)
    runs: dict[str, tuple[RunSpec, ...]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not self.seeds:
            self.seeds = seeds(self.quick)

    def world(self, label: str, doc: dict[str, Any], geometry: str | None = None, short: bool = False) -> str:
        """Write the world document ``doc`` as ``work/worlds/<label>.yaml`` (and one copy per seed with its start
        yaw jittered, ``<label>@<seed>.yaml``), load it, and return ``label``; ``geometry`` labels its building
        (default: ``label``), ``short`` marks a short setup (see :meth:`run`)."""
        path = self.work / "worlds" / f"{label}.yaml"
        self.geometries[label] = geometry or label
        if short:
            self.short.add(label)
        self.worlds[label] = wv.write_world(doc, path)
        self.paths[label] = path
        self.seed_paths[label] = []
        for seed in self.seeds:
            p = self.work / "worlds" / f"{label}@{seed}.yaml"
            wv.write_world(with_yaw_jitter(doc, str(doc.get("name", label)), seed), p)
            self.seed_paths[label].append(p)
        return label

    def bundled(self, name: str) -> str:
        """Use the bundled world ``name`` (a copy per seed with its start yaw jittered); returns ``name``."""
        self.world(name, wv.world_document(name))
        self.worlds[name] = load_world(name)
        self.paths[name] = Path(resolve_world(name))
        return name

    def run(self, key: str, world: str, overrides: dict[str, Any] | None = None) -> None:
        """Add the run ``key``: world label ``world`` with option ``overrides`` (dotted keys), once per seed; in the
        quick version capped at :data:`QUICK_MAX_STEPS`, or :data:`QUICK_SETUP_MAX_STEPS` on a short setup (one
        that walks to its goal, :attr:`short`)."""
        full: dict[str, Any] = {"footsteps.budget_expansions": BUDGET_EXPANSIONS, "sensor.noise_std_m": NOISE_STD_M,
                                **(overrides or {})}
        if self.quick:
            full["max_steps"] = QUICK_SETUP_MAX_STEPS if world in self.short else QUICK_MAX_STEPS
        full = dict(sorted(full.items()))
        self.runs[key] = tuple(
            RunSpec(run_id(f"{world}@{seed}", seed, full), world, str(path), seed, tuple(full.items()), ())
            for seed, path in zip(self.seeds, self.seed_paths[world], strict=True))

    def alias(self, key: str, existing: str) -> None:
        """Make ``key`` name the same run as ``existing``."""
        self.runs[key] = self.runs[existing]

    def unique(self) -> tuple[RunSpec, ...]:
        """The distinct runs, in the order they were first added."""
        specs: dict[str, RunSpec] = {}
        for per_seed in self.runs.values():
            for spec in per_seed:
                specs.setdefault(spec.run_id, spec)
        return tuple(specs.values())


def execute_timed_run(spec: RunSpec) -> Report:
    """Run one sweep run (:func:`~bipedsim.experiments.sweep_engines.execute_run`) and add the processor time it
    took in its worker, ``cpu_time_s`` [s]: unlike the wall time, it does not grow with the machine's load."""
    t0 = time.process_time()
    report = execute_run(spec)
    report["cpu_time_s"] = time.process_time() - t0
    return report


def run_executed(runs: PaperRuns, jobs: int) -> tuple[Reports, float]:
    """Run every distinct run through the sweep engine on ``jobs`` local workers.

    Returns:
        Run key -> its report per seed (None where a run ended in an error), and the sweep's wall time [s].
    """
    sweep = SweepSpec("paper", "", (), runs.unique())
    t0 = time.perf_counter()

    def progress(rec: dict[str, Any], done: int, total: int) -> None:
        rep = rec.get("report") or {}
        log.info("  [%d/%d] %s: %s, reached %s, %s steps, %s s wall, %.1f s processor", done, total, rec["world"],
                 rec["status"], rep.get("reached_goal"), rep.get("steps"), rep.get("wall_time_s"),
                 rep.get("cpu_time_s", math.nan))

    result = run_sweep(sweep, runs.work / "sweep", LocalEngine(jobs, runner=execute_timed_run), observer=progress)
    wall_s = time.perf_counter() - t0
    log.info("executed runs: %d done, %d errors, %d reused, %.0f s", result.done, result.errors, result.skipped,
             wall_s)
    records = load_records(runs.work / "sweep", sweep)
    out: Reports = {}
    for key, specs in runs.runs.items():
        out[key] = []
        for spec in specs:
            rec = records.get(spec.run_id)
            out[key].append(rec["report"] if rec is not None and rec["status"] == "done" else None)
    return out, wall_s


def processor_times(runs: PaperRuns, reps: Reports) -> dict[str, list[float]]:
    """Experiment -> the processor time of each of its distinct runs that finished [s] (``cpu_time_s`` of the
    report; a run shared by two experiments counts once, under the first that added it). The experiment is the
    first part of the run key (``fig7``, ``scale``, ``blocked_hallway``, ...)."""
    seen: set[str] = set()
    out: dict[str, list[float]] = {}
    for key, specs in runs.runs.items():
        for spec, rep in zip(specs, reps.get(key, []), strict=False):
            if spec.run_id in seen:
                continue
            seen.add(spec.run_id)
            t = None if rep is None else rep.get("cpu_time_s")
            if t is not None:
                out.setdefault(key.split("/")[0], []).append(float(t))
    return out
