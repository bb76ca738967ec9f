"""What a video frame shows besides the building and the robot, as visual-only PyBullet bodies.

Overlay bodies have a visual shape and no collision shape, so raycasts (the robot's sensor) never hit them.
They are created once, kept in pools and moved: ``removeBody`` does not free shapes in PyBullet. A body not
needed in a frame is parked out of sight below the floor. Colours are changed only when they differ.

Meaning of the overlays:
    * current footstep plan: foot-sized flat boxes, left blue, right red; a partial plan (the search ran out
      of time before reaching the subgoal) in pale shades of the same colours;
    * executed footholds: darker blue/red;
    * route graph edges: thin grey strips with small grey discs at the vertices;
    * current route: wider green strips;
    * blocked edges (removed from the graph after a blockage): red strips;
    * current subgoal: a gold pole with a ball on top;
    * the sensor's rays: thin pale-yellow rods from the sensor to where a sample of the last scan's rays hit.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import pybullet as p

from bipedsim.errors import OptionsError
from bipedsim.render import style

log = logging.getLogger(__name__)

RGBA = tuple[float, float, float, float]
#: One foothold: (x [m], y [m], z of the sole [m], yaw [rad], side "left" or "right").
Foothold = tuple[float, float, float, float, str]
XY = tuple[float, float]
XYZ = tuple[float, float, float]

#: Unused overlay bodies wait here, under the floor slab.
PARK_XYZ = (0.0, 0.0, -50.0)
SIDES = ("left", "right")


@dataclass(frozen=True)
class OverlayState:
    """Exactly what one video frame shows, besides the building and the posed robot.

    Attributes:
        plan_footholds: the current footstep plan, in order.
        plan_partial: whether that plan is a best partial plan (drawn in pale shades).
        executed_footholds: footholds already stepped on.
        graph_vertices: route-graph vertex positions by name (include any start/goal vertices the route uses).
        graph_edges: route-graph edges as vertex-name pairs.
        route: vertex names of the current route, in order.
        blocked_edges: edges found blocked (drawn red, whether or not still in ``graph_edges``).
        subgoal_xy: the current subgoal, or None.
        robot_xy: the robot's base position (for the cameras) [m].
        robot_yaw_rad: the robot's heading [rad].
        robot_z_m: height of the robot's base above the floor [m] (for the follow camera on stairs).
        hud_text: the heads-up line drawn on the frame (empty: none).
        rays: ``(sensor position, hit point)`` of a sample of the last scan's rays, world frame [m].
    """

    plan_footholds: tuple[Foothold, ...] = ()
    plan_partial: bool = False
    executed_footholds: tuple[Foothold, ...] = ()
    graph_vertices: Mapping[str, XY] = field(default_factory=dict)
    graph_edges: tuple[tuple[str, str], ...] = ()
    route: tuple[str, ...] = ()
    blocked_edges: tuple[tuple[str, str], ...] = ()
    subgoal_xy: XY | None = None
    robot_xy: XY = (0.0, 0.0)
    robot_yaw_rad: float = 0.0
    robot_z_m: float = 0.0
    hud_text: str = ""
    rays: tuple[tuple[XYZ, XYZ], ...] = ()

    def __post_init__(self) -> None:
        for name in ("plan_footholds", "executed_footholds"):
            for i, f in enumerate(getattr(self, name)):
                if len(f) != 5 or f[4] not in SIDES:
                    raise OptionsError(f"{name}[{i}] = {f!r} is not (x, y, z, yaw, 'left'|'right')")
        names = set(self.graph_vertices)
        for name in ("graph_edges", "blocked_edges"):
            for a, b in getattr(self, name):
                if a not in names or b not in names:
                    raise OptionsError(f"{name}: edge {a}-{b} names a vertex not in graph_vertices")
        for v in self.route:
            if v not in names:
                raise OptionsError(f"route vertex {v!r} is not in graph_vertices")

    def route_edges(self) -> list[tuple[str, str]]:
        """Consecutive vertex pairs of the route."""
        return list(zip(self.route[:-1], self.route[1:], strict=True))


@dataclass(frozen=True)
class OverlayStyle:
    """Sizes [m] and RGBA colours of the overlays."""

    foot_length_m: float = 0.22
    foot_width_m: float = 0.11
    foot_thickness_m: float = 0.006
    edge_width_m: float = 0.08
    route_width_m: float = 0.18
    blocked_width_m: float = 0.22
    vertex_radius_m: float = 0.12
    subgoal_height_m: float = 1.3
    ray_radius_m: float = 0.01
    left: RGBA = style.rgba(style.LEFT)
    right: RGBA = style.rgba(style.RIGHT)
    left_partial: RGBA = style.rgba(style.LEFT_PARTIAL)
    right_partial: RGBA = style.rgba(style.RIGHT_PARTIAL)
    left_executed: RGBA = style.rgba(style.LEFT_EXECUTED)
    right_executed: RGBA = style.rgba(style.RIGHT_EXECUTED)
    edge: RGBA = style.rgba(style.GRAPH)
    route: RGBA = style.rgba(style.ROUTE)
    blocked: RGBA = style.rgba(style.BLOCKED)
    subgoal: RGBA = style.rgba(style.SUBGOAL)
    ray: RGBA = style.rgba(style.RAY)

    def __post_init__(self) -> None:
        sizes = (self.foot_length_m, self.foot_width_m, self.foot_thickness_m, self.edge_width_m,
                 self.route_width_m, self.blocked_width_m, self.vertex_radius_m, self.subgoal_height_m,
                 self.ray_radius_m)
        if min(sizes) <= 0:
            raise OptionsError("overlay sizes must be positive")


def _quat_yaw(yaw_rad: float) -> tuple[float, float, float, float]:
    return (0.0, 0.0, math.sin(yaw_rad / 2), math.cos(yaw_rad / 2))


class _Body:
    """One pooled visual-only body, remembering its pose and colour to skip redundant PyBullet calls."""

    __slots__ = ("client", "body", "pose", "rgba")

    def __init__(self, client: int, visual: int, rgba: RGBA) -> None:
        self.client = client
        self.body = p.createMultiBody(baseMass=0, baseCollisionShapeIndex=-1, baseVisualShapeIndex=visual,
                                      basePosition=PARK_XYZ, physicsClientId=client)
        self.pose: tuple[float, float, float, float] | None = (*PARK_XYZ, 0.0)
        self.rgba = rgba

    def place(self, x: float, y: float, z: float, yaw_rad: float, rgba: RGBA) -> None:
        pose = (round(x, 4), round(y, 4), round(z, 4), round(yaw_rad, 4))
        if pose != self.pose:
            p.resetBasePositionAndOrientation(self.body, (x, y, z), _quat_yaw(yaw_rad), physicsClientId=self.client)
            self.pose = pose
        if rgba != self.rgba:
            p.changeVisualShape(self.body, -1, rgbaColor=rgba, physicsClientId=self.client)
            self.rgba = rgba

    def park(self) -> None:
        if self.pose != (*PARK_XYZ, 0.0):
            p.resetBasePositionAndOrientation(self.body, PARK_XYZ, (0, 0, 0, 1), physicsClientId=self.client)
            self.pose = (*PARK_XYZ, 0.0)


class _Pool:
    """Identical visual-only bodies of one shape; grows on demand, never shrinks."""

    def __init__(self, client: int, visual: int, rgba: RGBA) -> None:
        self.client = client
        self.visual = visual
        self.rgba = rgba
        self.bodies: list[_Body] = []

    def show(self, poses: list[tuple[float, float, float, float, RGBA]]) -> None:
        while len(self.bodies) < len(poses):
            self.bodies.append(_Body(self.client, self.visual, self.rgba))
        for body, (x, y, z, yaw, rgba) in zip(self.bodies, poses, strict=False):
            body.place(x, y, z, yaw, rgba)
        for body in self.bodies[len(poses):]:
            body.park()


class _Segments:
    """Flat strips between two points, one body per distinct segment (kept, parked when not shown)."""

    def __init__(self, client: int, width_m: float, thickness_m: float = 0.004) -> None:
        self.client = client
        self.width_m = width_m
        self.thickness_m = thickness_m
        self.bodies: dict[tuple[float, float, float, float], _Body] = {}
        self._shapes: dict[float, int] = {}

    def _visual(self, length_m: float) -> int:
        key = round(length_m, 2)
        if key not in self._shapes:
            self._shapes[key] = p.createVisualShape(
                p.GEOM_BOX, halfExtents=(key / 2, self.width_m / 2, self.thickness_m / 2),
                rgbaColor=(1, 1, 1, 1), physicsClientId=self.client)
        return self._shapes[key]

    def show(self, segments: list[tuple[XY, XY]], z_m: float, rgba: RGBA) -> None:
        wanted: dict[tuple[float, float, float, float], tuple[XY, XY]] = {}
        for a, b in segments:
            key = (round(a[0], 3), round(a[1], 3), round(b[0], 3), round(b[1], 3))
            if key[2:] + key[:2] not in wanted:
                wanted[key] = (a, b)
        for key, shown in self.bodies.items():
            if key not in wanted:
                shown.park()
        for key, (a, b) in wanted.items():
            length = math.hypot(b[0] - a[0], b[1] - a[1])
            if length < 1e-3:
                continue
            body = self.bodies.get(key)
            if body is None:
                body = self.bodies[key] = _Body(self.client, self._visual(length + self.width_m), (1, 1, 1, 1))
            body.place((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, z_m, math.atan2(b[1] - a[1], b[0] - a[0]), rgba)


def _quat_z_to(d: tuple[float, float, float]) -> tuple[float, float, float, float]:
    """The rotation taking +z onto the unit vector ``d``."""
    ax, ay = -d[1], d[0]  # +z cross d
    n = math.hypot(ax, ay)
    if n < 1e-9:
        return (0.0, 0.0, 0.0, 1.0) if d[2] > 0 else (1.0, 0.0, 0.0, 0.0)
    half = math.acos(max(-1.0, min(1.0, d[2]))) / 2
    return (ax / n * math.sin(half), ay / n * math.sin(half), 0.0, math.cos(half))


#: Rod lengths are rounded to this [m] so that a few visual shapes serve every ray.
ROD_LENGTH_STEP_M = 0.05


class _Rods:
    """Thin rods between 3-D points, pooled by length (rounded to :data:`ROD_LENGTH_STEP_M`)."""

    def __init__(self, client: int, radius_m: float, rgba: RGBA) -> None:
        self.client = client
        self.radius_m = radius_m
        self.rgba = rgba
        self.shown: dict[float, list[int]] = {}  # length key -> body ids (the first ``used`` ones placed)
        self.used: dict[float, int] = {}

    def show(self, rods: tuple[tuple[XYZ, XYZ], ...]) -> None:
        placed: dict[float, int] = {}
        for a, b in rods:
            d = (b[0] - a[0], b[1] - a[1], b[2] - a[2])
            length = math.sqrt(d[0] ** 2 + d[1] ** 2 + d[2] ** 2)
            if length < ROD_LENGTH_STEP_M:
                continue
            key = round(length / ROD_LENGTH_STEP_M) * ROD_LENGTH_STEP_M
            i = placed.get(key, 0)
            bodies = self.shown.setdefault(key, [])
            if i == len(bodies):
                visual = p.createVisualShape(p.GEOM_CYLINDER, radius=self.radius_m, length=key,
                                             rgbaColor=self.rgba, physicsClientId=self.client)
                bodies.append(p.createMultiBody(baseMass=0, baseCollisionShapeIndex=-1, baseVisualShapeIndex=visual,
                                                basePosition=PARK_XYZ, physicsClientId=self.client))
            unit = (d[0] / length, d[1] / length, d[2] / length)
            mid = tuple(a[k] + unit[k] * key / 2 for k in range(3))  # drawn from the sensor, its length rounded
            p.resetBasePositionAndOrientation(bodies[i], mid, _quat_z_to(unit), physicsClientId=self.client)
            placed[key] = i + 1
        for key, bodies in self.shown.items():
            for body in bodies[placed.get(key, 0):self.used.get(key, 0)]:
                p.resetBasePositionAndOrientation(body, PARK_XYZ, (0, 0, 0, 1), physicsClientId=self.client)
        self.used = placed

    def body_ids(self) -> list[int]:
        return [b for bodies in self.shown.values() for b in bodies]


class Overlays:
    """The overlay bodies of one PyBullet client, updated from an :class:`OverlayState` per frame.

    Args:
        client: the PyBullet client id.
        style: sizes and colours.
        floor_z_m: height the graph strips are drawn at (just above it).
    """

    def __init__(self, client: int, style: OverlayStyle | None = None, floor_z_m: float = 0.0) -> None:
        self.client = client
        self.style = s = style or OverlayStyle()
        self.floor_z_m = floor_z_m
        foot = p.createVisualShape(p.GEOM_BOX, halfExtents=(s.foot_length_m / 2, s.foot_width_m / 2,
                                                            s.foot_thickness_m / 2),
                                   rgbaColor=s.left, physicsClientId=client)
        disc = p.createVisualShape(p.GEOM_CYLINDER, radius=s.vertex_radius_m, length=0.006,
                                   rgbaColor=s.edge, physicsClientId=client)
        pole = p.createVisualShape(p.GEOM_CYLINDER, radius=0.025, length=s.subgoal_height_m,
                                   rgbaColor=s.subgoal, physicsClientId=client)
        ball = p.createVisualShape(p.GEOM_SPHERE, radius=0.13, rgbaColor=s.subgoal, physicsClientId=client)
        ring = p.createVisualShape(p.GEOM_CYLINDER, radius=0.25, length=0.008, rgbaColor=s.subgoal,
                                   physicsClientId=client)
        self.plan = _Pool(client, foot, s.left)
        self.executed = _Pool(client, foot, s.left)
        self.vertices = _Pool(client, disc, s.edge)
        self.subgoal = [_Pool(client, shape, s.subgoal) for shape in (pole, ball, ring)]
        self.edges = _Segments(client, s.edge_width_m)
        self.route = _Segments(client, s.route_width_m)
        self.blocked = _Segments(client, s.blocked_width_m)
        self.rays = _Rods(client, s.ray_radius_m, s.ray)

    def body_ids(self) -> list[int]:
        """Every overlay body created so far."""
        pools = [self.plan, self.executed, self.vertices, *self.subgoal]
        ids = [b.body for pool in pools for b in pool.bodies]
        ids += self.rays.body_ids()
        return ids + [b.body for seg in (self.edges, self.route, self.blocked) for b in seg.bodies.values()]

    def _foot_color(self, side: str, kind: str) -> RGBA:
        s = self.style
        if kind == "executed":
            return s.left_executed if side == "left" else s.right_executed
        if kind == "partial":
            return s.left_partial if side == "left" else s.right_partial
        return s.left if side == "left" else s.right

    def apply(self, state: OverlayState) -> None:
        """Pose and colour every overlay body to show ``state``."""
        s = self.style
        t = s.foot_thickness_m
        kind = "partial" if state.plan_partial else "plan"
        self.plan.show([(x, y, z + 2.5 * t, yaw, self._foot_color(side, kind))
                        for x, y, z, yaw, side in state.plan_footholds])
        self.executed.show([(x, y, z + t, yaw, self._foot_color(side, "executed"))
                            for x, y, z, yaw, side in state.executed_footholds])
        v = state.graph_vertices
        z0 = self.floor_z_m
        self.vertices.show([(x, y, z0 + 0.004, 0.0, s.edge) for x, y in v.values()])
        self.edges.show([(v[a], v[b]) for a, b in state.graph_edges], z0 + 0.003, s.edge)
        self.route.show([(v[a], v[b]) for a, b in state.route_edges()], z0 + 0.006, s.route)
        self.blocked.show([(v[a], v[b]) for a, b in state.blocked_edges], z0 + 0.009, s.blocked)
        self.rays.show(state.rays)
        pole, ball, ring = self.subgoal
        if state.subgoal_xy is None:
            for pool in self.subgoal:
                pool.show([])
        else:
            gx, gy = state.subgoal_xy
            h = s.subgoal_height_m
            pole.show([(gx, gy, z0 + h / 2, 0.0, s.subgoal)])
            ball.show([(gx, gy, z0 + h, 0.0, s.subgoal)])
            ring.show([(gx, gy, z0 + 0.012, 0.0, s.subgoal)])
