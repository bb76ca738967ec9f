"""Picking a start and a goal far apart in the walkable free space of an occupancy grid."""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np
import scipy.ndimage as ndi
import scipy.sparse as sp
from scipy.sparse.csgraph import shortest_path

from bipedsim.errors import MapError
from bipedsim.maps.occupancy import OccupancyGrid

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Endpoints:
    """A start and a goal in the world frame, with the walk between them along free cells.

    Attributes:
        start_xy: (2,) world position of the start cell's centre [m].
        goal_xy: (2,) world position of the goal cell's centre [m].
        path_length_m: 4-connected cell-path length between them through walkable cells [m].
        region_cells: number of cells of the walkable region they lie in.
    """

    start_xy: tuple[float, float]
    goal_xy: tuple[float, float]
    path_length_m: float
    region_cells: int


def walkable_cells(grid: OccupancyGrid, body_radius_m: float) -> np.ndarray:
    """Free cells whose centre is more than ``body_radius_m`` from any wall cell or the map edge.

    Returns:
        (ny, nx) bool.
    """
    free = np.pad(~grid.occupied, 1, constant_values=False)
    clearance_m = (ndi.distance_transform_edt(free)[1:-1, 1:-1] - 0.5) * grid.cell_size_m
    return np.asarray(clearance_m > body_radius_m)


#: A free region whose boundary is at least this fraction map edge (not wall) is open: the map ends in it
#: (e.g. unexplored surroundings read as free), so it is no enclosed floor to walk.
OPEN_EDGE_FRACTION = 0.2


def enclosed_free_cells(grid: OccupancyGrid, open_edge_fraction: float = OPEN_EDGE_FRACTION) -> np.ndarray:
    """Free cells of 4-connected free regions bounded mainly by walls, not by the map's edge.

    The boundary of a free region is counted in cell faces: faces against a wall cell and faces on the map's
    edge. A region with at least ``open_edge_fraction`` of its faces on the edge is open (UPenn Levine's grey
    surroundings are free by its thresholds and fill the whole map edge); a building leaking through a few
    edge cells (Willow, Stata) or a MovingAI map with rooms open to the border stays enclosed.

    Returns:
        (ny, nx) bool.
    """
    occupied = grid.occupied
    labels, n = ndi.label(~occupied)
    edge_faces = np.zeros(n + 1, dtype=np.int64)
    for border in (labels[0], labels[-1], labels[:, 0], labels[:, -1]):
        edge_faces += np.bincount(border, minlength=n + 1)
    wall_faces = np.zeros(n + 1, dtype=np.int64)
    for lab, wall in ((labels[1:], occupied[:-1]), (labels[:-1], occupied[1:]),
                      (labels[:, 1:], occupied[:, :-1]), (labels[:, :-1], occupied[:, 1:])):
        wall_faces += np.bincount(lab[wall], minlength=n + 1)
    faces = np.maximum(edge_faces + wall_faces, 1)
    enclosed = edge_faces < open_edge_fraction * faces
    enclosed[0] = False  # label 0: the occupied cells
    return np.asarray(enclosed[labels])


def largest_region(mask: np.ndarray) -> np.ndarray:
    """The largest 4-connected region of ``mask`` (ny, nx) bool (ties: the first in raster order)."""
    labels, n = ndi.label(mask)
    if n == 0:
        return np.zeros_like(mask, dtype=bool)
    counts = np.bincount(labels.ravel())[1:]
    return np.asarray(labels == int(np.argmax(counts)) + 1)


def _bfs_far(adj: sp.csr_matrix, source: int) -> tuple[int, float]:
    dist = shortest_path(adj, directed=False, unweighted=True, indices=source)
    dist[~np.isfinite(dist)] = -1.0
    far = int(np.argmax(dist))
    return far, float(dist[far])


def pick_far_apart(grid: OccupancyGrid, body_radius_m: float = 0.3) -> Endpoints:
    """Start and goal far apart in the largest walkable region, by a two-sweep breadth-first search.

    The free cells are eroded by ``body_radius_m`` and kept only in enclosed free regions
    (:func:`enclosed_free_cells`; when no region is enclosed, all of them); in the largest 4-connected region
    left, a BFS from its first cell (raster order) finds the farthest cell A, and a BFS from A the farthest
    cell B. A is the start and B the goal. Deterministic.

    Raises:
        MapError: no free cell has that much clearance.
    """
    walkable = walkable_cells(grid, body_radius_m)
    enclosed = walkable & enclosed_free_cells(grid)
    if enclosed.any():
        walkable = enclosed
    else:
        log.warning("%s: no enclosed free region; picking start and goal in open free space",
                    grid.source or "map")
    region = largest_region(walkable)
    iy, ix = np.nonzero(region)
    if iy.size == 0:
        raise MapError(str(grid.source or "map"), "", f"no free cell with {body_radius_m:g} m clearance "
                       "for the robot")
    index = np.full(region.shape, -1, dtype=np.int64)
    index[iy, ix] = np.arange(iy.size)
    rows: list[np.ndarray] = []
    cols: list[np.ndarray] = []
    for dy, dx in ((0, 1), (1, 0)):
        a = index[: region.shape[0] - dy, : region.shape[1] - dx]
        b = index[dy:, dx:]
        both = (a >= 0) & (b >= 0)
        rows.append(a[both])
        cols.append(b[both])
    r, c = np.concatenate(rows), np.concatenate(cols)
    adj = sp.csr_matrix((np.ones(r.size, dtype=np.float64), (r, c)), shape=(iy.size, iy.size))
    a_idx, _ = _bfs_far(adj, 0)
    b_idx, d = _bfs_far(adj, a_idx)
    start = grid.cell_center_xy(ix[a_idx], iy[a_idx])
    goal = grid.cell_center_xy(ix[b_idx], iy[b_idx])
    log.debug("endpoints: region of %d cells, path %.1f cells", iy.size, d)
    return Endpoints((float(start[0]), float(start[1])), (float(goal[0]), float(goal[1])),
                     d * grid.cell_size_m, int(iy.size))
