"""Paper Fig. 10: ``blocked_hallway``, replanning after a blocked hall, the extra distance vs knowing it."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from bipedsim.experiments.paper.blockage import add_blockage_runs, blind_run, blocked_figure, known_run
from bipedsim.experiments.paper.runs import PaperRuns, Reports
from bipedsim.experiments.paper.stats import compare
from bipedsim.experiments.paper.tables import (
    Section,
    edges_text,
    length_if_reached,
    outcomes,
    per_seed,
    planning_ms,
    spread_text,
    table,
)

PAPER_CLAIM = "no progress detected, edge removed, alternate route taken"
WORLD = "blocked_hallway"
#: The hall the crates close.
BLOCKED_HALLS = [1]
#: Walked lengths within this of each other are "the same" [m].
LENGTH_TOLERANCE_M = 1.0


def add_runs(runs: PaperRuns) -> None:
    """The blind run and the one that knew the blockage."""
    add_blockage_runs(runs, WORLD, BLOCKED_HALLS)


def section(out: Path, runs: PaperRuns, reps: Reports) -> Section:
    """Section 5 of the write-up and ``fig10_blocked.png``."""
    world = runs.worlds[WORLD]
    blind, known = reps[blind_run(WORLD)], reps[known_run(WORLD)]
    blocked_figure(out, "fig10_blocked", world, blind[0], known[0],
                   "blocked_hallway: replanning after the blocked hall (paper Fig. 10); X = replan; first seed")
    lb, lk = per_seed(blind, length_if_reached), per_seed(known, length_if_reached)
    extra = [None if a is None or b is None else a - b for a, b in zip(lb, lk, strict=True)]
    block_steps = [float(next((e["step"] for e in r["escalations"] if e["kind"] == "block_edge"), math.nan))
                   for r in blind if r is not None]
    rows: list[list[Any]] = [
        [label, outcomes(rs), spread_text(per_seed(rs, lambda r: float(r["steps"])), 0),
         spread_text(per_seed(rs, length_if_reached)), spread_text(per_seed(rs, lambda r: float(r["replans"])), 0),
         ", ".join(sorted({edges_text(r["blocked_edges"]) for r in rs if r is not None})),
         spread_text(per_seed(rs, planning_ms), 1)]
        for label, rs in (("blockage unknown", blind), ("knew the blockage", known))]
    lines = [f"Paper: {PAPER_CLAIM}. `blocked_hallway`, {len(runs.seeds)} seeds: the short hall is closed by crates "
             "too tall to step over; the route tier does not know. The comparison run's world has a wall where the "
             "crates stand and lacks the graph edges through them.", ""]
    lines += table(["run", "outcome", "steps", "walked [m]", "replans", "blocked edges (every seed)",
                    "planning [ms/cycle]"], rows)
    cmp = compare("Fig. 10: walked, blockage unknown vs known", "walked [m]", lb, lk, LENGTH_TOLERANCE_M)
    ok = sum(1 for r in blind if r is not None and r["reached_goal"] and r["replans"] >= 1)
    lines += [f"Blockage detected (first edge blocked) at step {spread_text(block_steps, 0)}; extra distance walked "
              f"{spread_text(extra, 1)} m; {ok} of {len(blind)} runs replanned and reached the goal.", "",
              "![Fig. 10](fig10_blocked.png)", ""]
    verdict = (f"same behaviour in {ok} of {len(blind)}" if ok == len(blind)
               else f"worse: {len(blind) - ok} of {len(blind)} runs did not replan and arrive")
    head = ["Fig. 10 blocked hallway", "blockage detected, replanned, goal reached",
            f"{outcomes(blind)}, replans {spread_text(per_seed(blind, lambda r: float(r['replans'])), 0)}, "
            f"extra {spread_text(extra, 1)} m vs knowing", verdict]
    data = {"blind_m": lb, "known_m": lk, "extra_m": extra, "replanned_and_reached": ok, "runs": len(blind)}
    return Section("5. Blocked hallway (Fig. 10)", lines, head, [cmp], data)
