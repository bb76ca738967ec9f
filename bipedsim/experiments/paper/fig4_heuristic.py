"""Paper Fig. 4: the reverse planner (the mid tier's cost-to-go grid) as a footstep heuristic, two examples.

1. A goal behind a long, low, thin obstacle: the biped steps over it; a planner for a wheeled robot would send it
   the long way round (an overestimate).
2. A passage one foot fits through, with no alternating footholds in it: a planner for a point would go through
   (an underestimate).

For each, the grid's estimate at the start (the default grid, with body inflation, and the grid without
inflation the optimal searches use) against the true footstep cost-to-go: the cost of the optimal footstep plan
(an admissible search on the ground-truth map) in metres of the cheapest straight step. Writes ``fig4.png``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from bipedsim.experiments import world_variants as wv  # noqa: E402
from bipedsim.experiments.paper.drawing import save  # noqa: E402
from bipedsim.experiments.paper.fig6_heuristic import draw_plan  # noqa: E402
from bipedsim.experiments.paper.stats import against  # noqa: E402
from bipedsim.experiments.paper.tables import Section, table  # noqa: E402
from bipedsim.experiments.paper.truth import FullKnowledge, optimum_m, optimum_text, yardstick_record  # noqa: E402
from bipedsim.planning.costtogo import CostToGoConfig, CostToGoPlanner  # noqa: E402
from bipedsim.planning.footsteps import FootstepPlanner  # noqa: E402
from bipedsim.planning.full_knowledge import full_knowledge_config  # noqa: E402
from bipedsim.world import World  # noqa: E402

PAPER_CLAIM = "overestimates behind a long low thin obstacle; underestimates through a one-foot passage"
#: An estimate within this fraction of the true cost-to-go is "the same".
TOLERANCE = 0.05


def _walls(sx: float, sy: float) -> list[list[list[float]]]:
    return [[[0.0, 0.0], [sx, 0.0]], [[sx, 0.0], [sx, sy]], [[sx, sy], [0.0, sy]], [[0.0, sy], [0.0, 0.0]]]


def low_bar_world() -> dict[str, Any]:
    """Example 1: a 0.06 m wide, 0.08 m high bar across most of a 9 x 7 m room, the goal right behind it."""
    return {"version": 1, "name": "fig4_low_bar", "size": [9.0, 7.0], "wall_height": 2.0, "wall_thickness": 0.2,
            "walls": _walls(9.0, 7.0),
            "obstacles": [{"shape": "box", "center": [4.5, 2.8], "size": [0.06, 5.4, 0.08], "id": "bar"}],
            "graph": {"vertices": {"a": [2.0, 3.0], "b": [7.0, 3.0]}, "edges": [["a", "b"]]},
            "start": {"position": [3.5, 3.0], "yaw": 0.0}, "goal": {"position": [5.5, 3.0]}}


def slot_world(compact: bool = False) -> dict[str, Any]:
    """Example 2: a tall 0.6 m thick wall across a 9 x 7 m room with a 0.3 m slot (one foot wide, not two) on the
    straight line, and a 0.9 m doorway at its north end; ``compact`` (the quick version): a 7 x 4 m room, the
    doorway 0.9 m north of the slot (a short way round, so the optimal plan is quick to find)."""
    if not compact:
        return {"version": 1, "name": "fig4_slot", "size": [9.0, 7.0], "wall_height": 2.0, "wall_thickness": 0.2,
                "walls": _walls(9.0, 7.0),
                "obstacles": [{"shape": "box", "center": [4.5, 1.425], "size": [0.6, 2.85, 1.0], "id": "wall_s"},
                              {"shape": "box", "center": [4.5, 4.575], "size": [0.6, 2.85, 1.0], "id": "wall_n"}],
                "graph": {"vertices": {"a": [2.0, 3.0], "b": [7.0, 3.0]}, "edges": [["a", "b"]]},
                "start": {"position": [3.5, 3.0], "yaw": 0.0}, "goal": {"position": [5.5, 3.0]}}
    return {"version": 1, "name": "fig4_slot", "size": [7.0, 4.0], "wall_height": 2.0, "wall_thickness": 0.2,
            "walls": _walls(7.0, 4.0),
            "obstacles": [{"shape": "box", "center": [3.5, 1.125], "size": [0.6, 2.25, 1.0], "id": "wall_s"},
                          {"shape": "box", "center": [3.5, 2.775], "size": [0.6, 0.45, 1.0], "id": "wall_n"}],
            "graph": {"vertices": {"a": [1.0, 2.4], "b": [6.0, 2.4]}, "edges": [["a", "b"]]},
            "start": {"position": [2.5, 2.4], "yaw": 0.0}, "goal": {"position": [4.5, 2.4]}}


def examples(work: Path, quick: bool) -> list[tuple[str, World, str]]:
    """The two examples: label, world (written under ``work/worlds``) and the paper's error (``over``/``under``)."""
    return [(label, wv.write_world(doc, work / "worlds" / f"{doc['name']}.yaml"), expect)
            for label, doc, expect in (("long low thin bar", low_bar_world(), "over"),
                                       ("one-foot slot", slot_world(quick), "under"))]


def section(out: Path, work: Path, truth: FullKnowledge) -> Section:
    """Section of Fig. 4 and ``fig4.png``."""
    robot = truth.robot
    cost_per_m = FootstepPlanner(robot, full_knowledge_config()).cost_per_m
    rows: list[list[Any]] = []
    verdicts = []
    data: dict[str, Any] = {}
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.8), dpi=100)
    for ax, (label, world, expect) in zip(axes, examples(work, truth.quick), strict=True):
        hm = truth.heightmap(world, world.name)
        fk = truth.yardstick(world, world.name)
        true_m = fk.plan.cost / cost_per_m if optimum_m(fk) is not None else math.nan
        sx, sy = fk.start.midpoint_xy
        goal = world.goal.position_xy
        est = {}
        for name, radius in (("default grid", None), ("no inflation", 0.0)):
            ctg = CostToGoPlanner(robot, CostToGoConfig(body_radius_m=radius)).compute(hm, goal)
            est[name] = ctg.estimate_m(sx, sy)
        straight = math.hypot(goal[0] - sx, goal[1] - sy)
        for name, e in est.items():
            c = against(f"Fig. 4 {label}: {name} estimate / true footstep cost-to-go", "ratio",
                        [e / true_m if math.isfinite(e) and math.isfinite(true_m) else None], 1.0, TOLERANCE)
            verdicts.append(c)
            kind = ("no data: " + optimum_text(fk) if not math.isfinite(true_m) else "overestimate"
                    if e > true_m * (1 + TOLERANCE) else "underestimate" if e < true_m * (1 - TOLERANCE)
                    else f"same within {TOLERANCE:.0%}")
            rows.append([label, name, f"{straight:.2f}", f"{e:.2f}", f"{true_m:.2f}",
                         f"{e - true_m:+.2f}", kind, f"{fk.plan.expansions}", f"{fk.total_s:.2f}"])
            data[f"{label}/{name}"] = {"estimate_m": e, "true_m": true_m, "kind": kind, "paper": expect,
                                       "yardstick": yardstick_record(fk)}
        draw_plan(ax, hm, fk.plan, goal, f"{label}: optimal plan, true cost-to-go {true_m:.2f} m; grid "
                  f"{est['default grid']:.2f} / {est['no inflation']:.2f} m")
        ax.plot([sx], [sy], "o", color="white", mec="black", ms=7)
    fig.suptitle("The cost-to-go grid as a footstep heuristic (paper Fig. 4)", fontsize=10)
    save(fig, out / "fig4.png")
    lines = [f"Paper: {PAPER_CLAIM}. Two small rooms made for this figure; the true cost-to-go is the cost of the "
             "optimal footstep plan (admissible search on the ground-truth map) divided by the cost per metre of "
             "the cheapest straight step; the grid's estimate is read at the start stance's midpoint, with the "
             "default body inflation and without it.", ""]
    lines += table(["example", "grid", "straight line [m]", "grid estimate [m]", "true cost-to-go [m]",
                    "estimate - true [m]", "kind", "optimal plan expansions", "optimal plan time [s]"], rows)
    lines += ["![Fig. 4](fig4.png)", ""]
    kinds = {k.split("/")[0]: v["kind"] for k, v in data.items() if k.endswith("/default grid")}
    matches = [k for k, v in data.items() if k.endswith("/default grid") and v["kind"].startswith(v["paper"])]
    head = ["Fig. 4 heuristic error", "overestimate (low bar), underestimate (slot)",
            "; ".join(f"{k}: {v}" for k, v in kinds.items()),
            "same behaviour" if len(matches) == 2 else f"differs: {2 - len(matches)} of 2 examples unlike the paper"]
    return Section("1b. The cost-to-go grid as a heuristic (Fig. 4)", lines, head, verdicts, data)
