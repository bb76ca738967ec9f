"""Worlds: the world model and the YAML world format; building geometry and the PyBullet scene below.

The model (frozen dataclasses) and loading are exported here::

    from bipedsim.world import World, load_world

The heavier parts are imported by module: :mod:`bipedsim.world.building` (trimesh meshes),
:mod:`bipedsim.world.scene` (PyBullet), :mod:`bipedsim.world.event_player` (events played on a scene) and
:mod:`bipedsim.world.tiling` (a world repeated along x).
"""

from bipedsim.world.element_parse import (
    as_xy,
    check_inside,
    parse_floorplan,
    parse_graph,
    parse_map_frame,
    parse_obstacle,
    parse_pose,
    parse_stairs,
    parse_wall,
)
from bipedsim.world.event_parse import parse_events
from bipedsim.world.model import (
    AddObstacle,
    AppliedEvent,
    FloorplanSpec,
    GoalChange,
    GraphSpec,
    MapFrame,
    MoveObstacle,
    Obstacle,
    Pose2D,
    RemoveObstacle,
    ShapeName,
    Stairs,
    Wall,
    World,
    WorldEvent,
    footprint_contains,
)
from bipedsim.world.parse import load_world, parse_world

__all__ = [
    "AddObstacle",
    "AppliedEvent",
    "FloorplanSpec",
    "GoalChange",
    "GraphSpec",
    "MapFrame",
    "MoveObstacle",
    "Obstacle",
    "Pose2D",
    "RemoveObstacle",
    "ShapeName",
    "Stairs",
    "Wall",
    "World",
    "WorldEvent",
    "as_xy",
    "check_inside",
    "footprint_contains",
    "load_world",
    "parse_events",
    "parse_floorplan",
    "parse_graph",
    "parse_map_frame",
    "parse_obstacle",
    "parse_pose",
    "parse_stairs",
    "parse_wall",
    "parse_world",
]
