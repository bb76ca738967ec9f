"""Paper Fig. 1: a complete footstep plan over a small but complex terrain (the bundled world ``terrain``)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from bipedsim.experiments import path_metrics as pm  # noqa: E402
from bipedsim.experiments import world_variants as wv  # noqa: E402
from bipedsim.experiments.paper.drawing import save  # noqa: E402
from bipedsim.experiments.paper.fig6_heuristic import draw_plan  # noqa: E402
from bipedsim.experiments.paper.tables import Section, table, xy_text  # noqa: E402
from bipedsim.experiments.paper.truth import FullKnowledge, yardstick_label, yardstick_record  # noqa: E402
from bipedsim.world import World, load_world  # noqa: E402

PAPER_CLAIM = "a complete footstep plan over a small but complex terrain, seconds to minutes to plan"
WORLD = "terrain"
#: The quick version's setup: ``terrain`` cropped to the stairs up and their landing, whose optimal plan is quick to
#: find: crop (lower and upper corner), start and goal [m] in the ``terrain`` coordinates.
QUICK_SETUP = ((4.5, 0.0), (10.2, 4.0), (5.0, 2.0), (8.0, 2.0))


def terrain_world(work: Path, quick: bool) -> World:
    """The world of Fig. 1: ``terrain``, or in the quick version its crop (written under ``work/worlds``)."""
    if quick:
        lo, hi, a, b = QUICK_SETUP
        name = f"{WORLD}_cropped"
        return wv.write_world(wv.cropped(wv.world_document(WORLD), name, lo, hi, a, b),
                              work / "worlds" / f"{name}.yaml")
    return load_world(WORLD)


def section(out: Path, work: Path, truth: FullKnowledge) -> Section:
    """Section of Fig. 1 and ``fig1_terrain.png``: the optimal (admissible) plan over ``terrain`` (cropped in the
    quick version, the world written under ``work/worlds``)."""
    world = terrain_world(work, truth.quick)
    fk = truth.yardstick(world, world.name)
    hm = truth.heightmap(world, world.name)
    robot = truth.robot
    start = fk.plan.start
    assert start is not None, "a footstep plan records the stance it was planned from"
    use = pm.walk_obstacle_use(world, (start.left, start.right), fk.plan.footholds,
                               np.array([start.midpoint_xy, world.goal.position_xy]), robot.max_step_up_m,
                               robot.step_over_height_m)
    fig, ax = plt.subplots(figsize=(12, 3.6), dpi=110)
    draw_plan(ax, hm, fk.plan, world.goal.position_xy, f"terrain: {yardstick_label(fk)}, {fk.plan.steps} steps, "
              f"{fk.plan.path_length_m:.2f} m, {fk.plan.expansions} expansions, {fk.total_s:.1f} s")
    save(fig, out / "fig1_terrain.png")
    elements = [o.id or o.shape for o in world.obstacles] + [f"stairs of {s.steps} steps" for s in world.stairs]
    where = f", cropped at {xy_text(QUICK_SETUP[0])} to {xy_text(QUICK_SETUP[1])}" if truth.quick else ""
    lines = [f"Paper: {PAPER_CLAIM}. `terrain`{where} ({len(elements)} terrain elements: " + ", ".join(elements)
             + "), full knowledge, admissible search.", ""]
    lines += table(["status", "steps", "length [m]", "expansions", "time [s]", "stepped onto", "stepped over"],
                   [[fk.plan.status.value, fk.plan.steps, fk.plan.path_length_m, fk.plan.expansions,
                     f"{fk.total_s:.2f}", f"{use.stepped_onto} ({use.steps_onto} steps)",
                     f"{use.stepped_over} ({use.steps_over} steps)"]])
    lines += ["![Fig. 1](fig1_terrain.png)", ""]
    head = ["Fig. 1 complex terrain", "complete plan", f"{fk.plan.status.value}, {fk.plan.steps} steps, "
            f"{fk.total_s:.1f} s; onto {use.stepped_onto}, over {use.stepped_over} elements",
            "same behaviour" if fk.plan.reached_goal else f"worse: the plan is {fk.plan.status.value}"]
    data = {"yardstick": yardstick_record(fk), "steps": fk.plan.steps}
    return Section("0. A complete plan over complex terrain (Fig. 1)", lines, head, [], data)
