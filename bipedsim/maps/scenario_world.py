"""A world for one MovingAI benchmark scenario: the map's walls, start and goal at the scenario's cell centres."""

from __future__ import annotations

import math
from pathlib import Path

from bipedsim.maps.movingai import MovingAIMap, Scenario
from bipedsim.world.spec import FloorplanSpec, GraphSpec, Pose2D, Wall, World

#: Height of the walls built from blocked cells [m].
WALL_HEIGHT_M = 2.5


class ScenarioMap:
    """A MovingAI map at a cell size, its walls merged once, making one world per scenario.

    Args:
        amap: the map.
        cell_size_m: metres per cell.
        wall_height_m: height of the wall boxes [m].
    """

    def __init__(self, amap: MovingAIMap, cell_size_m: float = 1.0, wall_height_m: float = WALL_HEIGHT_M) -> None:
        self.map = amap
        self.cell_size_m = float(cell_size_m)
        self.wall_height_m = float(wall_height_m)
        grid = amap.to_grid(self.cell_size_m)
        self.size_xy = grid.size_xy
        self.walls: tuple[Wall, ...] = grid.walls(self.wall_height_m)

    def world(self, scenario: Scenario) -> World:
        """The world of ``scenario``: start at its start cell's centre facing the goal, goal at its goal cell's.

        The route graph is generated from the walls (``graph: auto``).
        """
        c = self.cell_size_m
        start_xy = self.map.cell_center_xy(*scenario.start_cell, c)
        goal_xy = self.map.cell_center_xy(*scenario.goal_cell, c)
        yaw_rad = math.atan2(goal_xy[1] - start_xy[1], goal_xy[0] - start_xy[0])
        source = self.map.source or Path(scenario.map_name)
        return World(
            name=f"{source.stem}:{scenario.line}", size_xy=self.size_xy, wall_height_m=self.wall_height_m,
            wall_thickness_m=c, walls=self.walls, obstacles=(), stairs=(), graph=GraphSpec(auto=True),
            start=Pose2D(start_xy, yaw_rad), goal=Pose2D(goal_xy),
            description=f"{source.name} scenario on line {scenario.line} ({c:g} m cells)",
            floorplan=FloorplanSpec("movingai", source, cell_size_m=c))
