"""Tests of the cost-to-go grid (mid tier)."""

from __future__ import annotations

import math

import networkx as nx
import numpy as np
import pytest

from bipedsim.errors import BipedsimError, OptionsError
from bipedsim.grid import GridFrame
from bipedsim.planning.costtogo import CostToGo, CostToGoConfig, CostToGoPlanner, CostToGoRegionError, HeuristicProvider
from bipedsim.planning.heuristic import Heuristic
from bipedsim.robot.spec import RobotSpec, load_robot
from bipedsim.sensing.heightmap import SIDE, SURFACE, UNKNOWN, HeightMap

FINE_M = 0.02


@pytest.fixture(scope="module")
def robot() -> RobotSpec:
    return load_robot("biped")


def flat_map(sx_m: float, sy_m: float) -> HeightMap:
    hm = HeightMap.empty((sx_m, sy_m), FINE_M)
    hm.state[:] = SURFACE
    hm.version = 1
    return hm


def put_box(hm: HeightMap, x0: float, y0: float, x1: float, y1: float, h: float) -> None:
    """Raise the cells whose centres lie in the box to height h."""
    xs, ys = hm.cell_centers()
    mx = (xs >= x0) & (xs < x1)
    my = (ys >= y0) & (ys < y1)
    hm.heights_m[np.ix_(my, mx)] = h


def reference_costs(ctg: CostToGo, penalty_m: float) -> np.ndarray:
    """networkx Dijkstra on the same coarse grid graph (same edge rule, no corner cutting)."""
    t = ctg.terrain
    ny, nx_ = t.shape
    passable = ~t.impassable
    g = nx.Graph()
    c = t.cell_size_m
    for iy in range(ny):
        for ix in range(nx_):
            g.add_node((iy, ix))
            for dy, dx in ((0, 1), (1, 0), (1, 1), (1, -1)):
                vy, vx = iy + dy, ix + dx
                if not (0 <= vy < ny and 0 <= vx < nx_):
                    continue
                if dy and dx and not (passable[iy, vx] and passable[vy, ix]):
                    continue
                length = c * (math.sqrt(2.0) if dy and dx else 1.0)
                w = length * 0.5 * (t.weight[iy, ix] + t.weight[vy, vx])
                if t.straddle[iy, ix] != t.straddle[vy, vx]:
                    w += 0.5 * penalty_m
                # Edges into impassable cells are dropped, except at the goal (the source).
                g.add_edge((iy, ix), (vy, vx), weight=w)
    goal = (int((ctg.goal_xy[1] - t.origin_xy[1]) // c), int((ctg.goal_xy[0] - t.origin_xy[0]) // c))
    for (iy, ix) in list(g.nodes):
        if not passable[iy, ix] and (iy, ix) != goal:
            g.remove_node((iy, ix))
    d = nx.single_source_dijkstra_path_length(g, goal, weight="weight")
    out = np.full((ny, nx_), np.inf)
    for (iy, ix), v in d.items():
        out[iy, ix] = v
    return out


def random_map(rng: np.random.Generator) -> HeightMap:
    hm = flat_map(2.4, 1.8)
    for _ in range(int(rng.integers(2, 7))):
        x0, y0 = rng.uniform(0, 2.2), rng.uniform(0, 1.6)
        w, d = rng.uniform(0.02, 0.6), rng.uniform(0.02, 0.6)
        put_box(hm, x0, y0, x0 + w, y0 + d, float(rng.choice([0.05, 0.08, 0.14, 0.5, 1.0])))
    ny, nx_ = hm.shape
    for _ in range(int(rng.integers(0, 3))):
        iy, ix = int(rng.integers(0, ny - 20)), int(rng.integers(0, nx_ - 20))
        hm.state[iy:iy + int(rng.integers(5, 20)), ix:ix + int(rng.integers(5, 20))] = UNKNOWN
    if rng.random() < 0.5:
        iy, ix = int(rng.integers(0, ny - 5)), int(rng.integers(0, nx_ - 30))
        hm.state[iy:iy + 2, ix:ix + 30] = SIDE
        hm.heights_m[iy:iy + 2, ix:ix + 30] = 0.6
    return hm


@pytest.mark.parametrize("seed", range(8))
def test_matches_networkx_on_random_maps(robot: RobotSpec, seed: int) -> None:
    rng = np.random.default_rng(seed)
    hm = random_map(rng)
    cfg = CostToGoConfig(cell_size_m=0.1, body_radius_m=float(rng.choice([0.0, 0.1, 0.2])))
    ctg = CostToGoPlanner(robot, cfg).compute(hm, (float(rng.uniform(0, 2.4)), float(rng.uniform(0, 1.8))))
    ref = reference_costs(ctg, cfg.step_over_penalty_m)
    assert np.array_equal(np.isfinite(ctg.values_m), np.isfinite(ref))
    fin = np.isfinite(ref)
    np.testing.assert_allclose(ctg.values_m[fin], ref[fin], rtol=1e-12, atol=1e-12)
    assert fin.sum() > 1


def test_is_a_heuristic_with_o1_lookup(robot: RobotSpec) -> None:
    hm = flat_map(3.0, 2.0)
    ctg = CostToGoPlanner(robot).compute(hm, (2.55, 1.05))
    assert isinstance(ctg, Heuristic)
    g = ctg.grid()
    assert g.values_m.shape == (20, 30) and g.values_m.dtype == np.float64
    assert ctg.estimate_m(2.55, 1.05) == 0.0
    # Open floor: 8-connected distance, between Euclidean and Manhattan.
    e = ctg.estimate_m(0.55, 0.55)
    assert math.hypot(2.0, 0.5) - 1e-9 <= e <= 2.5 + 1e-9
    assert e == pytest.approx(1.5 + 0.5 * math.sqrt(2.0))
    assert math.isinf(ctg.estimate_m(-1.0, 0.5))
    assert not ctg.impassable.any() and not ctg.unknown.any()


def test_long_low_thin_obstacle_is_crossed(robot: RobotSpec) -> None:
    """A bar across the whole map: low and thin -> finite; tall -> unreachable."""
    hm = flat_map(3.0, 2.0)
    put_box(hm, 1.5, 0.0, 1.56, 2.0, 0.08)
    cfg = CostToGoConfig(cell_size_m=0.1)
    ctg = CostToGoPlanner(robot, cfg).compute(hm, (2.55, 1.05))
    e = ctg.estimate_m(0.55, 1.05)
    assert math.isfinite(e)
    assert e == pytest.approx(2.0 + cfg.step_over_penalty_m + 0.1 * (cfg.straddle_cost_factor - 1.0), abs=0.11)
    assert ctg.straddle.any() and not ctg.impassable.any()

    tall = flat_map(3.0, 2.0)
    put_box(tall, 1.5, 0.0, 1.56, 2.0, 0.3)
    ctg_tall = CostToGoPlanner(robot, cfg).compute(tall, (2.55, 1.05))
    assert math.isinf(ctg_tall.estimate_m(0.55, 1.05))
    assert ctg_tall.impassable[:, 15].all()

    # Too wide to straddle but low enough to step onto: a platform, plain floor.
    wide = flat_map(3.0, 2.0)
    put_box(wide, 1.2, 0.0, 1.8, 2.0, 0.1)
    ctg_wide = CostToGoPlanner(robot, cfg).compute(wide, (2.55, 1.05))
    assert ctg_wide.estimate_m(0.55, 1.05) == pytest.approx(2.0)
    assert not ctg_wide.impassable.any()


def test_low_bar_seen_only_from_the_side_is_crossed_and_a_tall_face_is_not(robot: RobotSpec) -> None:
    """SIDE cells (a face hit from the side) block when seen higher than the step-over height, not below."""
    cfg = CostToGoConfig(cell_size_m=0.1)
    for face_m, crossed in ((0.08, True), (0.6, False)):
        hm = flat_map(3.0, 2.0)
        put_box(hm, 1.5, 0.0, 1.56, 2.0, face_m)
        xs, _ = hm.cell_centers()
        hm.state[:, (xs >= 1.5) & (xs < 1.52)] = SIDE  # the front face column of the bar
        e = CostToGoPlanner(robot, cfg).compute(hm, (2.55, 1.05)).estimate_m(0.55, 1.05)
        assert math.isfinite(e) == crossed, face_m


def test_unreachable_goal_gives_inf(robot: RobotSpec) -> None:
    hm = flat_map(4.0, 4.0)
    for box in ((2.0, 2.0, 3.0, 2.1), (2.0, 2.9, 3.0, 3.0), (2.0, 2.0, 2.1, 3.0), (2.9, 2.0, 3.0, 3.0)):
        put_box(hm, *box, 1.0)
    ctg = CostToGoPlanner(robot, CostToGoConfig(body_radius_m=0.1)).compute(hm, (2.5, 2.5))
    assert math.isfinite(ctg.estimate_m(2.5, 2.5))
    assert math.isinf(ctg.estimate_m(0.5, 0.5))
    assert math.isinf(ctg.grid().lookup(3.5, 3.5))
    assert not ctg.reachable[:15, :15].any()


def test_clearance_grows_thin_wall_by_body_radius(robot: RobotSpec) -> None:
    hm = flat_map(3.0, 2.0)
    put_box(hm, 1.5, 0.0, 1.52, 1.2, 1.0)  # a 2 cm wall from the bottom edge, centre x = 1.51
    ctg = CostToGoPlanner(robot, CostToGoConfig(cell_size_m=0.05, body_radius_m=0.25)).compute(hm, (2.5, 0.5))
    xs = ctg.origin_xy[0] + (np.arange(ctg.impassable.shape[1]) + 0.5) * 0.05
    row = ctg.impassable[10]  # y = 0.525, beside the wall
    assert row[np.abs(xs - 1.51) < 0.24].all()
    assert not row[np.abs(xs - 1.51) > 0.26].any()
    # Only the way round the end of the wall: longer than straight, finite.
    assert ctg.estimate_m(0.5, 0.5) > 2.0 + 0.5
    assert math.isfinite(ctg.estimate_m(0.5, 0.5))


def test_unknown_cells_cost_more(robot: RobotSpec) -> None:
    hm = flat_map(3.0, 1.0)
    hm.state[:, 50:100] = UNKNOWN  # x in [1.0, 2.0)
    cfg = CostToGoConfig(cell_size_m=0.1, unknown_cost_factor=2.0)
    ctg = CostToGoPlanner(robot, cfg).compute(hm, (2.55, 0.55))
    assert ctg.unknown[:, 10:20].all() and not ctg.unknown[:, :10].any()
    # 1 m of floor at 1 per metre plus 1 m of unknown at 2 per metre.
    assert ctg.estimate_m(0.55, 0.55) == pytest.approx(3.0)


def test_cache_same_goal_same_version(robot: RobotSpec) -> None:
    hm = flat_map(3.0, 2.0)
    p = CostToGoPlanner(robot)
    a = p.compute(hm, (2.5, 1.0))
    assert p.compute(hm, (2.51, 1.02)) is a  # same goal cell
    b = p.compute(hm, (0.5, 1.0))
    assert b is not a
    assert p.compute(hm, (2.5, 1.0)) is a  # still cached
    other = hm.copy()
    assert p.compute(other, (2.5, 1.0)) is not a  # another map object


def test_window_update_equals_full_recompute(robot: RobotSpec) -> None:
    hm = flat_map(6.0, 4.0)
    put_box(hm, 1.0, 1.0, 1.1, 3.0, 1.0)
    p = CostToGoPlanner(robot, CostToGoConfig(cell_size_m=0.05))
    goal = (5.0, 2.0)
    p.compute(hm, goal)
    # A fuse that adds a tall box far from the goal.
    pts = np.array([[3.0 + 0.02 * i, 2.0 + 0.02 * j, 0.6] for i in range(10) for j in range(10)])
    hm.fuse(pts, np.ones(len(pts), bool))
    upd = p.compute(hm, goal)
    assert p.last_window is not None
    ix0, iy0, ix1, iy1 = p.last_window
    assert (ix1 - ix0) * (iy1 - iy0) < 0.5 * upd.values_m.size
    full = CostToGoPlanner(robot, CostToGoConfig(cell_size_m=0.05)).compute(hm, goal)
    assert np.array_equal(upd.impassable, full.impassable)
    assert np.array_equal(upd.straddle, full.straddle)
    assert np.array_equal(upd.values_m, full.values_m)
    assert upd.impassable[int(2.1 / 0.05), int(3.1 / 0.05)]
    # A fuse that changes nothing the grid can see (same heights again): costs reused.
    hm.fuse(pts, np.ones(len(pts), bool))
    again = p.compute(hm, goal)
    assert again.reused and again.map_version == hm.version
    assert np.array_equal(again.values_m, full.values_m)


def test_config_validation() -> None:
    with pytest.raises(OptionsError):
        CostToGoConfig(cell_size_m=0.5)
    with pytest.raises(OptionsError):
        CostToGoConfig(unknown_cost_factor=0.5)


def test_goal_outside_region_raises(robot: RobotSpec) -> None:
    hm = flat_map(3.0, 2.0)
    p = CostToGoPlanner(robot)
    with pytest.raises(ValueError):
        p.compute(hm, (2.5, 1.0), region_xy=(0.0, 0.0, 1.0, 1.0))
    r = p.compute(hm, (0.5, 0.5), region_xy=(0.0, 0.0, 1.0, 1.0))
    assert r.values_m.shape == (10, 10)
    with pytest.raises(CostToGoRegionError) as err:
        p.compute(hm, (0.5, 0.5), region_xy=(5.0, 5.0, 6.0, 6.0))
    assert isinstance(err.value, BipedsimError) and err.value.region_xy == (5.0, 5.0, 6.0, 6.0)


def test_planner_is_a_heuristic_provider_on_the_region_frame(robot: RobotSpec) -> None:
    hm = flat_map(3.0, 2.0)
    p = CostToGoPlanner(robot)
    assert isinstance(p, HeuristicProvider)
    ctg = p.compute(hm, (1.25, 0.75), region_xy=(0.42, 0.3, 2.0, 5.0))
    assert ctg.frame == GridFrame((0.42, 0.3), 0.1, (17, 16)) == ctg.terrain.frame
    assert ctg.origin_xy == (0.42, 0.3) and ctg.cell_size_m == 0.1
    ix, iy = ctg.frame.cell_of(*ctg.goal_xy)
    assert ctg.values_m[iy, ix] == 0.0


def test_grid_frame_boxes() -> None:
    f = GridFrame((1.0, -2.0), 0.5, (4, 6))
    assert f.box_rect_xy((1, 2, 3, 4)) == (1.5, -1.0, 2.5, 0.0)
    # An upper edge on a cell border stops there (box_of takes the next cell too); clipped to the raster.
    assert f.box_overlapping(1.5, -1.0, 2.5, 0.0) == (1, 2, 3, 4)
    assert f.box_of(1.5, -1.0, 2.5, 0.0) == (1, 2, 4, 4)
    assert f.box_overlapping(0.0, -9.0, 9.0, -1.2) == (0, 0, 6, 2)


def test_square_opening_matches_brute_force() -> None:
    from bipedsim.planning.kernels.cell_rules import square_opening

    rng = np.random.default_rng(1)
    for _ in range(30):
        m = rng.random((int(rng.integers(5, 40)), int(rng.integers(5, 40)))) < rng.uniform(0.5, 0.95)
        k = int(rng.integers(1, 7))
        ref = np.zeros_like(m)
        for r in range(m.shape[0] - k + 1):
            for i in range(m.shape[1] - k + 1):
                if m[r:r + k, i:i + k].all():
                    ref[r:r + k, i:i + k] = True
        assert np.array_equal(square_opening(m, k), ref)


def test_footstep_plan_crosses_thin_obstacle_with_costtogo(robot: RobotSpec) -> None:
    fsp = pytest.importorskip("bipedsim.planning.footsteps")
    hm = flat_map(3.0, 2.0)
    put_box(hm, 1.5, 0.0, 1.56, 2.0, 0.08)  # the only way: step over the bar
    goal = (2.5, 1.0)
    ctg = CostToGoPlanner(robot).compute(hm, goal)
    assert math.isfinite(ctg.estimate_m(0.6, 1.0))
    start = fsp.Stance.initial(0.6, 1.0, 0.0, robot.stance_width_m, hm)
    plan = fsp.FootstepPlanner(robot, fsp.FootstepConfig(budget_s=20.0, window_m=None, heuristic_weight=1.2,
                                                         terrain=fsp.TerrainConfig.strict_swing())).plan(
        hm, start, goal, ctg)
    assert plan.reached_goal
    for side in ("left", "right"):
        xs = [f.x_m for f in plan.footholds if f.side == side]
        assert xs[-1] > 1.56 + robot.foot_length_m / 2
        assert all(not (1.5 - robot.foot_length_m / 2 < x < 1.56 + robot.foot_length_m / 2) for x in xs)
