"""A world for one MovingAI benchmark scenario: the map's walls, start and goal at the scenario's cell centres.

The robot starts facing along the benchmark's own shortest path (8-connected, no corner cutting), not straight
at the goal: a start in a small room facing its far wall would leave the robot with only unknown floor behind
it to turn on (it never plans footholds on cells it has not seen).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra

from bipedsim.maps.movingai import MovingAIMap, Scenario
from bipedsim.world.model import FloorplanSpec, GraphSpec, Pose2D, Wall, World

#: Height of the walls built from blocked cells [m].
WALL_HEIGHT_M = 2.5

#: The start yaw points at the cell this many moves down the shortest path (or the goal, if nearer).
HEADING_LOOKAHEAD_CELLS = 3


def octile_graph(blocked: np.ndarray) -> sp.csr_matrix:
    """The free cells of ``blocked`` (h, w) bool as a symmetric graph: (h*w, h*w), index ``row * w + col``.

    Straight moves cost 1, diagonal moves sqrt(2) and need both orthogonal neighbours free (no corner cutting),
    the rule of the MovingAI scenarios' optimal lengths.
    """
    h, w = blocked.shape
    free = ~blocked
    index = np.arange(h * w).reshape(h, w)
    rows: list[np.ndarray] = []
    cols: list[np.ndarray] = []
    costs: list[np.ndarray] = []
    for dy, dx in ((0, 1), (1, 0), (1, 1), (1, -1)):
        x0, x1 = max(0, -dx), w - max(0, dx)
        a = (slice(0, h - dy), slice(x0, x1))
        b = (slice(dy, h), slice(x0 + dx, x1 + dx))
        ok = free[a] & free[b]
        if dy and dx:
            ok &= free[slice(dy, h), slice(x0, x1)] & free[slice(0, h - dy), slice(x0 + dx, x1 + dx)]
        rows.append(index[a][ok])
        cols.append(index[b][ok])
        costs.append(np.full(int(ok.sum()), math.hypot(dx, dy)))
    r, c, cost = np.concatenate(rows), np.concatenate(cols), np.concatenate(costs)
    both = (np.concatenate([cost, cost]), (np.concatenate([r, c]), np.concatenate([c, r])))
    return sp.csr_matrix(both, shape=(h * w, h * w))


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
        self._graph = octile_graph(amap.blocked)

    def shortest_length_cells(self, scenario: Scenario) -> float:
        """The 8-connected shortest path length from start to goal cell, in cells (inf when cut off)."""
        return float(self._distances_to_goal(scenario)[self._index(scenario.start_cell)])

    def _index(self, cell: tuple[int, int]) -> int:
        return cell[1] * self.map.width + cell[0]

    def _distances_to_goal(self, scenario: Scenario) -> np.ndarray:
        return np.asarray(dijkstra(self._graph, directed=False, indices=self._index(scenario.goal_cell)))

    def start_heading_rad(self, scenario: Scenario) -> float:
        """World yaw from the start cell towards the cell ``HEADING_LOOKAHEAD_CELLS`` moves down the shortest path.

        Falls back to the straight line to the goal when the goal is cut off or is the start.
        """
        dist = self._distances_to_goal(scenario)
        w = self.map.width
        cell = self._index(scenario.start_cell)
        for _ in range(HEADING_LOOKAHEAD_CELLS):
            row = self._graph.getrow(cell)
            if not math.isfinite(dist[cell]) or dist[cell] == 0 or row.nnz == 0:
                break
            nxt = row.indices[np.argmin(dist[row.indices] + row.data)]
            if dist[nxt] >= dist[cell]:
                break
            cell = int(nxt)
        c = self.cell_size_m
        sx, sy = self.map.cell_center_xy(*scenario.start_cell, c)
        tx, ty = self.map.cell_center_xy(cell % w, cell // w, c)
        if (tx, ty) == (sx, sy):
            tx, ty = self.map.cell_center_xy(*scenario.goal_cell, c)
        return math.atan2(ty - sy, tx - sx) if (tx, ty) != (sx, sy) else 0.0

    def world(self, scenario: Scenario) -> World:
        """The world of ``scenario``: start at its start cell's centre facing along the shortest path, goal at
        its goal cell's centre.

        The route graph is generated from the walls (``graph: auto``).
        """
        c = self.cell_size_m
        start_xy = self.map.cell_center_xy(*scenario.start_cell, c)
        goal_xy = self.map.cell_center_xy(*scenario.goal_cell, c)
        yaw_rad = self.start_heading_rad(scenario)
        source = self.map.source or Path(scenario.map_name)
        return World(
            name=f"{source.stem}:{scenario.line}", size_xy=self.size_xy, wall_height_m=self.wall_height_m,
            wall_thickness_m=c, walls=self.walls, obstacles=(), stairs=(), graph=GraphSpec(auto=True),
            start=Pose2D(start_xy, yaw_rad), goal=Pose2D(goal_xy),
            description=f"{source.name} scenario on line {scenario.line} ({c:g} m cells)",
            floorplan=FloorplanSpec("movingai", source, cell_size_m=c))
