"""The planner steps onto and over low obstacles when going round is long, and goes round when it is short."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bipedsim.errors import WorldSpecError
from bipedsim.experiments.path_metrics import walk_obstacle_use
from bipedsim.planning.world_plan import plan
from bipedsim.specio import SpecReader
from bipedsim.world import World, parse_world

START, GOAL = (1.0, 1.5), (7.0, 1.5)


def world(y0: float, y1: float) -> World:
    """A room with a low platform (0.1 m) and a thin bar (0.08 m) across the straight line, spanning y0..y1."""
    cy, span = (y0 + y1) / 2, y1 - y0
    text = f"""
name: step_over
size: [8.0, 6.0]
walls: [[[0, 0], [8, 0]], [[8, 0], [8, 6]], [[8, 6], [0, 6]], [[0, 6], [0, 0]]]
obstacles:
  - {{shape: box, center: [2.8, {cy}], size: [1.0, {span}, 0.1], id: platform}}
  - {{shape: box, center: [5.0, {cy}], size: [0.06, {span}, 0.08], id: bar}}
start: {{position: {list(START)}}}
goal: {{position: {list(GOAL)}}}
"""
    return parse_world(SpecReader.from_text(text, "step_over.yaml", WorldSpecError))


def detour_ratio(y1: float, body_radius_m: float = 0.25) -> float:
    """Length of the way round the obstacles' far end over the straight line (a lower bound)."""
    straight = math.dist(START, GOAL)
    half = straight / 2
    return 2 * math.hypot(half, y1 + body_radius_m - START[1]) / straight


@pytest.mark.parametrize(("y0", "y1", "goes_over"), [(0.1, 5.0, True), (1.2, 1.8, False)])
def test_steps_onto_and_over_when_the_detour_is_long(y0: float, y1: float, goes_over: bool) -> None:
    w = world(y0, y1)
    if goes_over:
        assert detour_ratio(y1) >= 1.5
    wp = plan(w, heuristic="costtogo")
    assert wp.reached_goal
    use = walk_obstacle_use(w, [wp.start.left, wp.start.right], wp.plan.footholds, np.array([START, GOAL]), 0.15,
                            0.12)
    on_platform = [f for f in wp.plan.footholds if abs(f.z_m - 0.1) < 0.01]
    if goes_over:  # onto the platform and over the bar, nothing walked round
        assert on_platform and use.stepped_onto == 1 and use.stepped_over >= 1 and use.walked_around == 0
        assert wp.plan.path_length_m < 1.2 * math.dist(START, GOAL)
    else:  # round the short platform: the detour is shorter than stepping up and down
        assert not on_platform
        assert w.obstacles[0].size_xyz[1] == pytest.approx(0.6)


def test_fig9_verdict_comes_from_the_counts() -> None:
    from bipedsim.experiments.paper.fig9_cluttered import fig9_verdict
    from bipedsim.experiments.path_metrics import ObstacleUse

    def use(onto: int, over: int) -> ObstacleUse:
        return ObstacleUse(on_route=9, on_route_too_high=0, stepped_onto=min(onto, 1), steps_onto=onto,
                           stepped_over=over, steps_over=over, walked_around=2, footholds_inside_tall=0,
                           swings_through_tall=0)

    assert fig9_verdict(use(5, 3), use(4, 2)) == "same behaviour"
    assert fig9_verdict(use(0, 0), use(4, 2)) == "differs: the executed run never steps onto or steps over an obstacle"
    assert fig9_verdict(use(3, 0), use(4, 2)) == "differs: the executed run never steps over an obstacle"
    assert fig9_verdict(None, use(4, 2)).startswith("worse")
