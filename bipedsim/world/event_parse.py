"""Parsing a world's ``events:`` list into the event model (:mod:`bipedsim.world.model`).

Each event has a time ``at`` [s] and exactly one kind: ``add`` (an obstacle mapping, with an optional ``id``
beside it), ``remove: ID``, ``move: ID`` with ``to: [x, y]`` and ``yaw``, or ``goal`` (a pose). Ids must name an
obstacle present at that time (a world obstacle or one added earlier, not removed since).
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from bipedsim.specio import SpecReader, join
from bipedsim.world.element_parse import as_xy, parse_obstacle, parse_pose
from bipedsim.world.model import AddObstacle, GoalChange, MoveObstacle, Obstacle, RemoveObstacle, WorldEvent

EVENT_KEYS = ("at", "add", "id", "remove", "move", "to", "yaw", "goal")
EVENT_KINDS = ("add", "remove", "move", "goal")

#: The keys each kind of event takes.
KIND_KEYS: dict[str, tuple[str, ...]] = {
    "add": ("at", "add", "id"), "remove": ("at", "remove"), "move": ("at", "move", "to", "yaw"), "goal": ("at", "goal"),
}


def parse_events(r: SpecReader, value: Any, obstacles: tuple[Obstacle, ...],
                 size_xy: tuple[float, ...]) -> tuple[WorldEvent, ...]:
    """Validate a world's ``events`` list (in file order; applied in time order, ties in file order).

    Args:
        r: the world document's reader.
        value: the raw ``events`` value (a list, or None for none).
        obstacles: the world's obstacles (those with an id may be removed or moved).
        size_xy: the floor's extent [m] (goal events must lie on it).

    Raises:
        WorldSpecError: a negative time, an unknown kind or key, or an id that names no obstacle present
            at that time (the message names file, key and line).
    """
    events: list[tuple[WorldEvent, str]] = []
    for i, e in enumerate(r.sequence(value or [], "events")):
        key = join("events", i)
        m = r.mapping(e, key, EVENT_KEYS)
        at = r.number(r.require(m, "at", key), join(key, "at"), nonneg=True)
        kinds = [k for k in EVENT_KINDS if k in m]
        if len(kinds) != 1:
            r.fail(key, f"needs exactly one of {', '.join(EVENT_KINDS)} (got {', '.join(kinds) or 'none'})")
        kind = kinds[0]
        allowed = KIND_KEYS[kind]
        for k in m:
            if k not in allowed:
                r.fail(join(key, str(k)), f"not a key of a {kind} event (expected: {', '.join(allowed)})")
        event: WorldEvent
        if kind == "add":
            ob = parse_obstacle(r, m["add"], join(key, "add"))
            add_map = m["add"]
            if "id" in m and isinstance(add_map, dict) and "id" in add_map:
                r.fail(join(key, "id"), "give the id once: beside add or inside it")
            if "id" in m:
                ob = replace(ob, id=r.string(m["id"], join(key, "id")))
            event = AddObstacle(at, ob)
        elif kind == "remove":
            event = RemoveObstacle(at, r.string(m["remove"], join(key, "remove")))
        elif kind == "move":
            to = as_xy(r.vector(r.require(m, "to", key), join(key, "to"), 2))
            event = MoveObstacle(at, r.string(m["move"], join(key, "move")), to,
                                 r.number(m.get("yaw", 0.0), join(key, "yaw")))
        else:
            event = GoalChange(at, parse_pose(r, m["goal"], join(key, "goal"), size_xy))
        events.append((event, key))
    _check_ids(r, events, obstacles)
    return tuple(e for e, _ in events)


def _check_ids(r: SpecReader, events: list[tuple[WorldEvent, str]], obstacles: tuple[Obstacle, ...]) -> None:
    """Replay the events in time order: added ids are new, removed and moved ids are present."""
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
