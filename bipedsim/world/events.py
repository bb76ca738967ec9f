"""World events: obstacles that appear, vanish or move, and goals that jump, at given simulated times.

A world's ``events:`` list is parsed into frozen event dataclasses (validated: known ids, times not negative,
one kind per event). An :class:`EventPlayer` applies the events whose time the simulation has reached to a
:class:`~bipedsim.world.scene.BuildingScene`; the robot learns of obstacle changes only by sensing them. Goal
events change nothing in the scene: the player returns them and the executive replaces its goal.

A removed obstacle's body is moved far below the floor (PyBullet leaks memory when bodies are removed).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING, Any

from bipedsim.specio import SpecReader, join
from bipedsim.world.building import obstacle_pose
from bipedsim.world.spec import Obstacle, Pose2D

if TYPE_CHECKING:
    from bipedsim.world.scene import BuildingScene

log = logging.getLogger(__name__)

#: Where removed obstacles are parked (far below the floor, out of every ray's reach) [m].
PARKED_Z_M = -50.0

EVENT_KEYS = ("at", "add", "id", "remove", "move", "to", "yaw", "goal")
EVENT_KINDS = ("add", "remove", "move", "goal")


@dataclass(frozen=True)
class AddObstacle:
    """An obstacle appears at ``at_s`` [s]; its ``id`` lets later events remove or move it."""

    at_s: float
    obstacle: Obstacle
    kind: str = "add"

    def as_dict(self) -> dict[str, Any]:
        o = self.obstacle
        return {"id": o.id, "shape": o.shape, "center_xy": list(o.center_xy), "size_xyz": list(o.size_xyz),
                "yaw_rad": o.yaw_rad}


@dataclass(frozen=True)
class RemoveObstacle:
    """The obstacle ``id`` vanishes at ``at_s`` [s]."""

    at_s: float
    id: str
    kind: str = "remove"

    def as_dict(self) -> dict[str, Any]:
        return {"id": self.id}


@dataclass(frozen=True)
class MoveObstacle:
    """The obstacle ``id`` jumps to centre ``to_xy`` [m] and ``yaw_rad`` at ``at_s`` [s]."""

    at_s: float
    id: str
    to_xy: tuple[float, float]
    yaw_rad: float = 0.0
    kind: str = "move"

    def as_dict(self) -> dict[str, Any]:
        return {"id": self.id, "to_xy": list(self.to_xy), "yaw_rad": self.yaw_rad}


@dataclass(frozen=True)
class GoalChange:
    """The goal becomes ``goal`` at ``at_s`` [s]."""

    at_s: float
    goal: Pose2D
    kind: str = "goal"

    def as_dict(self) -> dict[str, Any]:
        return {"goal_xy": list(self.goal.position_xy)}


WorldEvent = AddObstacle | RemoveObstacle | MoveObstacle | GoalChange


@dataclass(frozen=True)
class AppliedEvent:
    """An event and the simulated time it was applied at (the first cycle at or after its time) [s]."""

    event: WorldEvent
    applied_at_s: float

    def to_json(self) -> dict[str, Any]:
        """``{at_s, applied_at_s, kind, ...}`` for the run report."""
        return {"at_s": self.event.at_s, "applied_at_s": round(self.applied_at_s, 3), "kind": self.event.kind,
                **self.event.as_dict()}


def parse_events(r: SpecReader, value: Any, obstacles: tuple[Obstacle, ...],
                 size_xy: tuple[float, ...]) -> tuple[WorldEvent, ...]:
    """Validate a world's ``events`` list (in file order; applied in time order, ties in file order).

    Raises:
        WorldSpecError: a negative time, an unknown kind or key, or an id that names no obstacle present
            at that time (the message names file, key and line).
    """
    from bipedsim.world.spec import _obstacle, _pose, _xy

    events: list[tuple[WorldEvent, str]] = []
    for i, e in enumerate(r.sequence(value or [], "events")):
        key = join("events", i)
        m = r.mapping(e, key, EVENT_KEYS)
        at = r.number(r.require(m, "at", key), join(key, "at"), nonneg=True)
        kinds = [k for k in EVENT_KINDS if k in m]
        if len(kinds) != 1:
            r.fail(key, f"needs exactly one of {', '.join(EVENT_KINDS)} (got {', '.join(kinds) or 'none'})")
        kind = kinds[0]
        allowed = {"add": ("at", "add", "id"), "remove": ("at", "remove"), "move": ("at", "move", "to", "yaw"),
                   "goal": ("at", "goal")}[kind]
        for k in m:
            if k not in allowed:
                r.fail(join(key, str(k)), f"not a key of a {kind} event (expected: {', '.join(allowed)})")
        event: WorldEvent
        if kind == "add":
            ob = _obstacle(r, m["add"], join(key, "add"))
            add_map = m["add"]
            if "id" in m and isinstance(add_map, dict) and "id" in add_map:
                r.fail(join(key, "id"), "give the id once: beside add or inside it")
            if "id" in m:
                ob = replace(ob, id=r.string(m["id"], join(key, "id")))
            event = AddObstacle(at, ob)
        elif kind == "remove":
            event = RemoveObstacle(at, r.string(m["remove"], join(key, "remove")))
        elif kind == "move":
            to = _xy(r.vector(r.require(m, "to", key), join(key, "to"), 2))
            event = MoveObstacle(at, r.string(m["move"], join(key, "move")), to,
                                 r.number(m.get("yaw", 0.0), join(key, "yaw")))
        else:
            event = GoalChange(at, _pose(r, m["goal"], join(key, "goal"), size_xy))
        events.append((event, key))
    present = {o.id for o in obstacles if o.id is not None}
    for event, key in sorted(events, key=lambda ek: ek[0].at_s):
        if isinstance(event, AddObstacle) and event.obstacle.id is not None:
            if event.obstacle.id in present:
                r.fail(join(key, "id"), f"obstacle id {event.obstacle.id!r} is already present at {event.at_s:g} s")
            present.add(event.obstacle.id)
        elif isinstance(event, RemoveObstacle | MoveObstacle):
            if event.id not in present:
                known = ", ".join(sorted(present)) or "none"
                r.fail(join(key, event.kind), f"unknown obstacle id {event.id!r} at {event.at_s:g} s "
                                              f"(present then: {known})")
            if isinstance(event, RemoveObstacle):
                present.discard(event.id)
    return tuple(e for e, _ in events)


class EventPlayer:
    """Applies world events to a scene as simulated time passes.

    Args:
        events: the world's events (any order; applied by time, ties in the given order).
        scene: the PyBullet scene they change.

    Attributes:
        obstacles: the obstacles with an id as they stand now (moved ones at their new pose; removed ones gone).
        applied: every event applied so far, in order.
    """

    def __init__(self, events: tuple[WorldEvent, ...], scene: BuildingScene) -> None:
        self.scene = scene
        self._pending = sorted(events, key=lambda e: e.at_s)
        self.obstacles: dict[str, Obstacle] = {o.id: o for o in scene.world.obstacles if o.id is not None}
        self.applied: list[AppliedEvent] = []

    @property
    def pending(self) -> tuple[WorldEvent, ...]:
        """Events not applied yet, in time order."""
        return tuple(self._pending)

    def apply_due(self, now_s: float) -> list[AppliedEvent]:
        """Apply every pending event with ``at_s <= now_s``; returns them in the order applied."""
        out: list[AppliedEvent] = []
        while self._pending and self._pending[0].at_s <= now_s + 1e-9:
            event = self._pending.pop(0)
            self._apply(event)
            applied = AppliedEvent(event, now_s)
            self.applied.append(applied)
            out.append(applied)
            log.info("%.1f s: world event %s %s (due %.1f s)", now_s, event.kind, event.as_dict(), event.at_s)
        return out

    def _apply(self, event: WorldEvent) -> None:
        scene = self.scene
        if isinstance(event, AddObstacle):
            scene.add_obstacle(event.obstacle)
            if event.obstacle.id is not None:
                self.obstacles[event.obstacle.id] = event.obstacle
        elif isinstance(event, RemoveObstacle):
            body = scene.obstacle_ids[event.id]
            x, y = self.obstacles[event.id].center_xy
            scene.move_body(body, (x, y, PARKED_Z_M), 0.0)
            del self.obstacles[event.id]
        elif isinstance(event, MoveObstacle):
            moved = replace(self.obstacles[event.id], center_xy=event.to_xy, yaw_rad=event.yaw_rad)
            position, yaw = obstacle_pose(moved)
            scene.move_body(scene.obstacle_ids[event.id], position, yaw)
            self.obstacles[event.id] = moved


def footprint_contains(obstacle: Obstacle, x_m: float, y_m: float, margin_m: float = 0.0) -> bool:
    """Whether the point lies on the obstacle's footprint grown by ``margin_m`` [m]."""
    dx, dy = x_m - obstacle.center_xy[0], y_m - obstacle.center_xy[1]
    if obstacle.shape == "cylinder":
        return math.hypot(dx, dy) <= obstacle.radius_m + margin_m
    c, s = math.cos(obstacle.yaw_rad), math.sin(obstacle.yaw_rad)
    u, v = c * dx + s * dy, -s * dx + c * dy
    return abs(u) <= obstacle.size_xyz[0] / 2 + margin_m and abs(v) <= obstacle.size_xyz[1] / 2 + margin_m
