"""Tier 1, the route planner: a floor-plan graph (rooms, doors, intersections), routes over it, blocked edges.

The public interface of the tier; everything outside ``planning/route`` imports from here.
"""

from bipedsim.planning.route.graph_auto import AutoGraphConfig, OccupancyRaster, generate_graph, graph_from_world
from bipedsim.planning.route.planner import (
    GOAL,
    START,
    BlockedEdge,
    NoRoute,
    Route,
    RouteConfig,
    RouteGraph,
    RoutePlanner,
    edge_key,
    link_owner,
)
from bipedsim.planning.route.subgoal import Subgoal, SubgoalConfig, SubgoalSelector
from bipedsim.planning.route.visibility import WallVisibility, wall_polygon

__all__ = [
    "GOAL", "START", "AutoGraphConfig", "BlockedEdge", "NoRoute", "OccupancyRaster", "Route", "RouteConfig",
    "RouteGraph", "RoutePlanner", "Subgoal", "SubgoalConfig", "SubgoalSelector", "WallVisibility", "edge_key",
    "generate_graph", "graph_from_world", "link_owner", "wall_polygon",
]
