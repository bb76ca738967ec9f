"""Foothold and swing evaluation on a height map, per planning window.

A foothold is a sole rectangle (``robot.foot_length_m`` x ``robot.foot_width_m``) centred on a lattice point
at one of ``yaw_bins`` yaws. The lattice has ``lattice_cells`` map cells per lattice cell; lattice point
``(i, j)`` of a window sits at the centre of map cell ``(ix0 + k*i, iy0 + k*j)``.

Location cost (paper section 3.4, "location cost"), from the map cells whose centres lie inside the sole:
    * any UNKNOWN cell (beyond ``max_unknown_fraction``) or any SIDE cell (an obstacle seen from the side, at
      least as tall as its recorded height) -> infeasible; so is a sole reaching outside the window;
    * the foothold height ``z`` is the highest cell under the sole (the sole rests on it);
    * support = fraction of cells within ``support_tol_m`` of ``z``; below ``min_support_fraction`` ->
      infeasible (the sole would overhang an edge); this also bounds the slope under the sole to about
      ``support_tol_m`` over the sole length. On a map sensed with range noise the tolerance widens by
      ``NOISE_SUPPORT_SIGMAS`` times the window's height standard deviation (a high quantile of the cells'
      fused variances, :meth:`HeightMap.height_std_m`), so noisy flat floor is still flat; exact maps and the
      ground truth have zero variance and keep ``support_tol_m``;
    * cost = ``support_weight * (1 - support) + roughness_weight * (z - mean height under the sole)``.

Swing clearance: the swing foot's centre moves on the straight segment from its old to its new foothold; at
samples one map cell apart, the highest terrain within ``swing_radius_m`` (a disc) must stay at most
``robot.step_over_height_m`` above the higher of the two footholds. UNKNOWN cells count as
``unknown_swing_height_m`` (infinite by default: never swing through what has not been seen), SIDE cells as
walls, except those seen no higher than ``low_side_height_m`` (when set), which count as their own height or
as an unknown cell, whichever is higher: the front face of a low bar, seen from the side, is not a wall.

Per window, :class:`TerrainModel` holds the map cells of the window, the swing grid (the disc max-filter of
the heights, ``scipy.ndimage.maximum_filter``) and lazily filled per-yaw-bin foothold grids (feasibility,
cost, height), filled by the compiled search on first use of a lattice point. A model is reused while the map
version, the map object and the window are unchanged.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np
from scipy import ndimage

from bipedsim.robot.spec import RobotSpec
from bipedsim.sensing.heightmap import SIDE, SURFACE, UNKNOWN, HeightMap

#: Foothold cache states.
FH_UNSEEN = np.int8(0)
FH_OK = np.int8(1)
FH_BAD = np.int8(2)

#: Height used for walls (SIDE cells) and, by default, unknown cells in the swing grid [m].
WALL_HEIGHT_M = 1.0e6
#: The support tolerance widens by this many standard deviations of the sensed heights.
NOISE_SUPPORT_SIGMAS = 3.0


def noise_support_tol_m(hm: HeightMap, config: TerrainConfig, box: tuple[int, int, int, int] | None = None) -> float:
    """The support tolerance for the cells ``box`` of ``hm`` (see the module docstring) [m]."""
    return config.support_tol_m + NOISE_SUPPORT_SIGMAS * hm.height_std_m(box)


@dataclass(frozen=True)
class TerrainConfig:
    """Foothold and swing limits and weights.

    Attributes:
        yaw_bins: number of discrete foot yaws (dyaw of the footstep set is rounded to these).
        lattice_cells: map cells per lattice cell (state resolution = this times the map cell size).
        support_tol_m: a sole cell supports the foot when it is within this of the foothold height [m].
        min_support_fraction: least supported fraction of the sole for a feasible foothold.
        max_unknown_fraction: largest fraction of unknown cells allowed under the sole (0: none).
        support_weight: cost per unsupported fraction of the sole.
        roughness_weight: cost per metre of mean gap between the sole and the terrain.
        height_change_weight: step cost per metre of height change between stance and new foot.
        swing_radius_m: half-width of the swept swing corridor [m]; None = half the foot width + one cell.
        unknown_swing_height_m: height assumed for unknown cells in the swing check [m] (inf: blocked).
        low_side_height_m: SIDE cells seen no higher than this are low faces, not walls, in the swing check
            [m]; None: every SIDE cell is a wall.
    """

    yaw_bins: int = 16
    lattice_cells: int = 2
    support_tol_m: float = 0.015
    min_support_fraction: float = 0.9
    max_unknown_fraction: float = 0.0
    support_weight: float = 0.3
    roughness_weight: float = 5.0
    height_change_weight: float = 1.0
    swing_radius_m: float | None = None
    unknown_swing_height_m: float = math.inf
    low_side_height_m: float | None = None

    def __post_init__(self) -> None:
        if self.yaw_bins < 1 or self.lattice_cells < 1:
            raise ValueError("yaw_bins and lattice_cells must be at least 1")
        if not 0.0 <= self.min_support_fraction <= 1.0 or not 0.0 <= self.max_unknown_fraction <= 1.0:
            raise ValueError("fractions must lie in [0, 1]")

    @property
    def yaw_step_rad(self) -> float:
        return 2.0 * math.pi / self.yaw_bins

    def yaw_bin(self, yaw_rad: float) -> int:
        """Nearest yaw bin of ``yaw_rad``."""
        return int(math.floor(yaw_rad / self.yaw_step_rad + 0.5)) % self.yaw_bins

    def bin_yaw_rad(self, b: int) -> float:
        """Yaw of bin ``b``, wrapped to (-pi, pi]."""
        y = (b % self.yaw_bins) * self.yaw_step_rad
        return y - 2.0 * math.pi if y > math.pi + 1e-12 else y

    def swing_radius_for(self, robot: RobotSpec, cell_size_m: float) -> float:
        return self.swing_radius_m if self.swing_radius_m is not None else robot.foot_width_m / 2 + cell_size_m


def footprint_offsets(robot: RobotSpec, config: TerrainConfig, cell_size_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Map-cell offsets of the sole, per yaw bin, relative to the cell holding the foothold centre.

    Returns:
        offsets: (yaw_bins, m, 2) int32 ``(dix, diy)``, padded with zeros past ``counts[b]``.
        counts: (yaw_bins,) int32 number of valid offsets per bin.
    """
    half_l, half_w = robot.foot_length_m / 2, robot.foot_width_m / 2
    reach = int(math.ceil(math.hypot(half_l, half_w) / cell_size_m)) + 1
    d = np.arange(-reach, reach + 1)
    gx, gy = np.meshgrid(d, d)
    px, py = gx.ravel() * cell_size_m, gy.ravel() * cell_size_m
    per_bin = []
    for b in range(config.yaw_bins):
        yaw = b * config.yaw_step_rad
        c, s = math.cos(yaw), math.sin(yaw)
        u = c * px + s * py
        v = -s * px + c * py
        inside = (np.abs(u) <= half_l + 1e-9) & (np.abs(v) <= half_w + 1e-9)
        per_bin.append(np.stack([gx.ravel()[inside], gy.ravel()[inside]], axis=1))
    m = max(len(p) for p in per_bin)
    offsets = np.zeros((config.yaw_bins, m, 2), np.int32)
    counts = np.zeros(config.yaw_bins, np.int32)
    for b, p in enumerate(per_bin):
        offsets[b, :len(p)] = p
        counts[b] = len(p)
    return offsets, counts


def disc_footprint(radius_m: float, cell_size_m: float) -> np.ndarray:
    """(2r+1, 2r+1) bool disc of cells whose centres lie within ``radius_m`` of the centre cell's centre."""
    r = int(math.floor(radius_m / cell_size_m + 1e-9))
    d = np.arange(-r, r + 1)
    gx, gy = np.meshgrid(d, d)
    return np.asarray((gx * gx + gy * gy) * cell_size_m**2 <= radius_m**2 + 1e-12)


def swing_grid(heights_m: np.ndarray, state: np.ndarray, radius_m: float, cell_size_m: float,
               unknown_height_m: float, low_side_height_m: float | None = None) -> np.ndarray:
    """Highest terrain within ``radius_m`` of every cell.

    Args:
        heights_m: (ny, nx) float heights.
        state: (ny, nx) uint8 cell states.
        radius_m: disc radius [m].
        cell_size_m: cell size [m].
        unknown_height_m: height of unknown cells (inf is stored as :data:`WALL_HEIGHT_M`).
        low_side_height_m: SIDE cells at most this high count as ``max(height, unknown_height_m)``; the
            others, and all SIDE cells when None, as walls.

    Returns:
        (ny, nx) float32 max-filtered heights.
    """
    h = heights_m.astype(np.float32, copy=True)
    unknown = min(unknown_height_m, WALL_HEIGHT_M)
    side = state == SIDE
    if low_side_height_m is not None:
        low = side & (h <= low_side_height_m)
        h[low] = np.maximum(h[low], unknown)
        side &= ~low
    h[side] = WALL_HEIGHT_M
    h[state == UNKNOWN] = unknown
    return ndimage.maximum_filter(h, footprint=disc_footprint(radius_m, cell_size_m), mode="nearest")


@numba.njit(cache=True)
def eval_foothold(heights: np.ndarray, state: np.ndarray, cx: int, cy: int, b: int,
                  fp_off: np.ndarray, fp_n: np.ndarray, support_tol: float, min_support: float,
                  max_unknown: float, w_support: float, w_rough: float) -> tuple[bool, float, float]:
    """Evaluate the sole centred on cell ``(cx, cy)`` of the given arrays at yaw bin ``b``.

    Returns:
        (feasible, z_m, location cost).
    """
    ny, nx = heights.shape
    n = fp_n[b]
    zmax = -1.0e30
    total = 0.0
    known = 0
    unknown = 0
    for m in range(n):
        x = cx + fp_off[b, m, 0]
        y = cy + fp_off[b, m, 1]
        if x < 0 or y < 0 or x >= nx or y >= ny:
            return False, 0.0, 0.0
        s = state[y, x]
        if s == 1:
            h = heights[y, x]
            known += 1
            total += h
            if h > zmax:
                zmax = h
        elif s == 2:
            return False, 0.0, 0.0
        else:
            unknown += 1
    if known == 0 or unknown > max_unknown * n:
        return False, 0.0, 0.0
    sup = 0
    for m in range(n):
        x = cx + fp_off[b, m, 0]
        y = cy + fp_off[b, m, 1]
        if state[y, x] == 1 and heights[y, x] >= zmax - support_tol:
            sup += 1
    frac = sup / n
    if frac < min_support:
        return False, 0.0, 0.0
    cost = w_support * (1.0 - frac) + w_rough * (zmax - total / known)
    return True, zmax, cost


@numba.njit(cache=True)
def swing_clear(swing: np.ndarray, ax: float, ay: float, bx: float, by: float, limit: float) -> bool:
    """True when the swing grid stays at or below ``limit`` along the segment A->B.

    Coordinates are in cells of ``swing`` (a point ``(x, y)`` lies in cell ``(floor(x), floor(y))``); samples
    are at most one cell apart, endpoints included. Samples outside the grid count as blocked.
    """
    ny, nx = swing.shape
    dx = bx - ax
    dy = by - ay
    n = int(math.ceil(math.sqrt(dx * dx + dy * dy)))
    if n < 1:
        n = 1
    for i in range(n + 1):
        t = i / n
        x = int(math.floor(ax + dx * t))
        y = int(math.floor(ay + dy * t))
        if x < 0 or y < 0 or x >= nx or y >= ny:
            return False
        if swing[y, x] > limit:
            return False
    return True


@dataclass
class TerrainModel:
    """One planning window's terrain arrays (see the module docstring).

    Attributes:
        box: (ix0, iy0, ix1, iy1) half-open map-cell box of the window.
        origin_xy: world position of the window's cell [0, 0] outer corner [m].
        cell_size_m: map cell size [m].
        k: map cells per lattice cell.
        heights: (ny, nx) float32 window heights.
        state: (ny, nx) uint8 window states.
        swing: (ny, nx) float32 swing grid.
        fp_off, fp_n: sole offsets per yaw bin (:func:`footprint_offsets`).
        fh_status: (yaw_bins, nly, nlx) int8 lazily filled foothold state (FH_UNSEEN/FH_OK/FH_BAD).
        fh_z: (yaw_bins, nly, nlx) float32 foothold heights [m].
        fh_cost: (yaw_bins, nly, nlx) float32 location costs.
        support_tol_m: support tolerance of this window, widened for sensing noise [m].
        key: what the model was built from (map identity, version, box); equal key -> reuse.
    """

    box: tuple[int, int, int, int]
    origin_xy: tuple[float, float]
    cell_size_m: float
    k: int
    heights: np.ndarray
    state: np.ndarray
    swing: np.ndarray
    fp_off: np.ndarray
    fp_n: np.ndarray
    fh_status: np.ndarray
    fh_z: np.ndarray
    fh_cost: np.ndarray
    key: tuple[object, ...]
    support_tol_m: float = 0.0

    @property
    def lattice_shape(self) -> tuple[int, int]:
        """(nly, nlx)."""
        return (int(self.fh_status.shape[1]), int(self.fh_status.shape[2]))

    @property
    def lattice_cell_m(self) -> float:
        return self.k * self.cell_size_m

    def lattice_index(self, x_m: float, y_m: float) -> tuple[int, int]:
        """Nearest lattice point ``(i, j)`` of a world position (may be outside the lattice)."""
        c = self.cell_size_m
        fx = (x_m - self.origin_xy[0]) / c - 0.5
        fy = (y_m - self.origin_xy[1]) / c - 0.5
        return int(math.floor(fx / self.k + 0.5)), int(math.floor(fy / self.k + 0.5))

    def lattice_xy(self, i: int, j: int) -> tuple[float, float]:
        """World position of lattice point ``(i, j)`` [m]."""
        c = self.cell_size_m
        return (self.origin_xy[0] + (self.k * i + 0.5) * c, self.origin_xy[1] + (self.k * j + 0.5) * c)

    def in_lattice(self, i: int, j: int) -> bool:
        nly, nlx = self.lattice_shape
        return 0 <= i < nlx and 0 <= j < nly

    def to_cells(self, x_m: float, y_m: float) -> tuple[float, float]:
        """World position -> continuous window cell coordinates."""
        return ((x_m - self.origin_xy[0]) / self.cell_size_m, (y_m - self.origin_xy[1]) / self.cell_size_m)


def build_terrain_model(hm: HeightMap, box: tuple[int, int, int, int], robot: RobotSpec,
                        config: TerrainConfig, previous: TerrainModel | None = None) -> TerrainModel:
    """The terrain model of map cells ``box`` (clipped to the map); ``previous`` is reused when still valid.

    Args:
        hm: the height map.
        box: (ix0, iy0, ix1, iy1) half-open map-cell box.
        robot: robot description (sole size, step-over height).
        config: terrain settings.
        previous: a model from an earlier call; returned as is when map identity, version and box match.
    """
    ny, nx = hm.shape
    ix0, iy0 = max(0, box[0]), max(0, box[1])
    ix1, iy1 = min(nx, box[2]), min(ny, box[3])
    if ix1 <= ix0 or iy1 <= iy0:
        raise ValueError(f"empty planning window {box} for a {nx} x {ny} map")
    clipped = (ix0, iy0, ix1, iy1)
    key = (id(hm), hm.version, clipped, hm.origin_xy, hm.cell_size_m, config, robot.foot_length_m,
           robot.foot_width_m)
    if previous is not None and previous.key == key:
        return previous
    c = hm.cell_size_m
    heights = np.ascontiguousarray(hm.heights_m[iy0:iy1, ix0:ix1], dtype=np.float32)
    state = np.ascontiguousarray(hm.state[iy0:iy1, ix0:ix1], dtype=np.uint8)
    swing = swing_grid(heights, state, config.swing_radius_for(robot, c), c, config.unknown_swing_height_m,
                       config.low_side_height_m)
    fp_off, fp_n = footprint_offsets(robot, config, c)
    k = config.lattice_cells
    nlx = (ix1 - ix0 + k - 1) // k
    nly = (iy1 - iy0 + k - 1) // k
    shape = (config.yaw_bins, nly, nlx)
    return TerrainModel(
        box=clipped, origin_xy=(hm.origin_xy[0] + ix0 * c, hm.origin_xy[1] + iy0 * c), cell_size_m=c, k=k,
        heights=heights, state=state, swing=swing, fp_off=fp_off, fp_n=fp_n,
        fh_status=np.zeros(shape, np.int8), fh_z=np.zeros(shape, np.float32),
        fh_cost=np.zeros(shape, np.float32), key=key, support_tol_m=noise_support_tol_m(hm, config, clipped))


def evaluate_pose(hm: HeightMap, x_m: float, y_m: float, yaw_rad: float, robot: RobotSpec,
                  config: TerrainConfig) -> tuple[bool, float, float]:
    """Evaluate a sole centred in the map cell holding ``(x_m, y_m)`` at the yaw bin nearest ``yaw_rad``.

    Returns:
        (feasible, z_m, location cost) as the search computes them, with the whole map as the window.
    """
    c = hm.cell_size_m
    cx = int(math.floor((x_m - hm.origin_xy[0]) / c))
    cy = int(math.floor((y_m - hm.origin_xy[1]) / c))
    fp_off, fp_n = footprint_offsets(robot, config, c)
    ok, z, cost = eval_foothold(np.ascontiguousarray(hm.heights_m, dtype=np.float32),
                                np.ascontiguousarray(hm.state, dtype=np.uint8), cx, cy,
                                config.yaw_bin(yaw_rad), fp_off, fp_n, noise_support_tol_m(hm, config),
                                config.min_support_fraction, config.max_unknown_fraction,
                                config.support_weight, config.roughness_weight)
    return bool(ok), float(z), float(cost)


__all__ = ["SURFACE", "TerrainConfig", "TerrainModel", "build_terrain_model", "eval_foothold", "evaluate_pose",
           "footprint_offsets", "noise_support_tol_m", "swing_clear", "swing_grid"]
