"""A building several times as long: a world repeated along x (the benchmark's long building).

Copy ``k`` is the world shifted by ``k * size_x``. Walls on the shared boundary between two copies are
dropped so that the copies join into one building; the copies' graphs are joined by an edge from the vertex
nearest the east boundary of one copy to the vertex nearest the west boundary of the next. The start is the
first copy's, the goal the last copy's. Events are not copied (a long building is for timing, not scenarios).
"""

from __future__ import annotations

from dataclasses import replace

from bipedsim.errors import OptionsError
from bipedsim.world.model import GraphSpec, Heightfield, Obstacle, Pit, Pose2D, Ramp, Stairs, Wall, World

_ON_BOUNDARY_M = 1e-6


def _shift_xy(xy: tuple[float, float], dx_m: float) -> tuple[float, float]:
    return (xy[0] + dx_m, xy[1])


def _on_line_x(wall: Wall, x_m: float) -> bool:
    return abs(wall.start_xy[0] - x_m) < _ON_BOUNDARY_M and abs(wall.end_xy[0] - x_m) < _ON_BOUNDARY_M


def _nearest_vertex(vertices: dict[str, tuple[float, float]], x_m: float) -> str:
    return min(vertices, key=lambda n: (abs(vertices[n][0] - x_m), n))


def repeat_along_x(world: World, copies: int = 2, name: str | None = None) -> World:
    """``world`` repeated ``copies`` times along +x, joined into one building (module notes).

    Args:
        world: a world with an explicit graph (``graph: auto`` worlds are not supported).
        copies: how many copies, at least 1.
        name: the new world's name (default ``<name>_x<copies>``).

    Raises:
        OptionsError: ``copies`` < 1 or the world's graph is generated.
    """
    if copies < 1:
        raise OptionsError(f"copies must be at least 1, got {copies}")
    if world.graph.auto:
        raise OptionsError(f"world {world.name!r}: cannot repeat a world whose graph is generated (graph: auto)")
    sx, sy = world.size_xy
    walls: list[Wall] = []
    obstacles: list[Obstacle] = []
    stairs: list[Stairs] = []
    ramps: list[Ramp] = []
    pits: list[Pit] = []
    fields: list[Heightfield] = []
    vertices: dict[str, tuple[float, float]] = {}
    edges: list[tuple[str, str]] = []
    previous_east: str | None = None
    for k in range(copies):
        dx = k * sx
        suffix = "" if k == 0 else f"_{k + 1}"
        for w in world.walls:
            if (k > 0 and _on_line_x(w, 0.0)) or (k < copies - 1 and _on_line_x(w, sx)):
                continue
            walls.append(replace(w, start_xy=_shift_xy(w.start_xy, dx), end_xy=_shift_xy(w.end_xy, dx)))
        obstacles += [replace(o, center_xy=_shift_xy(o.center_xy, dx),
                              id=None if o.id is None else f"{o.id}{suffix}") for o in world.obstacles]
        stairs += [replace(s, start_xy=_shift_xy(s.start_xy, dx)) for s in world.stairs]
        ramps += [replace(r, start_xy=_shift_xy(r.start_xy, dx), end_xy=_shift_xy(r.end_xy, dx)) for r in world.ramps]
        pits += [replace(p, center_xy=_shift_xy(p.center_xy, dx)) for p in world.pits]
        fields += [replace(f, center_xy=_shift_xy(f.center_xy, dx)) for f in world.heightfields]
        copy = {f"{n}{suffix}": _shift_xy(xy, dx) for n, xy in world.graph.vertices.items()}
        edges += [(f"{u}{suffix}", f"{v}{suffix}") for u, v in world.graph.edges]
        if previous_east is not None:
            edges.append((previous_east, _nearest_vertex(copy, dx)))
        vertices.update(copy)
        previous_east = _nearest_vertex(copy, dx + sx)
    goal_dx = (copies - 1) * sx
    return replace(
        world, name=name or f"{world.name}_x{copies}", size_xy=(copies * sx, sy), walls=tuple(walls),
        obstacles=tuple(obstacles), stairs=tuple(stairs), ramps=tuple(ramps), pits=tuple(pits),
        heightfields=tuple(fields), graph=GraphSpec(vertices, tuple(edges)),
        goal=Pose2D(_shift_xy(world.goal.position_xy, goal_dx), world.goal.yaw_rad),
        description=f"{world.name} repeated {copies} times along x", source=None, events=())

