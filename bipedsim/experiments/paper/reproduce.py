"""The whole reproduction: every experiment's runs in one sweep, then each section and figure, then the README."""

from __future__ import annotations

import datetime
import logging
import multiprocessing as mp
import os
import platform
import resource
import time
from concurrent.futures import ProcessPoolExecutor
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
from bipedsim.experiments.paper.truth import FullKnowledge, search_yardsticks
from bipedsim.world import World

log = logging.getLogger(__name__)


def processor_s(who: int) -> float:
    """User + system processor time of this process (``resource.RUSAGE_SELF``) or of its finished children
    (``RUSAGE_CHILDREN``: the sweep's workers once they have exited) [s]."""
    ru = resource.getrusage(who)
    return ru.ru_utime + ru.ru_stime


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


def yardstick_worlds(runs: PaperRuns, work: Path) -> list[tuple[World, str, Path]]:
    """Every world the write-up divides by an optimal plan: world, geometry label and file (Figs. 1, 4, 7, 8, 9;
    the subgoal and sensing sections reuse those of Figs. 7 and 9)."""
    out: list[tuple[World, str, Path]] = []
    t = fig1_terrain.terrain_world(work, runs.quick)
    out.append((t, t.name, Path(t.source or "")))
    for _, w, _ in fig4_heuristic.examples(work, runs.quick):
        out.append((w, w.name, work / "worlds" / f"{w.name}.yaml"))
    labels = [fig7_office.WORLD, *(fig8_linking.world_label(i) for i in range(len(fig8_linking.sparse_pairs(
        runs.quick)))), fig9_cluttered.WORLD]
    out += [(runs.worlds[label], runs.geometries[label], runs.paths[label]) for label in labels]
    return out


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
    t0, c0, w0 = time.perf_counter(), processor_s(resource.RUSAGE_SELF), processor_s(resource.RUSAGE_CHILDREN)
    load_start = os.getloadavg()[0]
    out.mkdir(parents=True, exist_ok=True)
    runs = plan_runs(quick, work)
    log.info("experiment 1 (Fig. 6) on trap ...")
    s1 = fig6_heuristic.section(out, quick)
    n_runs = len(runs.unique())
    yards = yardstick_worlds(runs, work)
    log.info("%d executed runs on %d worker(s), and %d optimal plans in a process of their own ...", n_runs, jobs,
             len(yards))
    with ProcessPoolExecutor(1, mp_context=mp.get_context("spawn")) as pool:
        searching = pool.submit(search_yardsticks, quick, work / "yardsticks",
                                [(str(path), geometry) for _, geometry, path in yards])
        reps, sweep_s = run_executed(runs, jobs)
        plans, searched = searching.result()
    log.info("full-knowledge plans and write-up ...")
    truth = FullKnowledge(quick, work / "yardsticks")
    for (world, geometry, _), fk in zip(yards, plans, strict=True):
        truth.adopt(world, geometry, fk)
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
                       seeds=runs.seeds, yardsticks_searched=searched + truth.searched,
                       yardsticks_reused=len(yards) - searched + truth.reused,
                       run_cpu_s=processor_times(runs, reps), main_cpu_s=processor_s(resource.RUSAGE_SELF) - c0,
                       workers_cpu_s=processor_s(resource.RUSAGE_CHILDREN) - w0)
    path = write_readme(out, [s0, s1, s1b, s2, s3, s4, s5, s6, s7, s8, s9], info)
    log.info("wrote %s and its figures in %.0f s (estimate on an idle machine: %.0f s)", path, info.total_s,
             info.estimate_s)
    return path
