"""The step-cycle executive: the three tiers and the monitor, one footstep per cycle.

Each cycle: sense (raycast scan from the head; a look-around, the head panned over a full turn, before the first
step and after each monitor escalation) -> fuse into the sensed height map -> choose the subgoal on the
route -> cost-to-go from the subgoal on the sensed map -> footstep search from the current stance, seeded with
the rest of the previous plan, within the cycle's budget -> execute the first step -> monitor progress. The
robot plans only on what it has sensed, plus the cells under its own soles (it stands on them).
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from bipedsim import __version__
from bipedsim.execution.dynamic import DynamicWorld
from bipedsim.execution.local_goal import descend
from bipedsim.execution.monitor import Escalation, ProgressMonitor
from bipedsim.execution.options import RunOptions, default_max_steps
from bipedsim.execution.report import CycleRecord, RunReport, timing_summary
from bipedsim.planning.costtogo import CostToGo, CostToGoPlanner
from bipedsim.planning.footsteps import Foothold, FootstepPlan, FootstepPlanner, PlanStatus, Stance
from bipedsim.planning.heuristic import EuclideanHeuristic, Heuristic
from bipedsim.planning.route import NoRoute, Route, RoutePlanner, Subgoal, SubgoalSelector
from bipedsim.robot.biped import BipedPose, KinematicBiped
from bipedsim.robot.spec import RobotSpec, load_robot
from bipedsim.sensing.heightmap import SURFACE, UNKNOWN, HeightMap
from bipedsim.sensing.raycast import RaycastSensor
from bipedsim.sensing.rays import cast_rays
from bipedsim.world.scene import BuildingScene
from bipedsim.world.spec import World

log = logging.getLogger(__name__)

#: Called after every cycle with the executive, the cycle's record and the biped poses of its step.
CycleObserver = Callable[["Executive", CycleRecord, list[BipedPose]], None]


@dataclass
class _Timers:
    sense: list[float] = field(default_factory=list)
    costtogo: list[float] = field(default_factory=list)
    footstep: list[float] = field(default_factory=list)
    cycle: list[float] = field(default_factory=list)


class Executive:
    """Runs one world with one set of options.

    Args:
        world: the world to walk through.
        options: every setting of the run.
        robot: the robot description (default: ``options.robot`` loaded).
        frames_per_step: biped poses produced per step for observers (video); 1 = only the landing pose.
        observers: called after every cycle.
        client: a PyBullet client to build the scene in (e.g. one with a renderer already attached); None:
            a new DIRECT client owned by the executive.
    """

    def __init__(self, world: World, options: RunOptions | None = None, robot: RobotSpec | None = None,
                 frames_per_step: int = 1, observers: list[CycleObserver] | None = None,
                 client: int | None = None) -> None:
        self.world = world
        self.options = options or RunOptions()
        o = self.options
        self.robot = robot or load_robot(o.robot)
        self.frames_per_step = max(1, frames_per_step)
        self.observers = list(observers or [])
        self.scene = BuildingScene.create(world, client)
        self.client = self.scene.client
        self.sensor = RaycastSensor(self.client, o.sensor)
        self.rng = np.random.default_rng(o.seed)
        self.map = HeightMap.empty(world.size_xy, o.map_cell_size_m)
        self.routes = RoutePlanner(world, o.route)
        sub_cfg = o.subgoal
        if sub_cfg.method == "carrot" and sub_cfg.sensor_range_m is None:
            sub_cfg = replace(sub_cfg, sensor_range_m=o.sensor.range_m)
        self.subgoals = SubgoalSelector(sub_cfg)
        self.costtogo = CostToGoPlanner(self.robot, o.costtogo)
        self.footsteps = FootstepPlanner(self.robot, o.footsteps)
        self.monitor = ProgressMonitor(o.monitor)
        self.biped = KinematicBiped(self.client, self.robot)
        self.goal_xy = (float(world.goal.position_xy[0]), float(world.goal.position_xy[1]))
        self.stance = self._initial_stance()
        self.biped.set_stance(self.stance.left, self.stance.right)
        self.route: Route | None = None
        self.subgoal: Subgoal | None = None
        self.plan: FootstepPlan | None = None
        self.step = 0
        self.sim_time_s = 0.0
        self.state = "walking"
        self.report = RunReport(world=world.name, seed=o.seed, options=o.to_dict(), version=__version__,
                                goal_xy=list(self.goal_xy),
                                world_path=str(world.source) if world.source is not None else "")
        self.report.start_footholds = [self.stance.left.as_list(), self.stance.right.as_list()]
        self.report.graph = {"vertices": {n: list(self.routes.graph.position(n)) for n in self.routes.graph.names},
                             "edges": [list(e) for e in self.routes.graph.edges()]}
        self._timers = _Timers()
        self._max_steps = o.max_steps
        self._done = False
        # the first cycle looks around: a robot facing a wall has seen no floor to turn on
        self._look_around_pending = o.sensor.look_around_at_start and o.sensor.look_around_scans > 1
        self._t_start = time.perf_counter()
        self.dynamic = DynamicWorld(self)

    # -- setup ------------------------------------------------------------------------------------------
    def _ground_z(self, x: float, y: float) -> float:
        top = self.world.max_height_m + 1.0
        hits = cast_rays(self.client, np.array([[x, y, top]]), np.array([[x, y, -0.05]]))
        return float(hits.position[0, 2]) if hits.hit[0] else 0.0

    def _initial_stance(self) -> Stance:
        (x, y), yaw = self.world.start.position_xy, self.world.start.yaw_rad
        return Stance.initial(x, y, yaw, self.robot.stance_width_m, self._ground_z)

    # -- helpers ----------------------------------------------------------------------------------------
    @property
    def midpoint_xy(self) -> tuple[float, float]:
        s = self.stance
        return ((s.left.x_m + s.right.x_m) / 2, (s.left.y_m + s.right.y_m) / 2)

    @property
    def yaw_rad(self) -> float:
        s = self.stance
        return math.atan2(math.sin(s.left.yaw_rad) + math.sin(s.right.yaw_rad),
                          math.cos(s.left.yaw_rad) + math.cos(s.right.yaw_rad))

    @property
    def done(self) -> bool:
        return self._done

    def _stamp_soles(self, margin_m: float = 0.06) -> None:
        """The robot feels the ground under its soles: those cells become known at the foot's height.

        Cells within ``margin_m`` around a sole that are still UNKNOWN get the foot's height too (at the start
        the head cannot see its own feet, and the swing check needs a little room around the old foothold).
        """
        hm = self.map
        c = hm.cell_size_m
        for f in (self.stance.left, self.stance.right):
            for margin, overwrite in ((margin_m, False), (0.0, True)):
                hl, hw = self.robot.foot_length_m / 2 + margin, self.robot.foot_width_m / 2 + margin
                u = np.arange(-hl + c / 4, hl, c / 2)
                v = np.arange(-hw + c / 4, hw, c / 2)
                uu, vv = np.meshgrid(u, v)
                cy, sy = math.cos(f.yaw_rad), math.sin(f.yaw_rad)
                xy = np.stack([f.x_m + cy * uu.ravel() - sy * vv.ravel(), f.y_m + sy * uu.ravel() + cy * vv.ravel()],
                              1)
                ix, iy = hm.cell_index(xy)
                ok = hm.in_bounds(ix, iy)
                ix, iy = ix[ok], iy[ok]
                if not overwrite:
                    keep = hm.state[iy, ix] == UNKNOWN
                    ix, iy = ix[keep], iy[keep]
                hm.heights_m[iy, ix] = np.float32(f.z_m)
                hm.state[iy, ix] = SURFACE
        hm.version += 1

    def _plan_route(self) -> Route | NoRoute:
        result = self.routes.plan(self.midpoint_xy, self.goal_xy, self.sim_time_s)
        if isinstance(result, Route):
            self.route = result
            self.report.routes.append(list(result.vertices))
            self.report.route_waypoints_xy.append([[round(float(x), 4), round(float(y), 4)]
                                                   for x, y in result.waypoints_xy])
            self.report.route_lengths_m.append(round(result.length_m, 3))
            self.subgoals.reset(result)
            self.monitor.reset()
            if self.options.max_steps is None:
                # the cap grows with every new route: the steps so far plus what the new route may need
                needed = len(self.report.cycles) + default_max_steps(result.length_m)
                self._max_steps = needed if self._max_steps is None else max(self._max_steps, needed)
        return result

    def _fail(self, reason: str) -> None:
        self.report.failure = reason
        self.state = f"failed: {reason}"
        self._done = True
        log.info("run ends at step %d: %s", self.step, reason)

    def _escalation(self, kind: str, **data: Any) -> None:
        entry = {"step": self.step, "sim_time_s": round(self.sim_time_s, 3), "kind": kind, **data}
        self.report.escalations.append(entry)
        log.info("step %d: %s %s", self.step, kind, data or "")

    def _region(self, subgoal_xy: tuple[float, float]) -> tuple[float, float, float, float]:
        window_m = self.options.footsteps.window_m
        sx, sy = self.world.size_xy
        m = (window_m if window_m is not None else 2.0 * max(sx, sy)) / 2 + 1.0  # None: the footstep window is the map
        (x, y), (gx, gy) = self.midpoint_xy, subgoal_xy
        return (max(0.0, min(x, gx) - m), max(0.0, min(y, gy) - m), min(sx, max(x, gx) + m), min(sy, max(y, gy) + m))

    # -- the cycle --------------------------------------------------------------------------------------
    def start(self) -> None:
        """Plan the first route (or end the run with ``no_route``)."""
        if self.route is None and not self._done and isinstance(self._plan_route(), NoRoute):
            self._fail("no_route")

    def cycle(self) -> CycleRecord | None:
        """Run one step cycle; returns its record, or None when the run has ended."""
        if self._done:
            return None
        self.dynamic.before_cycle()  # world events, goal changes, expired blocks
        if self._done:
            return None
        if self.route is None:
            self.start()
            if self._done:
                return None
        assert self.route is not None
        o = self.options
        t0 = time.perf_counter()
        # sense
        ground_z = (self.stance.left.z_m + self.stance.right.z_m) / 2
        x, y = self.midpoint_xy
        self.sensor.sense_into(self.map, x, y, self.yaw_rad, ground_z, self.rng)
        look_scans = self._look_around(x, y, ground_z) if self._look_around_pending else 0
        self._stamp_soles()
        t1 = time.perf_counter()
        # subgoal and mid tier
        self.subgoal = self.subgoals.update(self.midpoint_xy)
        sg = (float(self.subgoal.position_xy[0]), float(self.subgoal.position_xy[1]))
        ctg: CostToGo = self.costtogo.compute(self.map, sg, self._region(sg))
        heuristic: Heuristic = ctg if o.footsteps.heuristic == "costtogo" else EuclideanHeuristic(sg)
        t2 = time.perf_counter()
        # low tier: a receding-horizon goal when the subgoal lies beyond the horizon
        fo = o.footsteps
        target, tolerance = sg, (fo.goal_tolerance_m if self.subgoal.is_goal else fo.local_goal_tolerance_m)
        weight = o.footsteps.heuristic_weight
        if math.dist(self.midpoint_xy, sg) > o.footsteps.horizon_m:
            local = descend(ctg.grid(), self.midpoint_xy, o.footsteps.horizon_m, self.map)
            # a local goal at the robot's feet (the sensed frontier is right here) would stop it: then search
            # towards the subgoal itself, greedier, and take the best partial plan
            if local is not None and math.dist(local, self.midpoint_xy) > fo.min_local_goal_distance_m:
                target, tolerance = local, fo.local_goal_tolerance_m
            else:
                weight = o.footsteps.far_heuristic_weight
        seed = self.plan.remainder() if self.plan is not None else None
        plan = self.footsteps.plan(self.map, self.stance, target, heuristic,
                                   budget=fo.budget.scaled(self.monitor.budget_factor), goal_tolerance_m=tolerance,
                                   heuristic_weight=weight, seed=seed)
        t3 = time.perf_counter()
        self.plan = plan
        self.report.expansions += plan.expansions
        # execute the first step
        executed: Foothold | None = None
        poses: list[BipedPose] = []
        if plan.status == PlanStatus.START_INVALID and self.step == 0:
            self._fail("start_invalid")
        elif plan.footholds:
            executed = plan.footholds[0]
            stance_foot = self.stance.right if executed.side == "left" else self.stance.left
            swing_from = self.stance.left if executed.side == "left" else self.stance.right
            poses = self.biped.step_poses(stance_foot, swing_from, executed, self.map, self.frames_per_step)
            self.biped.apply(poses[-1])
            self.stance = self.stance.after(executed)
            self.report.footholds.append(executed.as_list())
            self.step += 1
        self.sim_time_s += o.step_duration_s
        state = "looking around" if look_scans else "longer search" if self.monitor.level >= 1 else "walking"
        # monitor
        if not self._done:
            if math.dist(self.midpoint_xy, self.goal_xy) <= o.footsteps.goal_tolerance_m:
                self.report.reached_goal = True
                self._done = True
                state = "goal reached"
            else:
                state = self._monitor(state)
        if not self._done and self._max_steps is not None and self._cycles_run() >= self._max_steps:
            self._fail("max_steps")
        if self._done and self.report.failure:
            state = f"failed: {self.report.failure}"
        t4 = time.perf_counter()
        self.state = state
        for timer, dt in ((self._timers.sense, t1 - t0), (self._timers.costtogo, t2 - t1),
                          (self._timers.footstep, t3 - t2), (self._timers.cycle, t4 - t0)):
            timer.append(dt)
        record = CycleRecord(
            step=self.step, sim_time_s=round(self.sim_time_s, 3), state=state, status=plan.status.value,
            partial=plan.status != PlanStatus.COMPLETE, plan=[f.as_list() for f in plan.footholds],
            executed=executed.as_list() if executed is not None else None,
            subgoal_xy=[round(sg[0], 3), round(sg[1], 3)], route_index=len(self.report.routes) - 1,
            expansions=plan.expansions,
            swing_lift_m=self.biped.last_lift_m if executed is not None else None, look_around_scans=look_scans)
        self.report.cycles.append(record)
        for observer in self.observers:
            observer(self, record, poses)
        return record

    def _look_around(self, x_m: float, y_m: float, ground_z_m: float) -> int:
        """Pan the head over a full turn from the stance midpoint ``(x_m, y_m)``; returns the extra scans taken."""
        self._look_around_pending = False
        scans = self.sensor.look_around_into(self.map, x_m, y_m, self.yaw_rad, ground_z_m, self.rng)
        offsets = [round(float(a), 4) for a in self.sensor.config.look_around_offsets_rad()]
        self._escalation("look_around", head_yaw_offsets_rad=offsets)
        self.monitor.restart_window()
        return len(scans)

    def _request_look_around(self) -> None:
        """Look around in the next cycle, when the options ask for it after escalations."""
        cfg = self.options.sensor
        self._look_around_pending = cfg.look_around_on_escalation and cfg.look_around_scans > 1

    def _cycles_run(self) -> int:
        return len(self.report.cycles) + 1

    def _monitor(self, state: str) -> str:
        assert self.route is not None
        escalation = self.monitor.record(self.route.cost_to_go_m(self.midpoint_xy))
        if escalation == Escalation.LONGER_SEARCH:
            self._escalation("longer_search", budget_factor=self.options.monitor.longer_search_factor)
            self._request_look_around()
            return "longer search"
        if escalation == Escalation.BLOCK_EDGE:
            u, v = self.route.edge_at(self.midpoint_xy)
            self.routes.block_edge(u, v, self.sim_time_s, reason="no progress", at_xy=self.midpoint_xy)
            self.report.blocked_edges.append([u, v])
            self._escalation("block_edge", edge=[u, v])
            result = self._plan_route()
            self.plan = None
            if isinstance(result, NoRoute):
                self._fail("no_route")
                return state
            self.report.replans += 1
            self._escalation("replan", route=list(result.vertices))
            self._request_look_around()
            return f"replanning: edge {u}-{v} blocked"
        return state

    # -- whole run --------------------------------------------------------------------------------------
    def finish(self) -> RunReport:
        """Fill the report's summary fields (call once the loop has ended or was interrupted)."""
        r = self.report
        r.steps = self.step
        mids = []
        feet = {"left": r.start_footholds[0], "right": r.start_footholds[1]}
        mids.append(((feet["left"][0] + feet["right"][0]) / 2, (feet["left"][1] + feet["right"][1]) / 2))
        for f in r.footholds:
            feet[f[4]] = f
            mids.append(((feet["left"][0] + feet["right"][0]) / 2, (feet["left"][1] + feet["right"][1]) / 2))
        r.path_length_m = round(float(sum(math.dist(a, b) for a, b in zip(mids, mids[1:], strict=False))), 4)
        r.edge_history = [
            {"edge": [b.u, b.v], "blocked_at_s": b.blocked_at_s, "reason": b.reason, "expires_at_s": b.expires_at_s}
            for b in self.routes.block_history]
        self.dynamic.finish(r)  # adds retried_at_s and cleared_at_s
        t = self._timers
        r.timing_ms = {"sense": timing_summary(t.sense), "costtogo": timing_summary(t.costtogo),
                       "footstep": timing_summary(t.footstep), "cycle": timing_summary(t.cycle)}
        r.sim_time_s = round(self.sim_time_s, 3)
        r.wall_time_s = round(time.perf_counter() - self._t_start, 3)
        return r

    def run(self, stop: Callable[[], bool] | None = None) -> RunReport:
        """Cycle until the goal, a failure or ``stop()``; Ctrl-C ends the loop cleanly with a report."""
        try:
            self.start()
            while not self._done:
                if stop is not None and stop():
                    break
                self.cycle()
        except KeyboardInterrupt:
            log.warning("interrupted at step %d; writing the report so far", self.step)
            self.report.failure = self.report.failure or "interrupted"
        return self.finish()

    def close(self) -> None:
        self.scene.close()


def run(world: World, options: RunOptions | None = None, robot: RobotSpec | None = None) -> RunReport:
    """Run ``world`` with ``options`` headless and return the report."""
    ex = Executive(world, options, robot)
    try:
        return ex.run()
    finally:
        ex.close()
