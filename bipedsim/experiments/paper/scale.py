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
from bipedsim.experiments.paper.tables import Section, fmt, outcome, planning_ms, table  # noqa: E402
from bipedsim.experiments.paper.truth import FullKnowledge  # noqa: E402

PAPER_CLAIM = "much larger distances with only step-cycle planning times; full plans take minutes"
HALL_LENGTHS_M = [10.0, 20.0, 40.0, 80.0]
#: The first steps of every hall cross the same terrain, so their timings compare map sizes alone.
FIRST_STEPS = 40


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
    cyc: list[float] = []
    first: list[float] = []
    fkt: list[float] = []
    wall: list[float] = []
    for length in hall_lengths(runs.quick):
        world = runs.worlds[_hall(length)]
        fk = truth.plan(world, _hall(length))
        r, r0 = reps[_run(length)], reps[_first_run(length)]
        rows.append([f"{length:g}", outcome(r), r["steps"] if r else None, r["path_length_m"] if r else None,
                     r["timing_ms"]["costtogo"]["median"] if r else None,
                     r["timing_ms"]["footstep"]["median"] if r else None,
                     planning_ms(r) if r else None, planning_ms(r0) if r0 else None,
                     r["timing_ms"]["cycle"]["median"] if r else None,
                     r["wall_time_s"] if r else None, fk.plan.status.value, fk.plan.steps, fk.plan.expansions,
                     fk.total_s])
        xs.append(length)
        cyc.append(planning_ms(r) / 1e3 if r else math.nan)
        first.append(planning_ms(r0) / 1e3 if r0 else math.nan)
        wall.append(r["wall_time_s"] if r else math.nan)
        fkt.append(fk.total_s)
    lines = [f"Paper: {PAPER_CLAIM}. Generated straight halls ({wv.HALL_WIDTH_M:g} m wide, a door every "
             f"{wv.HALL_BAY_M:g} m, a low box and a pillar per bay). Executed runs plan each cycle on the sensed map "
             f"({BUDGET_EXPANSIONS} expansions at most); the full-knowledge planner (weight 1, cost-to-go "
             "heuristic on the ground-truth map, its time included) plans the whole traverse at once.", ""]
    lines += table(["traverse [m]", "executed", "steps", "walked [m]", "cost-to-go median [ms]",
                    "footstep median [ms]", "planning median [ms/cycle]",
                    f"first {FIRST_STEPS} steps: planning median [ms/cycle]",
                    "cycle median [ms]", "run wall time [s]", "full knowledge", "steps", "expansions",
                    "full-knowledge time [s]"], rows)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(xs, cyc, "o-", label="executed: planning per cycle (median)")
    ax.plot(xs, first, "o--", label=f"executed: planning per cycle, first {FIRST_STEPS} steps")
    ax.plot(xs, wall, "s-", label="executed: whole run (wall clock)")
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
    growth = cyc[-1] / cyc[0] if len(cyc) > 1 and cyc[0] else math.nan
    growth_first = first[-1] / first[0] if len(first) > 1 and first[0] else math.nan
    fk_growth = fkt[-1] / fkt[0] if len(fkt) > 1 and fkt[0] else math.nan
    lines += [f"From {xs[0]:g} m to {xs[-1]:g} m the per-cycle planning time changes {fmt(growth)}x over the whole "
              f"runs and {fmt(growth_first)}x over the first {FIRST_STEPS} steps (the same terrain in every "
              f"hall, so only the map size differs); the full-knowledge planning time changes {fmt(fk_growth)}x. "
              "Whole-run timings also differ by what else loaded the shared cores while each run went.", "",
              "![scale](fig_scale.png)", ""]
    fk_long = fkt[-1]
    if growth_first > 1.5:
        note = f"worse: per-cycle planning grows {fmt(growth_first, 1)}x with the map on the same terrain"
    elif fk_growth > 4.0 * max(growth, 1.0):
        note = "same trend" + ("" if fk_long >= 60 else " (but our full plans take seconds, not minutes)")
    else:
        note = "differs: the full plan does not grow much faster than per-cycle planning"
    if growth_first > 1.5 or fk_long < 60:
        lines += [f"**Worse than or different from the paper:** {note}." if growth_first > 1.5 else
                  f"**Differs from the paper:** the full-knowledge plan of the {xs[-1]:g} m hall takes "
                  f"{fk_long:.1f} s, not minutes (these halls are easy for the cost-to-go heuristic, and the "
                  "machine is faster).", ""]
    head = ["Scale (section 5)", "step-cycle times at any distance; full plans take minutes",
            f"{fmt(cyc[0] * 1e3, 1)} -> {fmt(cyc[-1] * 1e3, 1)} ms/cycle ({fmt(first[0] * 1e3, 1)} -> "
            f"{fmt(first[-1] * 1e3, 1)} on the same first steps); full plan {fkt[0]:.2f} -> {fk_long:.2f} s", note]
    return Section("8. Scale", lines, head)
