"""Playing world events on a PyBullet scene as simulated time passes.

An :class:`EventPlayer` applies the events whose time the simulation has reached to a
:class:`~bipedsim.world.scene.BuildingScene`; the robot learns of obstacle changes only by sensing them. Goal
events change nothing in the scene: the player returns them and the executive replaces its goal.

A removed obstacle's body is moved far below the floor (PyBullet leaks memory when bodies are removed).
"""

from __future__ import annotations

import logging
from dataclasses import replace
from typing import TYPE_CHECKING

from bipedsim.world.building import obstacle_pose
from bipedsim.world.model import AddObstacle, AppliedEvent, MoveObstacle, Obstacle, RemoveObstacle, WorldEvent

if TYPE_CHECKING:
    from bipedsim.world.scene import BuildingScene

log = logging.getLogger(__name__)

#: Where removed obstacles are parked (far below the floor, out of every ray's reach) [m].
PARKED_Z_M = -50.0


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
