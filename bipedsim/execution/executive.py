"""The step-cycle executive: a loop over named stages, one footstep per cycle.

Each cycle, after the world's due events: perception (raycast scan from the head; a look-around, the head panned
over a full turn, before the first step and after escalations; the cells under the soles) -> subgoal on the route
-> heuristic (cost-to-go from the subgoal on the sensed map) -> footstep search from the current stance, towards a
receding-horizon goal, within the cycle's budget -> step (the first foothold) -> monitor (goal, progress,
escalations). The stages live in :mod:`bipedsim.execution.stages`; what they and the world's events ask of the
run comes back as intents (:mod:`bipedsim.execution.intents`) that :meth:`Executive.apply` carries out, and the
:class:`~bipedsim.execution.recorder.Recorder` builds the report.
"""

from __future__ import annotations

import dataclasses
import logging
from collections.abc import Callable, Iterable
from dataclasses import dataclass

import numpy as np

from bipedsim.execution.dynamic import DynamicWorld
from bipedsim.execution.intents import (
    BlockEdge,
    ChangeGoal,
    Escalate,
    Fail,
    GoalReached,
    Intent,
    LookAround,
    Replan,
    RestartProgressWindow,
)
from bipedsim.execution.options import RunOptions, check_map_window, default_max_steps
from bipedsim.execution.recorder import Recorder
from bipedsim.execution.report import CycleRecord, RunReport
from bipedsim.execution.stages import (
    FootstepSearchStage,
    HeuristicStage,
    MonitorStage,
    PerceptionStage,
    StepStage,
    SubgoalStage,
    subgoal_xy,
)
from bipedsim.execution.stance import initial_stance, stance_yaw_rad
from bipedsim.planning.costtogo import CostToGoPlanner
from bipedsim.planning.footsteps import FootstepPlan, FootstepPlanner
from bipedsim.planning.route import NoRoute, Route, RoutePlanner, Subgoal
from bipedsim.robot.biped import BipedPose, KinematicBiped
from bipedsim.robot.spec import RobotSpec, load_robot
from bipedsim.sensing.raycast import RaycastSensor, SensorConfig
from bipedsim.sensing.tiled_heightmap import TiledHeightMap
from bipedsim.world import World
from bipedsim.world.scene import BuildingScene

log = logging.getLogger(__name__)

#: Called after every cycle with the executive, the cycle's record and the biped poses of its step.
CycleObserver = Callable[["Executive", CycleRecord, list[BipedPose]], None]


@dataclass(frozen=True)
class Stages:
    """The stages of one run, in loop order."""

    perception: PerceptionStage
    subgoal: SubgoalStage
    heuristic: HeuristicStage
    footstep_search: FootstepSearchStage
    step: StepStage
    monitor: MonitorStage


def robot_sensor_config(config: SensorConfig, robot: RobotSpec, biped: KinematicBiped) -> SensorConfig:
    """The sensor settings with the origin of the robot's sensor link (its nominal-stance height and offset).

    A robot that names no ``sensor_link`` keeps ``config``'s ``height_m`` and ``forward_m``.
    """
    if robot.sensor_link is None:
        return config
    forward_m, height_m = biped.sensor_offset_in_stance()
    return dataclasses.replace(config, forward_m=forward_m, height_m=height_m)


class Executive:
    """Runs one world with one set of options.

    Args:
        world: the world to walk through.
        options: every setting of the run.
        robot: the robot description (default: ``options.robot`` loaded).
        frames_per_step: biped poses produced per step for observers (video); 1 = only the landing pose.
        observers: called after every cycle.
        client: a PyBullet client to build the scene in, with visual meshes (e.g. one with a renderer
            attached); None: a new DIRECT client owned by the executive, collision shapes only (videos render
            in their own process and scene).

    Attributes:
        scene, client, map, rng: the run's handles: the PyBullet scene and its client, the sensed height map,
            the random generator of the sensor noise.
        routes, costtogo, footsteps: the tiers' planners (route, cost-to-go, footstep).
        biped: the kinematic biped in the scene.
        stance, route, subgoal, plan: the current stance, route, subgoal and footstep plan.
        step, sim_time_s, state: steps taken, simulated time [s], the state text of the last cycle.
        stages: the loop's stages; dynamic: the world's events and block expiry; recorder: builds ``report``.
    """

    def __init__(self, world: World, options: RunOptions | None = None, robot: RobotSpec | None = None,
                 frames_per_step: int = 1, observers: list[CycleObserver] | None = None,
                 client: int | None = None) -> None:
        self.world = world
        self.options = options or RunOptions()
        o = self.options
        check_map_window(o, world.size_xy)
        self.robot = robot or load_robot(o.robot)
        self.frames_per_step = max(1, frames_per_step)
        self.observers = list(observers or [])
        self.scene = BuildingScene.create(world, client, visuals=client is not None)
        self.client = self.scene.client
        self.rng = np.random.default_rng(o.seed)
        self.map = TiledHeightMap.empty(world.size_xy, o.map_cell_size_m)
        self.biped = KinematicBiped(self.client, self.robot)
        self.sensor = RaycastSensor(self.client, robot_sensor_config(o.sensor, self.robot, self.biped))
        self.costtogo = CostToGoPlanner(self.robot, o.costtogo)
        # the route tier connects only what the body passes: the cost-to-go's inflation
        self.routes = RoutePlanner(world, o.route, body_radius_m=self.costtogo.classifier.body_radius_m)
        self.footsteps = FootstepPlanner(self.robot, o.footsteps)
        self.stages = Stages(
            perception=PerceptionStage(self.sensor, self.robot),
            subgoal=SubgoalStage(o.subgoal, o.sensor.range_m, self.routes.visibility.visible,
                                 self.routes.clear_visibility.visible),
            heuristic=HeuristicStage(self.costtogo, o.footsteps.heuristic, o.footsteps.window_m, world.size_xy),
            footstep_search=FootstepSearchStage(self.footsteps, o.footsteps),
            step=StepStage(self.biped, self.frames_per_step),
            monitor=MonitorStage(o.monitor, o.footsteps.goal_tolerance_m, self.routes.clear_visibility.visible,
                                 o.subgoal.skip_range_m if o.subgoal.method == "vertex" else 0.0))
        self.goal_xy = (float(world.goal.position_xy[0]), float(world.goal.position_xy[1]))
        self.stance = initial_stance(self.client, world, self.robot)
        self.biped.set_stance(self.stance.left, self.stance.right)
        self.route: Route | None = None
        self.subgoal: Subgoal | None = None
        self.plan: FootstepPlan | None = None
        self.step = 0
        self.sim_time_s = 0.0
        self.state = "walking"
        self.recorder = Recorder(world, o, self.goal_xy, self.stance, self.routes.graph)
        self.dynamic = DynamicWorld(world, self.scene, self.routes)
        self._max_steps = o.max_steps
        self._done = False

    # -- state ------------------------------------------------------------------------------------------
    @property
    def report(self) -> RunReport:
        """The report so far (complete once :meth:`finish` has run)."""
        return self.recorder.report

    @property
    def midpoint_xy(self) -> tuple[float, float]:
        """The feet's midpoint [m]."""
        return self.stance.midpoint_xy

    @property
    def yaw_rad(self) -> float:
        """The stance's heading [rad]."""
        return stance_yaw_rad(self.stance)

    @property
    def done(self) -> bool:
        """Whether the run has ended (goal reached or failed)."""
        return self._done

    @property
    def max_steps(self) -> int | None:
        """The step cap now (it grows with every new route when ``options.max_steps`` is None)."""
        return self._max_steps

    # -- intents ----------------------------------------------------------------------------------------
    def apply(self, intents: Iterable[Intent]) -> None:
        """Carry out ``intents`` in order; those after the run has ended are dropped."""
        for intent in intents:
            if self._done:
                return
            match intent:
                case Escalate(kind=kind, data=data):
                    self.recorder.escalation(kind, data, self.step, self.sim_time_s)
                case ChangeGoal(goal_xy=goal_xy):
                    self.goal_xy = goal_xy
                    self.recorder.goal(goal_xy)
                case BlockEdge(u=u, v=v, at_xy=at_xy, reason=reason):
                    self._block(u, v, at_xy, reason)
                case Replan(why=why):
                    self._replan(why)
                case LookAround():
                    self.stages.perception.request_look_around()
                case RestartProgressWindow():
                    self.stages.monitor.restart_window()
                case GoalReached():
                    self.recorder.reached_goal()
                    self._done = True
                case Fail(reason=reason):
                    self._fail(reason)

    def _block(self, u: str, v: str, at_xy: tuple[float, float] | None, reason: str) -> None:
        """Block the route edge ``u -> v`` the robot made no progress along, or, where the route planner cannot
        block it (an edge to a pseudo-vertex leaves nothing to block when the robot already stands at its end or
        the block's stretch is too short to reach past the robot), the first later edge of the route it can
        block, so that the replan still changes the route. With none left the run ends ``no_progress``."""
        edge = self._blockable_edge(u, v, at_xy)
        if edge is None:
            log.info("no progress along (%s, %s) and no edge of the route left to block", u, v)
            self._fail("no_progress")
            return
        a, b, where = edge
        self.routes.block_edge(a, b, self.sim_time_s, reason=reason, at_xy=where)
        self.recorder.blocked_edge(a, b)
        data: dict[str, object] = {"edge": [a, b]}
        if (a, b) != (u, v):
            data["instead_of"] = [u, v]
            log.info("edge (%s, %s) cannot be blocked from where the robot stands: blocked (%s, %s) instead", u, v,
                     a, b)
        self.recorder.escalation("block_edge", data, self.step, self.sim_time_s)

    def _blockable_edge(self, u: str, v: str, at_xy: tuple[float, float] | None
                        ) -> tuple[str, str, tuple[float, float] | None] | None:
        """The edge to block for no progress along ``u -> v`` (see :meth:`_block`) and the robot position to
        block it with (None for a later edge: only that edge, or the floor from its first vertex on)."""
        if self.routes.can_block(u, v, at_xy):
            return u, v, at_xy
        verts = list(self.route.vertices) if self.route is not None else []
        later = [i + 1 for i in range(len(verts) - 1) if (verts[i], verts[i + 1]) == (u, v)]
        for j in range(later[0] if later else len(verts), len(verts) - 1):
            if self.routes.can_block(verts[j], verts[j + 1]):
                return verts[j], verts[j + 1], None
        return None

    def _plan_route(self) -> Route | NoRoute:
        result = self.routes.plan(self.midpoint_xy, self.goal_xy, self.sim_time_s)
        if isinstance(result, Route):
            self.route = result
            self.recorder.route(result)
            self.stages.subgoal.reset(result)
            self.stages.monitor.reset()
            if self.options.max_steps is None:
                # the cap grows with every new route: the steps so far plus what the new route may need
                needed = self.recorder.cycles_recorded + default_max_steps(result.length_m)
                self._max_steps = needed if self._max_steps is None else max(self._max_steps, needed)
        return result

    def _replan(self, why: str | None) -> None:
        if self.route is None:
            return  # the first route is planned by start(), towards the current goal
        result = self._plan_route()
        self.plan = None
        if isinstance(result, NoRoute):
            self._fail("no_route")
            return
        self.recorder.replanned()
        data: dict[str, object] = {"route": list(result.vertices)}
        if why is not None:
            data["why"] = why
        self.recorder.escalation("replan", data, self.step, self.sim_time_s)

    def _fail(self, reason: str) -> None:
        self.recorder.failed(reason)
        self.state = f"failed: {reason}"
        self._done = True
        log.info("run ends at step %d: %s", self.step, reason)

    # -- the cycle --------------------------------------------------------------------------------------
    def start(self) -> None:
        """Plan the first route (or end the run with ``no_route``, or with ``start_invalid`` / ``goal_invalid``
        when the body cannot reach the goal from the start: recorded as an escalation with the narrowest width
        and where it is)."""
        if self.route is not None or self._done:
            return
        problem = self.routes.endpoint_problem(self.midpoint_xy, self.goal_xy, self.robot.body_clearance_height_m)
        if problem is not None:
            log.warning("%s", problem.message)
            self.recorder.escalation(problem.failure, problem.to_dict(), self.step, self.sim_time_s)
            self._fail(problem.failure)
            return
        if isinstance(self._plan_route(), NoRoute):
            self._fail("no_route")

    def cycle(self) -> CycleRecord | None:
        """Run one step cycle; returns its record, or None when the run has ended."""
        if self._done:
            return None
        update = self.dynamic.before_cycle(self.sim_time_s, self.midpoint_xy, self.route is not None)
        self.recorder.events(update.applied)
        self.apply(update.intents)
        if self.route is None:
            self.start()
        if self._done:
            return None
        assert self.route is not None
        s, rec = self.stages, self.recorder
        with rec.timed("cycle"):
            with rec.timed("perception"):
                sensed = s.perception(self.map, self.stance, self.rng)
                self.apply(sensed.intents)
            with rec.timed("subgoal"):
                self.subgoal = s.subgoal(self.midpoint_xy)
                sg = subgoal_xy(self.subgoal)
            with rec.timed("heuristic"):
                h = s.heuristic(self.map, self.midpoint_xy, sg)
            with rec.timed("footstep_search"):
                search = s.footstep_search(self.map, self.stance, sg, self.subgoal.is_goal, h.costtogo.grid(),
                                           h.heuristic, s.monitor.budget_factor, self.plan)
                self.plan = plan = search.plan
                rec.searched(plan)
            with rec.timed("step"):
                stepped = s.step(plan, self.stance, self.map, self.step)
                self.apply(stepped.intents)
                if stepped.executed is not None:
                    self.stance = stepped.stance
                    rec.stepped(stepped.executed)
                    self.step += 1
                self.sim_time_s += self.options.step_duration_s
            with rec.timed("monitor"):
                state = "walking"
                if not self._done:
                    judged = s.monitor(self.midpoint_xy, self.goal_xy, self.route, sensed.look_around_scans > 0)
                    state = judged.state
                    self.apply(judged.intents)
                if not self._done and self._max_steps is not None and rec.cycles_recorded + 1 >= self._max_steps:
                    self._fail("max_steps")
                if self._done and self.report.failure:
                    state = f"failed: {self.report.failure}"
        self.state = state
        record = rec.cycle(step=self.step, sim_time_s=self.sim_time_s, state=state, plan=plan,
                           executed=stepped.executed, subgoal_xy=sg, swing_lift_m=stepped.swing_lift_m,
                           look_around_scans=sensed.look_around_scans)
        for observer in self.observers:
            observer(self, record, stepped.poses)
        return record

    # -- whole run --------------------------------------------------------------------------------------
    def finish(self) -> RunReport:
        """Fill the report's summary fields (call once the loop has ended or was interrupted)."""
        edge_history = self.dynamic.edge_history(self.sim_time_s, self.midpoint_xy)
        return self.recorder.finish(steps=self.step, sim_time_s=self.sim_time_s, edge_history=edge_history)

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

    def release(self) -> None:
        """Free the walk's working memory once the run's outputs have taken what they need from it.

        PyBullet is disconnected and the working state is deleted (reading it then raises AttributeError): the
        planners and their caches (the cost-to-go layer of a long walk holds hundreds of MB), the stages, the
        event player, the sensor, the biped, the sensed map and the current route, subgoal and plan. Kept: the
        world, options, robot, report, recorder, goal, stance and counters. The executive cannot cycle again;
        :meth:`close` may still be called.
        """
        self.scene.close()
        for name in RELEASED_STATE:
            self.__dict__.pop(name, None)

    def close(self) -> None:
        self.scene.close()


#: What :meth:`Executive.release` deletes: the state only the walk itself needs.
RELEASED_STATE = ("costtogo", "footsteps", "routes", "stages", "dynamic", "sensor", "biped", "map", "route",
                  "subgoal", "plan")


def run(world: World, options: RunOptions | None = None, robot: RobotSpec | None = None,
        observers: list[CycleObserver] | None = None) -> RunReport:
    """Run ``world`` with ``options`` headless and return the report.

    ``observers`` are called after every cycle (see :data:`CycleObserver`), e.g. a
    :class:`bipedsim.RerunLog` that records the run for the Rerun viewer.
    """
    ex = Executive(world, options, robot, observers=observers)
    try:
        return ex.run()
    finally:
        ex.close()
