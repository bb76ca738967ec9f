"""The region of the routes from start to goal: footstep plans searched in it equal plans on the whole map."""

from __future__ import annotations

import pytest

import bipedsim
from bipedsim.grid import GridFrame
from bipedsim.planning.footsteps import Foothold, FootstepPlan, PlanStatus
from bipedsim.planning.plan_region import PlanRegion, plan_stays_inside, whole_region
from bipedsim.planning.world_plan import WorldPlan
from bipedsim.world import load_world


def assert_same_plan(a: WorldPlan, b: WorldPlan) -> None:
    assert a.plan.status == b.plan.status and a.plan.steps == b.plan.steps and a.plan.expansions == b.plan.expansions
    assert a.plan.cost == pytest.approx(b.plan.cost, abs=1e-9)
    for f, g in zip(a.plan.footholds, b.plan.footholds, strict=True):
        assert f.side == g.side and f.yaw_rad == g.yaw_rad
        assert (f.x_m, f.y_m, f.z_m) == pytest.approx((g.x_m, g.y_m, g.z_m), abs=1e-9)


@pytest.mark.parametrize("name", ["office", "cluttered", "stepping_stones", "terrain"])
def test_a_plan_in_the_region_equals_the_plan_on_the_whole_map(name: str) -> None:
    world = load_world(name)
    part = bipedsim.plan(world, budget_s=120.0)
    whole = bipedsim.plan(world, budget_s=120.0, whole_map=True)
    assert part.region is not None and whole.region is None
    assert part.discarded_s == 0.0 and part.plan.reached_goal  # the region sufficed
    x0, y0, x1, y1 = part.region.rect_xy
    for x, y in (world.start.position_xy, world.goal.position_xy):
        assert x0 <= x <= x1 and y0 <= y <= y1
    assert_same_plan(part, whole)


def _plan_at(*xy: tuple[float, float], status: PlanStatus = PlanStatus.COMPLETE) -> FootstepPlan:
    steps = tuple(Foothold(x, y, 0.0, 0.0, "left" if i % 2 else "right") for i, (x, y) in enumerate(xy))
    return FootstepPlan(status, steps, 1.0, 10, 0.0)


def test_a_plan_near_the_border_or_incomplete_is_not_inside() -> None:
    frame = GridFrame((0.0, 0.0), 0.02, (750, 2000))  # 40 x 15 m
    region = PlanRegion((2.0, 2.0, 10.0, 8.0), False, 2.0)
    assert plan_stays_inside(_plan_at((4.0, 4.0), (8.0, 6.0)), region, frame)
    assert not plan_stays_inside(_plan_at((4.0, 4.0), (9.5, 6.0)), region, frame)
    assert not plan_stays_inside(_plan_at((2.5, 4.0)), region, frame)
    assert not plan_stays_inside(_plan_at((4.0, 4.0), status=PlanStatus.PARTIAL), region, frame)
    assert plan_stays_inside(_plan_at((0.1, 0.1), status=PlanStatus.PARTIAL), whole_region(frame), frame)
    at_map_edge = PlanRegion((0.0, 0.0, 10.0, 8.0), False, 2.0)
    assert plan_stays_inside(_plan_at((0.3, 0.3)), at_map_edge, frame)


def test_a_region_too_small_falls_back_to_the_whole_map(monkeypatch: pytest.MonkeyPatch) -> None:
    import bipedsim.planning.full_knowledge as full_knowledge

    world = load_world("terrain")
    monkeypatch.setattr(full_knowledge, "corridor_region",
                        lambda to_goal, from_start, frame: PlanRegion((0.0, 0.0, 5.0, 4.0), False, 1.0))
    result = bipedsim.plan(world, budget_s=120.0)
    assert result.region is not None and result.region.whole and result.discarded_s > 0
    assert_same_plan(result, bipedsim.plan(world, budget_s=120.0, whole_map=True))
    assert result.to_dict()["discarded_s"] > 0
