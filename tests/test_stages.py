"""The executive's stages one by one (receding-horizon goal, budget, monitor, intents) and the loop applying
the intents that stages and world events return."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
import pytest

from bipedsim.errors import OptionsError
from bipedsim.execution.dynamic import WorldUpdate
from bipedsim.execution.executive import Executive
from bipedsim.execution.intents import BlockEdge, Escalate, Fail, GoalReached, LookAround, Replan
from bipedsim.execution.options import MonitorOptions, RunOptions
from bipedsim.execution.report import foot_midpoints_xy, polyline_length_m
from bipedsim.execution.stages import FootstepSearchStage, MonitorStage
from bipedsim.planning.footsteps import Foothold, FootstepConfig, FootstepPlan, PlanStatus, SearchBudget, Stance
from bipedsim.robot.spec import load_robot
from bipedsim.sensing.heightmap import SURFACE, HeightMap

#: A 10 x 4 m floor, all sensed, with a cost-to-go falling towards +x (the subgoal at x = 9 m).
SIZE_XY = (10.0, 4.0)
CELL_M = 0.1
SUBGOAL_XY = (9.0, 2.0)


@dataclass(frozen=True)
class RampGrid:
    """A cost-to-go grid: the distance along x to the subgoal's column [m]."""

    origin_xy: tuple[float, float]
    cell_size_m: float
    values_m: np.ndarray


def ramp() -> RampGrid:
    nx, ny = int(SIZE_XY[0] / CELL_M), int(SIZE_XY[1] / CELL_M)
    xs = (np.arange(nx) + 0.5) * CELL_M
    return RampGrid((0.0, 0.0), CELL_M, np.tile(np.abs(SUBGOAL_XY[0] - xs), (ny, 1)).astype(np.float64))


def sensed_floor() -> HeightMap:
    hm = HeightMap.empty(SIZE_XY, CELL_M)
    hm.state[:] = SURFACE
    return hm


def stance_at(x: float, y: float) -> Stance:
    return Stance(Foothold(x, y + 0.1, 0.0, 0.0, "left"), Foothold(x, y - 0.1, 0.0, 0.0, "right"), "left")


class RecordingPlanner:
    """Stands in for the footstep planner: records the call, returns an empty partial plan."""

    def __init__(self) -> None:
        self.calls: list[dict[str, Any]] = []
        self.robot = load_robot("biped")

    def plan(self, heightmap: HeightMap, start: Stance, goal_xy: tuple[float, float], heuristic: Any,
             **kwargs: Any) -> FootstepPlan:
        self.calls.append({"goal_xy": goal_xy, **kwargs})
        return FootstepPlan(PlanStatus.NO_PLAN, (), 0.0, 0, 0.0, start)


def stage(**options: Any) -> tuple[FootstepSearchStage, RecordingPlanner]:
    planner = RecordingPlanner()
    return FootstepSearchStage(planner, FootstepConfig(**options)), planner  # type: ignore[arg-type]


# ----- footstep search: the receding-horizon goal ------------------------------------------------------------

def test_near_subgoal_is_the_target_with_the_local_goal_tolerance() -> None:
    s, _ = stage(local_goal_tolerance_m=0.3)
    goal = s.search_goal((7.5, 2.0), SUBGOAL_XY, False, ramp(), sensed_floor())
    assert goal.target_xy == SUBGOAL_XY and not goal.local
    assert goal.goal_tolerance_m == 0.3 and goal.heuristic_weight == FootstepConfig().heuristic_weight
    final = s.search_goal((7.5, 2.0), SUBGOAL_XY, True, ramp(), sensed_floor())
    assert final.goal_tolerance_m == FootstepConfig().goal_tolerance_m


def test_far_subgoal_gives_a_local_goal_a_horizon_down_the_descent() -> None:
    s, _ = stage(horizon_m=2.0, local_goal_tolerance_m=0.35)
    goal = s.search_goal((1.0, 2.0), SUBGOAL_XY, True, ramp(), sensed_floor())
    assert goal.local
    # steepest descent walks 2 m of cell steps (diagonal ones on this ramp): it ends 1.4-2.1 m further east
    assert goal.target_xy[0] - 1.0 > 1.4 and math.dist(goal.target_xy, (1.0, 2.0)) < 2.0 + 2 * CELL_M
    assert goal.goal_tolerance_m == 0.35 and goal.heuristic_weight == FootstepConfig().heuristic_weight


def test_a_local_goal_nearer_than_the_minimum_distance_is_not_used() -> None:
    # the local goal lies about 2 m ahead: a minimum distance above that sends the search to the subgoal itself
    s, _ = stage(horizon_m=2.0, min_local_goal_distance_m=2.5, far_heuristic_weight=1.7)
    goal = s.search_goal((1.0, 2.0), SUBGOAL_XY, False, ramp(), sensed_floor())
    assert not goal.local and goal.target_xy == SUBGOAL_XY
    assert goal.heuristic_weight == 1.7 and goal.goal_tolerance_m == FootstepConfig().local_goal_tolerance_m
    # below it, the local goal is used
    s, _ = stage(horizon_m=2.0, min_local_goal_distance_m=1.5)
    assert s.search_goal((1.0, 2.0), SUBGOAL_XY, False, ramp(), sensed_floor()).local


def test_the_descent_stops_at_the_sensed_frontier() -> None:
    known = sensed_floor()
    known.state[:, 14:] = 0  # unknown from x = 1.4 m: the local goal would be at the robot's feet
    s, _ = stage(horizon_m=2.0)
    goal = s.search_goal((1.0, 2.0), SUBGOAL_XY, False, ramp(), known)
    assert not goal.local and goal.heuristic_weight == FootstepConfig().far_heuristic_weight


def test_the_search_gets_the_scaled_budget_the_goal_and_the_seed() -> None:
    s, planner = stage(budget_expansions=20000, horizon_m=2.0)
    previous = FootstepPlan(PlanStatus.PARTIAL, (Foothold(1.2, 2.1, 0.0, 0.0, "left"),
                                                 Foothold(1.4, 1.9, 0.0, 0.0, "right")), 1.0, 10, 0.0,
                            stance_at(1.0, 2.0))
    grid: Any = ramp()
    result = s(sensed_floor(), stance_at(1.0, 2.0), SUBGOAL_XY, False, grid, None, 4.0, previous)
    (call,) = planner.calls
    assert call["budget"] == SearchBudget.of_expansions(80000) == result.budget
    assert call["goal_xy"] == result.goal.target_xy and result.goal.local
    assert call["goal_tolerance_m"] == FootstepConfig().local_goal_tolerance_m
    assert call["heuristic_weight"] == FootstepConfig().heuristic_weight
    assert call["seed"].footholds == previous.footholds[1:]
    s, planner = stage(budget_s=0.5)
    s(sensed_floor(), stance_at(1.0, 2.0), SUBGOAL_XY, False, grid, None, 4.0, None)
    assert planner.calls[0]["budget"] == SearchBudget.of_seconds(2.0) and planner.calls[0]["seed"] is None


def test_search_budget_is_seconds_or_expansions() -> None:
    assert FootstepConfig().budget == SearchBudget.of_seconds(1.0)
    assert FootstepConfig(budget_expansions=300).budget.scaled(2.5) == SearchBudget(expansions=750)
    with pytest.raises(OptionsError):
        SearchBudget(seconds=1.0, expansions=10)
    with pytest.raises(OptionsError):
        SearchBudget()


def test_receding_horizon_distances_are_options() -> None:
    o = RunOptions().with_overrides({"footsteps.local_goal_tolerance_m": 0.3,
                                     "footsteps.min_local_goal_distance_m": 0.8})
    assert (o.footsteps.local_goal_tolerance_m, o.footsteps.min_local_goal_distance_m) == (0.3, 0.8)
    assert (FootstepConfig().local_goal_tolerance_m, FootstepConfig().min_local_goal_distance_m) == (0.4, 0.6)
    with pytest.raises(OptionsError, match="local_goal_tolerance_m"):
        FootstepConfig(local_goal_tolerance_m=0.0)
    with pytest.raises(OptionsError, match="min_local_goal_distance_m"):
        FootstepConfig(min_local_goal_distance_m=-0.1)


# ----- monitor -----------------------------------------------------------------------------------------------

class StillRoute:
    """A route whose cost-to-go never drops, on edge a-b."""

    def cost_to_go_m(self, xy: Any, sees: Any = None, within_m: float = 0.0) -> float:
        return 5.0

    def edge_at(self, xy: Any) -> tuple[str, str]:
        return ("a", "b")


def test_monitor_stage_escalates_with_intents() -> None:
    m = MonitorStage(MonitorOptions(window_steps=2, min_progress_m=0.3, longer_search_factor=3.0), 0.25)
    route: Any = StillRoute()
    out = [m((1.0, 1.0), (5.0, 1.0), route, False) for _ in range(3)]
    assert [o.state for o in out] == ["walking", "walking", "longer search"]
    assert out[2].intents == (Escalate("longer_search", {"budget_factor": 3.0}), LookAround())
    assert m.budget_factor == 3.0 and m.level == 1
    out += [m((1.0, 1.0), (5.0, 1.0), route, False) for _ in range(2)]
    assert out[3].state == "longer search" and out[3].intents == ()
    block = out[4]
    assert m.budget_factor == 1.0
    assert block.state == "replanning: edge a-b blocked"
    assert block.intents == (BlockEdge("a", "b", (1.0, 1.0), "no progress"), Replan(), LookAround())
    assert m((4.9, 1.0), (5.0, 1.0), route, False).intents == (GoalReached(),)


# ----- the loop applies intents ------------------------------------------------------------------------------

def room_executive() -> Executive:
    from test_look_around import room_world

    return Executive(room_world(), RunOptions().with_overrides({"footsteps.budget_expansions": 3000, "seed": 1}))


def test_the_loop_applies_block_and_replan_intents_and_drops_those_after_the_end() -> None:
    ex = room_executive()
    try:
        ex.start()
        assert ex.route is not None
        u, v = ex.route.edge_at(ex.midpoint_xy)
        ex.apply([BlockEdge(u, v, ex.midpoint_xy), Replan("test")])
        r = ex.report
        assert r.blocked_edges == [[u, v]]
        assert [e["kind"] for e in r.escalations] == ["block_edge"]  # the only route is blocked: no route at all
        assert ex.done and r.failure == "no_route" and r.replans == 0
        ex.apply([Escalate("late"), GoalReached()])
        assert len(r.escalations) == 1 and not r.reached_goal
        assert ex.cycle() is None
    finally:
        ex.close()


def test_no_progress_on_a_start_link_too_short_to_block_blocks_the_next_edge_and_with_none_left_ends_the_run(
        ) -> None:
    # The paper's rule blocks only the edge (a 1 cm stretch): a link to the start or goal, which only a stretch of
    # floor can close, is escalated to the next edge of the route, and at the goal's end to no_progress.
    from test_look_around import room_world

    paper_rule = {"footsteps.budget_expansions": 3000, "seed": 1, "route.linking": "nearest",
                  "route.direct_link": False, "route.block_stretch_m": 0.01}
    ex = Executive(room_world(), RunOptions().with_overrides(paper_rule))
    try:
        ex.start()
        assert ex.route is not None and ex.route.vertices == ("start", "room", "door", "out", "goal")
        assert ex.route.edge_at(ex.midpoint_xy) == ("start", "room")
        assert not ex.routes.can_block("start", "room", ex.midpoint_xy) and ex.routes.can_block("room", "door")
        ex.apply([BlockEdge("start", "room", ex.midpoint_xy), Replan("no progress")])
        r = ex.report
        assert r.blocked_edges == [["room", "door"]]
        assert r.escalations == [{"step": 0, "sim_time_s": 0.0, "kind": "block_edge", "edge": ["room", "door"],
                                  "instead_of": ["start", "room"]}]
        assert ex.done and r.failure == "no_route"   # the room's only way out is closed
    finally:
        ex.close()
    ex = Executive(room_world(), RunOptions().with_overrides(paper_rule))
    try:
        ex.start()
        at_goal = ex.goal_xy   # standing at the end of the last edge: nothing ahead to block
        ex.apply([BlockEdge("out", "goal", at_goal), Replan("no progress")])
        assert ex.done and ex.report.failure == "no_progress" and ex.report.blocked_edges == []
        assert ex.report.escalations == []
    finally:
        ex.close()


def test_a_world_event_intent_is_applied_at_the_start_of_the_cycle() -> None:
    ex = room_executive()
    try:
        ex.start()
        crowd_then_replan = WorldUpdate([], (Escalate("crowd", {"n": 3}), Replan("crowd")))
        ex.dynamic.before_cycle = lambda *_: crowd_then_replan  # type: ignore[method-assign]
        record = ex.cycle()
        assert record is not None and ex.report.replans == 1
        crowd, replan = ex.report.escalations[:2]
        assert crowd == {"step": 0, "sim_time_s": 0.0, "kind": "crowd", "n": 3}
        assert replan["kind"] == "replan" and replan["why"] == "crowd" and len(ex.report.routes) == 2
        ex.dynamic.before_cycle = lambda *_: WorldUpdate([], (Fail("event"),))  # type: ignore[method-assign]
        assert ex.cycle() is None
        assert ex.done and ex.report.failure == "event" and len(ex.report.cycles) == 1
        report = ex.finish()
        assert {"sense", "costtogo", "footstep", "step", "monitor", "cycle"} <= set(report.timing_ms)
    finally:
        ex.close()


# ----- path -----------------------------------------------------------------------------------------------------

def test_foot_midpoints_and_path_length() -> None:
    start = [[0.0, 0.1, 0.0, 0.0, "left"], [0.0, -0.1, 0.0, 0.0, "right"]]
    steps = [[0.3, 0.1, 0.0, 0.0, "left"], [0.6, -0.1, 0.0, 0.0, "right"]]
    mids = foot_midpoints_xy(start, steps)
    np.testing.assert_allclose(mids, [[0.0, 0.0], [0.15, 0.0], [0.45, 0.0]])
    assert mids.dtype == np.float64
    assert polyline_length_m(mids) == pytest.approx(0.45)
    assert math.isclose(polyline_length_m(mids[:1]), 0.0)


def test_local_and_far_searches_are_capped_in_expansions_times_the_budget_factor(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """A local goal the lattice cannot reach would otherwise empty the whole window; the subgoal itself needs
    no cap (the budget ends it)."""
    from bipedsim.execution.stages.footstep_search import SearchGoal

    caps: list[int | None] = []

    class Planner:
        robot = load_robot("biped")

        def plan(self, *args: Any, max_expansions: int | None = None, **kwargs: Any) -> Any:
            caps.append(max_expansions)
            return None

    stage = FootstepSearchStage(Planner(), FootstepConfig(local_max_expansions=7000, far_max_expansions=300))  # type: ignore[arg-type]
    goals = [SearchGoal((1.0, 0.0), 0.4, 1.0, local=True), SearchGoal((9.0, 0.0), 0.4, 1.5, far=True),
             SearchGoal((1.0, 0.0), 0.4, 1.0)]
    for goal in goals:
        monkeypatch.setattr(stage, "search_goal", lambda *a, g=goal: g)
        stance: Any = type("AtOrigin", (), {"midpoint_xy": (0.0, 0.0)})()
        stage(None, stance, (1.0, 0.0), False, None, None, 2.0, None)  # type: ignore[arg-type]
    assert caps == [14000, 600, None]
    with pytest.raises(OptionsError):
        FootstepConfig(local_max_expansions=0)
