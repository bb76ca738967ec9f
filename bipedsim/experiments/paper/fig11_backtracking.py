"""Paper Fig. 11: ``double_blocked``, backtracking after two blocked halls: how often and how far."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

from bipedsim.experiments import path_metrics as pm
from bipedsim.experiments.paper.blockage import add_blockage_runs, blind_run, blocked_figure, known_run
from bipedsim.experiments.paper.runs import PaperRuns, Reports
from bipedsim.experiments.paper.stats import against
from bipedsim.experiments.paper.tables import (
    Section,
    edges_text,
    length_if_reached,
    outcomes,
    per_seed,
    spread_text,
    table,
)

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
    blocked_figure(out, "fig11_double_blocked", world, blind[0], known[0],
                   "double_blocked: backtracking after two blocked halls (paper Fig. 11); X = replan; first seed")
    backs = [pm.backtracked_m(r) if r is not None else [] for r in blind]
    n_back = [float(sum(1 for b in bk if b > BACKTRACK_M)) if r is not None else None
              for bk, r in zip(backs, blind, strict=True)]
    walked_back = [float(sum(bk)) if r is not None else None for bk, r in zip(backs, blind, strict=True)]
    lb, lk = per_seed(blind, length_if_reached), per_seed(known, length_if_reached)
    extra = [None if a is None or b is None else a - b for a, b in zip(lb, lk, strict=True)]
    rows: list[list[Any]] = [
        [label, outcomes(rs), spread_text(per_seed(rs, lambda r: float(r["steps"])), 0),
         spread_text(per_seed(rs, length_if_reached)), spread_text(per_seed(rs, lambda r: float(r["replans"])), 0),
         ", ".join(sorted({edges_text(r["blocked_edges"]) for r in rs if r is not None}))]
        for label, rs in (("blockages unknown", blind), ("knew the blockages", known))]
    lines = [f"Paper: {PAPER_CLAIM}. `double_blocked`, {len(runs.seeds)} seeds: the middle and north halls are "
             "closed by crates. A backtrack is a replan after which the robot walks back more than 1 m along the "
             "path it came (within 1 m of it).", ""]
    lines += table(["run", "outcome", "steps", "walked [m]", "replans", "blocked edges (every seed)"], rows)
    lines += [f"Backtracks per run: {spread_text(n_back, 0)} (paper: 2); distance walked back per run "
              f"{spread_text(walked_back, 1)} m; extra distance vs knowing both blockages {spread_text(extra, 1)} m.",
              "", "![Fig. 11](fig11_double_blocked.png)", ""]
    failed = [(s, r) for s, r in zip(runs.seeds, blind, strict=True) if r is None or not r["reached_goal"]]
    if failed:
        lines += ["Runs that did not arrive: " + "; ".join(
            f"seed {s}: " + ("error" if r is None else f"`{r['failure']}` after {r['replans']} replans (blocked: "
                             f"{edges_text(r['blocked_edges'])})") for s, r in failed) + ".", ""]
    ok = sum(1 for r, n in zip(blind, n_back, strict=True) if r is not None and r["reached_goal"] and n == 2)
    verdict = (f"same behaviour in {ok} of {len(blind)}" if ok == len(blind)
               else f"differs in {len(blind) - ok} of {len(blind)}: backtracks {spread_text(n_back, 0)}"
               if not failed else f"worse: {len(failed)} of {len(blind)} runs did not arrive")
    head = ["Fig. 11 double blocked", "backtracks twice, goal reached",
            f"{outcomes(blind)}, backtracks {spread_text(n_back, 0)}, walked back {spread_text(walked_back, 1)} m",
            verdict]
    cmp = against("Fig. 11: backtracks per run vs the paper's 2", "backtracks", n_back, 2.0, 0.5)
    if cmp.verdict in ("better", "worse"):  # neither more nor fewer backtracks is better: unlike the paper
        cmp = dataclasses.replace(cmp, verdict="differs")
    data = {"backtracks": n_back, "walked_back_m": walked_back, "extra_m": extra}
    return Section("6. Backtracking (Fig. 11)", lines, head, [cmp], data)
