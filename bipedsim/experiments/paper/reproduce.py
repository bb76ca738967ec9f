"""The whole reproduction: every experiment's runs in one sweep, then each section and figure, then the README."""

from __future__ import annotations

import datetime
import logging
import os
import platform
import time
from pathlib import Path

from bipedsim.experiments.paper import (
    fig1_terrain,
    fig4_heuristic,
    fig6_heuristic,
    fig7_office,
    fig8_linking,
    fig9_cluttered,
    fig10_blocked,
    fig11_backtracking,
    scale,
    sensing,
    subgoal_methods,
)
from bipedsim.experiments.paper.readme import MachineInfo, write_readme
from bipedsim.experiments.paper.runs import PaperRuns, processor_times, run_executed, seeds
from bipedsim.experiments.paper.truth import FullKnowledge

log = logging.getLogger(__name__)


def plan_runs(quick: bool, work: Path) -> PaperRuns:
    """The worlds (written under ``work/worlds``) and executed runs of every experiment."""
    runs = PaperRuns(quick, work, seeds(quick))
    fig7_office.add_runs(runs)
    fig8_linking.add_runs(runs)
    fig9_cluttered.add_runs(runs)
    fig10_blocked.add_runs(runs)
    fig11_backtracking.add_runs(runs)
    scale.add_runs(runs)
    sensing.add_runs(runs)
    return runs


def reproduce(out: Path, work: Path, quick: bool = False, jobs: int = 2) -> Path:
    """Reproduce the paper's results and write them up.

    Args:
        out: folder of ``README.md`` and the PNG figures (made if missing).
        work: folder of the generated worlds and the sweep records (records of finished runs are reused).
        quick: a small version (few steps, fewer runs).
        jobs: local worker processes for the executed runs.

    Returns:
        The path of the README.
    """
    t0, c0 = time.perf_counter(), time.process_time()
    load_start = os.getloadavg()[0]
    out.mkdir(parents=True, exist_ok=True)
    runs = plan_runs(quick, work)
    log.info("experiment 1 (Fig. 6) on trap ...")
    s1 = fig6_heuristic.section(out, quick)
    n_runs = len(runs.unique())
    log.info("%d executed runs on %d worker(s) ...", n_runs, jobs)
    reps, sweep_s = run_executed(runs, jobs)
    log.info("full-knowledge plans and write-up ...")
    truth = FullKnowledge(quick, work / "yardsticks")
    s0 = fig1_terrain.section(out, work, truth)
    s1b = fig4_heuristic.section(out, work, truth)
    s2, opt2 = fig7_office.section(out, runs, reps, truth)
    s3, _ = fig8_linking.section(out, runs, reps, truth)
    s4, opt4 = fig9_cluttered.section(out, runs, reps, truth)
    s5 = fig10_blocked.section(out, runs, reps)
    s6 = fig11_backtracking.section(out, runs, reps)
    s7 = subgoal_methods.section(runs, reps, opt2, opt4)
    s8 = scale.section(out, runs, reps, truth)
    s9 = sensing.section(out, runs, reps, {fig7_office.WORLD: opt2, fig9_cluttered.WORLD: opt4})
    info = MachineInfo(quick=quick, platform=platform.platform(), cpus=os.cpu_count(),
                       date=datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M"),
                       python=platform.python_version(), runs=n_runs, jobs=jobs, sweep_s=sweep_s,
                       total_s=time.perf_counter() - t0, load_start=load_start, load_end=os.getloadavg()[0],
                       seeds=runs.seeds, yardsticks_searched=truth.searched, yardsticks_reused=truth.reused,
                       run_cpu_s=processor_times(runs, reps), main_cpu_s=time.process_time() - c0)
    path = write_readme(out, [s0, s1, s1b, s2, s3, s4, s5, s6, s7, s8, s9], info)
    log.info("wrote %s and its figures in %.0f s (estimate on an idle machine: %.0f s)", path, info.total_s,
             info.estimate_s)
    return path
