"""Paper Fig. 10: ``blocked_hallway``, replanning after a blocked hall, the extra distance vs knowing it."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from bipedsim.experiments.paper.blockage import add_blockage_runs, blind_run, blocked_figure, known_run
from bipedsim.experiments.paper.runs import PaperRuns, Reports
from bipedsim.experiments.paper.tables import Section, edges_text, fmt, outcome, planning_ms, ratio, table

PAPER_CLAIM = "no progress detected, edge removed, alternate route taken"
WORLD = "blocked_hallway"
#: The hall the crates close.
BLOCKED_HALLS = [1]


def add_runs(runs: PaperRuns) -> None:
    """The blind run and the one that knew the blockage."""
    add_blockage_runs(runs, WORLD, BLOCKED_HALLS)


def section(out: Path, runs: PaperRuns, reps: Reports) -> Section:
    """Section 5 of the write-up and ``fig10_blocked.png``."""
    world = runs.worlds[WORLD]
    blind, known = reps[blind_run(WORLD)], reps[known_run(WORLD)]
    blocked_figure(out, "fig10_blocked", world, blind, known,
                   "blocked_hallway: replanning after the blocked hall (paper Fig. 10); X = replan")
    extra = blind["path_length_m"] - known["path_length_m"] if blind and known else math.nan
    block_steps = [e["step"] for e in blind["escalations"] if e["kind"] == "block_edge"] if blind else []
    rows: list[list[Any]] = [
        [label, outcome(r), r["steps"] if r else None, r["path_length_m"] if r else None,
         r["replans"] if r else None, edges_text(r["blocked_edges"]) if r else None,
         f"{planning_ms(r):.1f}" if r else None]
        for label, r in (("blockage unknown", blind), ("knew the blockage", known))]
    lines = [f"Paper: {PAPER_CLAIM}. `blocked_hallway`: the short hall is closed by crates too tall to step over; "
             "the route tier does not know. The comparison run's world has a wall where the crates stand and lacks "
             "the graph edges through them.", ""]
    lines += table(["run", "outcome", "steps", "walked [m]", "replans", "blocked edges", "planning [ms/cycle]"],
                   rows)
    lines += [f"Blockage detected (edge blocked) at step {', '.join(map(str, block_steps)) or '-'}; extra distance "
              f"walked {fmt(extra)} m ({fmt(100 * ratio(extra, known['path_length_m'] if known else None), 0)} % "
              "more than the run that knew).", "", "![Fig. 10](fig10_blocked.png)", ""]
    ok = bool(blind and blind["reached_goal"] and blind["replans"] >= 1)
    head = ["Fig. 10 blocked hallway", "blockage detected, replanned, goal reached",
            f"{outcome(blind)}, {blind['replans'] if blind else '-'} replan(s), +{fmt(extra, 1)} m vs knowing",
            "same behaviour" if ok else "worse: see section 5"]
    return Section("5. Blocked hallway (Fig. 10)", lines, head)
