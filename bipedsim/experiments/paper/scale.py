"""Section 5 of the paper, scale: generated straight halls of 10-80 m, step-cycle planning vs one full plan."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from bipedsim.experiments import world_variants as wv  # noqa: E402
from bipedsim.experiments.paper.drawing import save  # noqa: E402
from bipedsim.experiments.paper.runs import BUDGET_EXPANSIONS, PaperRuns, Reports  # noqa: E402
from bipedsim.experiments.paper.stats import against, spread  # noqa: E402
from bipedsim.experiments.paper.tables import (  # noqa: E402
    Section,
    fmt,
    length_if_reached,
    outcomes,
    per_seed,
    planning_ms,
    spread_text,
    table,
)
from bipedsim.experiments.paper.truth import FullKnowledge  # noqa: E402

PAPER_CLAIM = "much larger distances with only step-cycle planning times; full plans take minutes"
HALL_LENGTHS_M = [10.0, 20.0, 40.0, 80.0]
#: The first steps of every hall cross the same terrain, so their timings compare map sizes alone.
FIRST_STEPS = 40
#: Per-cycle planning time ratios within this of 1 are "no growth".
GROWTH_TOLERANCE = 0.25


def hall_lengths(quick: bool) -> list[float]:
    """The traverse lengths of the experiment [m]: the first two in the quick version."""
    return HALL_LENGTHS_M[:2] if quick else HALL_LENGTHS_M


def _hall(length_m: float) -> str:
    return f"hall_{length_m:g}m"


def _run(length_m: float) -> str:
    return f"scale/{length_m:g}"


def _first_run(length_m: float) -> str:
    return f"scale/{length_m:g}/first"


def add_runs(runs: PaperRuns) -> None:
    """One generated hall per length; the whole traverse, and its first :data:`FIRST_STEPS` steps."""
    for length in hall_lengths(runs.quick):
        hall = wv.long_hall(length)
        runs.run(_run(length), runs.world(hall["name"], hall))
        runs.run(_first_run(length), hall["name"], {"max_steps": FIRST_STEPS})


def section(out: Path, runs: PaperRuns, reps: Reports, truth: FullKnowledge) -> Section:
    """Section 8 of the write-up and ``fig_scale.png``."""
    rows: list[list[Any]] = []
    xs: list[float] = []
    cyc: list[list[float | None]] = []
    first: list[list[float | None]] = []
    fkt: list[float] = []
    wall: list[list[float | None]] = []
    for length in hall_lengths(runs.quick):
        world = runs.worlds[_hall(length)]
        fk = truth.plan(world, _hall(length))
        rs, r0 = reps[_run(length)], reps[_first_run(length)]
        c, f0, w = per_seed(rs, planning_ms), per_seed(r0, planning_ms), per_seed(rs, lambda r: r["wall_time_s"])
        rows.append([f"{length:g}", outcomes(rs), spread_text(per_seed(rs, length_if_reached)),
                     spread_text(c, 1), spread_text(f0, 1), spread_text(w, 1), fk.plan.status.value,
                     fk.plan.expansions, f"{fk.total_s:.2f}"])
        xs.append(length)
        cyc.append(c)
        first.append(f0)
        wall.append(w)
        fkt.append(fk.total_s)
    lines = [f"Paper: {PAPER_CLAIM}. Generated straight halls ({wv.HALL_WIDTH_M:g} m wide, a door every "
             f"{wv.HALL_BAY_M:g} m, a low box and a pillar per bay), {len(runs.seeds)} seeds. Executed runs plan each "
             f"cycle on the sensed map ({BUDGET_EXPANSIONS} expansions at most); the full-knowledge planner (weight "
             "1, cost-to-go heuristic on the ground-truth map, its time included; a timing, not a yardstick) plans "
             "the whole traverse at once.", ""]
    lines += table(["traverse [m]", "executed", "walked [m]", "planning median [ms/cycle]",
                    f"first {FIRST_STEPS} steps: planning median [ms/cycle]", "run wall time [s]",
                    "full knowledge", "expansions", "full-knowledge time [s]"], rows)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for series, style, label in ((cyc, "o-", "executed: planning per cycle (median over seeds)"),
                                 (first, "o--", f"executed: planning per cycle, first {FIRST_STEPS} steps"),
                                 (wall, "s-", "executed: whole run (wall clock)")):
        med = [spread(v).median / (1e3 if series is not wall else 1.0) for v in series]
        ax.plot(xs, med, style, label=label)
    ax.plot(xs, fkt, "^-", label="full knowledge: one plan")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xticks(xs, [f"{x:g}" for x in xs])
    ax.set_xlabel("traverse length [m]")
    ax.set_ylabel("time [s]")
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.set_title("Scale: step-cycle planning vs planning the whole traverse", fontsize=10)
    save(fig, out / "fig_scale.png", dpi=100)
    growth = [None if a is None or b is None or not a else b / a for a, b in zip(first[0], first[-1], strict=True)]
    cmp = against(f"Scale: per-cycle planning, first {FIRST_STEPS} steps, {xs[-1]:g} m / {xs[0]:g} m hall",
                  "time ratio", growth, 1.0, GROWTH_TOLERANCE)
    fk_growth = fkt[-1] / fkt[0] if fkt[0] else math.nan
    lines += [f"From {xs[0]:g} m to {xs[-1]:g} m the per-cycle planning time over the first {FIRST_STEPS} steps (the "
              f"same terrain in every hall, so only the map size differs) changes {spread_text(growth)}x per seed; "
              f"the full-knowledge planning time changes {fmt(fk_growth)}x ({fkt[0]:.2f} s -> {fkt[-1]:.2f} s).", "",
              "![scale](fig_scale.png)", ""]
    note = f"per-cycle time {cmp.verdict} of 1x; full plan {fkt[-1]:.1f} s" + (" (not minutes)" if fkt[-1] < 60
                                                                           else "")
    head = ["Scale (section 5)", "step-cycle times at any distance; full plans take minutes",
            f"{spread_text(first[0], 1)} -> {spread_text(first[-1], 1)} ms/cycle on the same first steps; full plan "
            f"{fkt[0]:.2f} -> {fkt[-1]:.2f} s", note]
    data = {"lengths_m": xs, "first_steps_ms": first, "planning_ms": cyc, "full_knowledge_s": fkt, "growth": growth}
    return Section("8. Scale", lines, head, [cmp], data)
