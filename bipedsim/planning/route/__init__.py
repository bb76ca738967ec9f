"""Tier 1, the route planner: a floor-plan graph (rooms, doors, intersections), routes over it, blocked edges.

The public interface of the tier; everything outside ``planning/route`` imports from here.

- :class:`RoutePlannerInterface`: what a route planner takes and gives (:class:`Route` or :class:`NoRoute`);
  :class:`RoutePlanner` implements it, with :class:`RouteConfig`.
- :class:`RouteGraph`: the floor-plan graph, explicit or generated from the walls (:func:`graph_from_world`).
- Linking rules (:class:`LinkingStrategy`): :class:`FloorPathLinking`, :class:`LineOfSightLinking`,
  :class:`NearestVertexLinking`, chosen by their option name (``route.linking``) with :func:`linking_strategy`.
- Paths along the free floor: :class:`FloorGeodesics` (:class:`FloorPath`).
- Blocks: :class:`BlockedEdge`, :class:`EdgeRetry`, kept by :class:`EdgeBlocks`.
- Subgoals along a route: :class:`SubgoalSelector`.
"""

from bipedsim.planning.route.blocks import BlockedEdge, EdgeBlocks, EdgeRetry
from bipedsim.planning.route.config import LINKING_OPTIONS, LinkingMethod, RouteConfig
from bipedsim.planning.route.floor_geodesic import FloorGeodesics, FloorPath
from bipedsim.planning.route.graph import GOAL, START, RouteGraph, edge_key, link_owner
from bipedsim.planning.route.graph_auto import AutoGraphConfig, OccupancyRaster, generate_graph, graph_from_world
from bipedsim.planning.route.interface import RoutePlannerInterface
from bipedsim.planning.route.linking import (
    LINKING_RULES,
    FloorPathLinking,
    LineOfSightLinking,
    Link,
    LinkingStrategy,
    NearestVertexLinking,
    linking_strategy,
)
from bipedsim.planning.route.planner import RoutePlanner
from bipedsim.planning.route.route import NoRoute, Route, RouteProjection
from bipedsim.planning.route.subgoal import SightTest, Subgoal, SubgoalConfig, SubgoalSelector
from bipedsim.planning.route.visibility import WallVisibility, wall_polygon

__all__ = [
    "GOAL", "LINKING_OPTIONS", "LINKING_RULES", "START", "AutoGraphConfig", "BlockedEdge", "EdgeBlocks", "EdgeRetry",
    "FloorGeodesics", "FloorPath", "FloorPathLinking", "LineOfSightLinking", "Link", "LinkingMethod",
    "LinkingStrategy", "NearestVertexLinking", "NoRoute", "OccupancyRaster", "Route", "RouteConfig", "RouteGraph",
    "RoutePlanner", "RoutePlannerInterface", "RouteProjection", "SightTest", "Subgoal", "SubgoalConfig",
    "SubgoalSelector", "WallVisibility", "edge_key", "generate_graph", "graph_from_world", "link_owner",
    "linking_strategy", "wall_polygon",
]
