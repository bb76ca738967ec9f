"""Path measures from run reports: midpoints, route polylines, obstacles stepped onto/over, backtracking."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from bipedsim.errors import ReportError
from bipedsim.execution.report import RunReport
from bipedsim.experiments import path_metrics as pm
from bipedsim.world import GraphSpec, Obstacle, Pose2D, World


def _world(obstacles: tuple[Obstacle, ...]) -> World:
    return World("strip", (20.0, 4.0), 2.5, 0.2, (), obstacles, (),
                 GraphSpec({"a": (1.0, 2.0), "b": (19.0, 2.0)}, (("a", "b"),)), Pose2D((1.0, 2.0)), Pose2D((19.0, 2.0)))


def _walk(xs: list[float], z_of: Any = lambda x: 0.0) -> RunReport:
    """A report walking along y = 2 with footholds at ``xs`` (alternating left/right, 0.1 m off the line)."""
    start: list[list[Any]] = [[1.0, 2.1, 0.0, 0.0, "left"], [1.0, 1.9, 0.0, 0.0, "right"]]
    feet: list[list[Any]] = [[x, 2.1 if i % 2 == 0 else 1.9, z_of(x), 0.0, "left" if i % 2 == 0 else "right"]
                             for i, x in enumerate(xs)]
    return RunReport(world="strip", seed=0, start_footholds=start, footholds=feet,
                     routes=[["start", "a", "b", "goal"]],
                     graph={"vertices": {"a": [1.0, 2.0], "b": [19.0, 2.0]}, "edges": [["a", "b"]]},
                     goal_xy=[19.0, 2.0])


def _replan(step: int, kind: str = "replan") -> dict[str, Any]:
    return {"step": step, "sim_time_s": float(step), "kind": kind}


def test_midpoints_and_route_polyline() -> None:
    rep = _walk([1.3, 1.6, 1.9])
    mids = pm.midpoints_xy(rep)
    assert mids.shape == (4, 2)
    np.testing.assert_allclose(mids[:, 1], 2.0)
    np.testing.assert_allclose(mids[:, 0], [1.0, 1.15, 1.45, 1.75])
    assert pm.polyline_length_m(mids) == pytest.approx(0.75)
    route = pm.route_polyline_xy(rep, 0, (1.0, 2.0))
    np.testing.assert_allclose(route, [[1.0, 2.0], [1.0, 2.0], [19.0, 2.0], [19.0, 2.0]])
    np.testing.assert_allclose(pm.route_polyline_xy(rep, 0), route)  # no recorded waypoints: from the start stance
    rep.route_waypoints_xy = [[[1.0, 2.05], [1.0, 2.0], [19.0, 2.0], [19.0, 2.0]]]  # recorded waypoints
    np.testing.assert_allclose(pm.route_polyline_xy(rep, 0)[0], [1.0, 2.05])
    np.testing.assert_allclose(pm.route_polyline_xy(rep, 0, (1.0, 2.0)), route)


def test_measures_take_the_reports_dict_form_too() -> None:
    rep = _walk([1.3, 1.6, 1.9])
    rep.escalations = [_replan(2)]
    d = rep.to_dict()
    np.testing.assert_array_equal(pm.midpoints_xy(d), pm.midpoints_xy(rep))
    assert pm.replan_steps(d) == pm.replan_steps(rep) == [2]
    assert pm.backtracked_m(d) == pm.backtracked_m(rep)
    del d["world"]
    with pytest.raises(ReportError, match="world: missing"):
        pm.midpoints_xy(d)


def test_obstacles_stepped_onto_over_and_around_are_counted() -> None:
    low = Obstacle("box", (5.0, 2.0), (0.6, 1.0, 0.08))                 # stepped onto
    bar = Obstacle("box", (8.0, 2.0), (0.05, 1.0, 0.05))                # stepped over
    pillar = Obstacle("cylinder", (12.0, 2.5), (0.6, 0.6, 1.0))         # near the route, walked past
    far = Obstacle("box", (12.0, 3.7), (0.2, 0.2, 1.0))                 # off the route
    world = _world((low, bar, pillar, far))
    xs = [float(x) for x in np.arange(1.3, 18.0, 0.3)]
    xs = [x for x in xs if not 7.7 < x < 8.3]
    rep = _walk(xs, lambda x: 0.08 if 4.7 < x < 5.3 else 0.0)
    use = pm.obstacle_use(world, rep, max_step_up_m=0.1, step_over_height_m=0.12)
    assert use.on_route == 3 and use.on_route_too_high == 1
    assert use.stepped_onto == 1 and use.steps_onto == 2
    assert use.stepped_over == 1 and use.steps_over == 2     # both feet swing over the bar
    assert use.walked_around == 1
    assert use.footholds_inside_tall == 0 and use.swings_through_tall == 0
    wall_box = _world((Obstacle("box", (12.0, 2.0), (0.3, 1.0, 1.0)),))
    through = pm.obstacle_use(wall_box, _walk([1.3, 12.0, 12.6]), 0.1, 0.12)
    assert through.footholds_inside_tall == 1
    assert through.swings_through_tall == 1 and through.stepped_over == 0
    walk = _walk(xs, lambda x: 0.08 if 4.7 < x < 5.3 else 0.0)  # any walk along a route, e.g. a plan's
    assert pm.walk_obstacle_use(world, walk.start_foothold_records(), walk.foothold_records(),
                                np.array([[1.0, 2.0], [19.0, 2.0]]), 0.1, 0.12) == use
    # per obstacle (what the Fig. 9 picture marks): which footholds stand on top, which obstacles were stepped over
    contacts = pm.walk_contacts(world, walk.start_foothold_records(), walk.foothold_records(), 0.1, 0.12)
    assert contacts.onto_steps == (2, 0, 0, 0) and contacts.over_steps == (0, 2, 0, 0)
    on_top = [walk.foothold_records()[k] for k in contacts.on_top]
    assert len(on_top) == 2 and all(4.7 < f.x_m < 5.3 and f.z_m == 0.08 for f in on_top)


def test_backtracked_distance_counts_the_walk_back_along_the_way_in() -> None:
    out = [float(x) for x in np.arange(1.3, 9.0, 0.3)]          # east 8 m
    back = [float(x) for x in np.arange(8.7, 4.0, -0.3)]        # back west 4.5 m
    rep = _walk(out + back)
    n_out = len(out)
    rep.escalations = [_replan(n_out, "block_edge"), _replan(n_out)]
    (walked,) = pm.backtracked_m(rep)
    assert walked == pytest.approx(0.3 * len(back), abs=0.35)
    # leaving the way in ends the count
    turn = _walk(out)
    n = len(turn.footholds)
    turn.footholds += [[8.8, 2.1 + 0.4 * k, 0.0, 1.57, "left" if k % 2 else "right"] for k in range(1, 10)]
    turn.escalations = [_replan(n)]
    assert pm.backtracked_m(turn)[0] < 1.5
