"""Subgoal selection: vertex and carrot methods on a straight and an L-shaped route."""

from __future__ import annotations

import numpy as np
import pytest

from bipedsim.errors import OptionsError
from bipedsim.planning.route import Route, SubgoalConfig, SubgoalSelector


def straight() -> Route:
    pts = np.array([[0.0, 0.0], [5.0, 0.0], [10.0, 0.0], [15.0, 0.0], [20.0, 0.0]])
    return Route(("start", "a", "b", "c", "goal"), pts, 20.0)


def l_shaped() -> Route:
    return Route(("start", "corner", "goal"), np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 10.0]]), 20.0)


def test_vertex_method_on_a_straight_route() -> None:
    sel = SubgoalSelector(SubgoalConfig(method="vertex", switch_radius_m=1.5))
    sel.reset(straight())
    sg = sel.update((0.0, 0.0))
    assert sg.vertex == "a" and sg.route_index == 1 and not sg.is_goal
    np.testing.assert_allclose(sg.position_xy, [5.0, 0.0])
    assert sel.update((3.0, 0.0)).vertex == "a"  # 2 m away: not yet
    assert sel.update((3.6, 0.2)).vertex == "b"  # within 1.5 m of a: switch well before reaching it
    assert sel.update((0.0, 0.0)).vertex == "b"  # never switches back
    assert sel.update((13.7, 0.0)).vertex == "goal"  # passed c's switch radius (and b along the route)
    last = sel.update((19.9, 0.0))
    assert last.is_goal and last.vertex == "goal"
    np.testing.assert_allclose(last.position_xy, [20.0, 0.0])


def test_vertex_method_on_an_l_route() -> None:
    sel = SubgoalSelector(SubgoalConfig(method="vertex"))
    sel.reset(l_shaped())
    assert sel.update((2.0, 0.0)).vertex == "corner"
    sg = sel.update((9.0, 0.5))  # 1.1 m from the corner
    assert sg.is_goal and sg.vertex == "goal"
    np.testing.assert_allclose(sg.position_xy, [10.0, 10.0])


def test_carrot_method_on_a_straight_route() -> None:
    sel = SubgoalSelector(SubgoalConfig(method="carrot", lookahead_m=3.0))
    sel.reset(straight())
    sg = sel.update((2.0, 0.0))
    np.testing.assert_allclose(sg.position_xy, [5.0, 0.0], atol=1e-9)
    sg = sel.update((6.0, 1.0))  # off the route: lookahead from its projection
    np.testing.assert_allclose(sg.position_xy, [9.0, 0.0], atol=1e-9)
    assert sg.vertex == "b" and not sg.is_goal
    seen = []
    for x in np.arange(6.5, 18.01, 0.5):  # walk on in steps
        sg = sel.update((x, 0.0))
        seen.append(sg.s_m)
    assert seen == sorted(seen)  # the carrot only moves forward
    assert sg.is_goal
    np.testing.assert_allclose(sg.position_xy, [20.0, 0.0])


def test_carrot_method_on_an_l_route_within_sensor_range() -> None:
    sel = SubgoalSelector(SubgoalConfig(method="carrot", lookahead_m=3.0))
    sel.reset(l_shaped())
    sg = sel.update((9.0, 0.0))
    np.testing.assert_allclose(sg.position_xy, [10.0, 2.0], atol=1e-9)
    assert sg.vertex == "goal" and not sg.is_goal
    ranged = SubgoalSelector(SubgoalConfig(method="carrot", lookahead_m=3.0, sensor_range_m=2.0))
    ranged.reset(l_shaped())
    sg = ranged.update((9.0, 0.0))
    assert np.linalg.norm(sg.position_xy - np.array([9.0, 0.0])) == pytest.approx(2.0, abs=1e-6)
    np.testing.assert_allclose(sg.position_xy, [10.0, np.sqrt(3.0)], atol=1e-6)
    end = ranged.update((10.0, 8.5))
    assert end.is_goal
    np.testing.assert_allclose(end.position_xy, [10.0, 10.0])


def test_update_needs_a_route_and_config_is_validated() -> None:
    with pytest.raises(RuntimeError):
        SubgoalSelector().update((0.0, 0.0))
    with pytest.raises(OptionsError):
        SubgoalConfig(method="bogus")  # type: ignore[arg-type]
    with pytest.raises(OptionsError):
        SubgoalConfig(lookahead_m=0.0)


def test_vertex_in_a_door_is_left_early_only_for_a_next_vertex_in_sight() -> None:
    """A door vertex at (10, 0) in a wall along x = 10; the goal lies behind the wall below the door."""
    route = Route(("start", "door", "goal"), np.array([[0.0, 0.0], [10.0, 0.0], [12.0, -6.0]]), 16.3)

    def sees(a: np.ndarray, b: np.ndarray) -> bool:  # the wall x = 10 except the door at |y| < 0.5
        if (a[0] - 10.0) * (b[0] - 10.0) >= 0:
            return True
        y = a[1] + (b[1] - a[1]) * (10.0 - a[0]) / (b[0] - a[0])
        return abs(y) < 0.5

    blind = SubgoalSelector(SubgoalConfig(method="vertex", switch_radius_m=1.5))
    blind.reset(route)
    assert blind.update((8.7, 0.0)).vertex == "goal"  # within 1.5 m: the goal, behind the wall
    sel = SubgoalSelector(SubgoalConfig(method="vertex", switch_radius_m=1.5), sees)
    sel.reset(route)
    assert sel.update((8.7, 0.0)).vertex == "door"  # the goal is out of sight from in front of the door
    assert sel.update((9.6, 0.1)).vertex == "goal"  # within the reach radius (0.5 m): reached
    late = SubgoalSelector(SubgoalConfig(method="vertex", switch_radius_m=1.5, reach_radius_m=0.0), sees)
    late.reset(route)
    assert late.update((9.3, 0.3)).vertex == "door"  # neither the goal nor the route 1 m past the door in sight
    assert late.update((9.6, 0.1)).vertex == "goal"  # the route 1 m past the door is in sight through it
    strict = SubgoalSelector(SubgoalConfig(method="vertex", reach_radius_m=0.0, sight_ahead_m=0.0), sees)
    strict.reset(route)
    assert strict.update((9.6, 0.1)).vertex == "door"
    assert strict.update((10.6, -0.4)).vertex == "goal"  # through the door: the goal is in sight
    with pytest.raises(OptionsError):
        SubgoalConfig(reach_radius_m=-1.0)
    with pytest.raises(OptionsError):
        SubgoalConfig(sight_ahead_m=-1.0)


def test_vertex_subgoal_skips_to_the_farthest_vertex_in_clear_sight_within_range() -> None:
    """A zigzag route over open ground: the robot heads straight for the farthest vertex it sees with the body's
    clearance within ``skip_range_m``, not for each vertex in turn."""
    route = Route(("start", "a", "b", "goal"), np.array([[0.0, 0.0], [3.0, 3.0], [6.0, 0.0], [9.0, 3.0]]), 12.7)
    config = SubgoalConfig(method="vertex", skip_range_m=8.0)
    open_ground = SubgoalSelector(config, sees_clear=lambda a, b: True)
    open_ground.reset(route)
    assert open_ground.update((0.0, 0.0)).vertex == "b"  # the goal is 9.5 m away, beyond the range
    assert open_ground.update((2.0, 0.5)).vertex == "goal"

    def behind_wall(a: np.ndarray, b: np.ndarray) -> bool:  # a wall hides b from the start
        return not (a[0] < 1.0 and b[0] == 6.0)

    walled = SubgoalSelector(config, sees_clear=behind_wall)
    walled.reset(route)
    assert walled.update((0.0, 0.0)).vertex == "a"
    never = SubgoalSelector(SubgoalConfig(method="vertex", skip_range_m=0.0), sees_clear=lambda a, b: True)
    never.reset(route)
    assert never.update((0.0, 0.0)).vertex == "a"
    with pytest.raises(OptionsError):
        SubgoalConfig(skip_range_m=-1.0)
