"""Paper Fig. 11: ``double_blocked``, backtracking after two blocked halls: how often and how far."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from bipedsim.experiments import path_metrics as pm
from bipedsim.experiments.paper.blockage import add_blockage_runs, blind_run, blocked_figure, known_run
from bipedsim.experiments.paper.runs import PaperRuns, Reports
from bipedsim.experiments.paper.tables import Section, edges_text, fmt, outcome, table

PAPER_CLAIM = "backtracks twice along the path it came"
WORLD = "double_blocked"
#: The halls the crates close.
BLOCKED_HALLS = [1, 2]
#: A replan is a backtrack when the robot then walks back more than this along its path [m].
BACKTRACK_M = 1.0


def add_runs(runs: PaperRuns) -> None:
    """The blind run and the one that knew both blockages."""
    add_blockage_runs(runs, WORLD, BLOCKED_HALLS)


def section(out: Path, runs: PaperRuns, reps: Reports) -> Section:
    """Section 6 of the write-up and ``fig11_double_blocked.png``."""
    world = runs.worlds[WORLD]
    blind, known = reps[blind_run(WORLD)], reps[known_run(WORLD)]
    blocked_figure(out, "fig11_double_blocked", world, blind, known,
                   "double_blocked: backtracking after two blocked halls (paper Fig. 11); X = replan")
    back = pm.backtracked_m(blind) if blind else []
    n_back = sum(1 for b in back if b > BACKTRACK_M)
    extra = blind["path_length_m"] - known["path_length_m"] if blind and known else math.nan
    rows: list[list[Any]] = [
        [label, outcome(r), r["steps"] if r else None, r["path_length_m"] if r else None,
         r["replans"] if r else None, edges_text(r["blocked_edges"]) if r else None]
        for label, r in (("blockages unknown", blind), ("knew the blockages", known))]
    lines = [f"Paper: {PAPER_CLAIM}. `double_blocked`: the middle and north halls are closed by crates. A "
             "backtrack is a replan after which the robot walks back more than 1 m along the path it came (within "
             "1 m of it).", ""]
    lines += table(["run", "outcome", "steps", "walked [m]", "replans", "blocked edges"], rows)
    lines += [f"Backtracks: {n_back} (paper: 2); distance walked back per replan: "
              f"{', '.join(f'{b:.1f} m' for b in back) or '-'}; extra distance vs knowing both blockages "
              f"{fmt(extra)} m.", "", "![Fig. 11](fig11_double_blocked.png)", ""]
    ok = bool(blind and blind["reached_goal"] and n_back >= 2)
    if blind and not blind["reached_goal"]:
        lines += [f"**Worse than the paper:** the run ends `{blind['failure']}` after {blind['replans']} replans "
                  f"(blocked: {edges_text(blind['blocked_edges'])}).", ""]
    head = ["Fig. 11 double blocked", "backtracks twice, goal reached",
            f"{outcome(blind)}, {n_back} backtrack(s), {sum(back):.1f} m walked back",
            "same behaviour" if ok else "worse: see section 6"]
    return Section("6. Backtracking (Fig. 11)", lines, head)
