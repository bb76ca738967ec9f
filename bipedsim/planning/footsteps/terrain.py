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
    * footing (:func:`~bipedsim.planning.kernels.foothold.foothold_terms`): the sole rests flat on its highest
      cell, or tilted on the best-fit plane of the cells under it lifted to its highest cell above that plane,
      whichever supports more of the sole (tilted only up to ``max_slope_rad``); a tilted foot's pitch and roll
      follow that plane (:attr:`Foothold.pitch_rad`, :attr:`Foothold.roll_rad`);
    * cost = ``support_weight * (1 - support) + roughness_weight * (mean gap between the resting plane and the
      terrain) + slope_weight * slope [rad] + bump_weight * (largest bump above the best-fit plane) [m]``.

Swing clearance: the swing foot's centre moves on the straight segment from its old to its new foothold; at
samples one map cell apart, the highest terrain within ``swing_radius_m`` (a disc) must stay at most
``robot.step_over_height_m`` above the higher of the two footholds. UNKNOWN cells count as
``unknown_swing_fraction`` of the step-over height (sampling gaps in a sensed map, mostly at height edges
that hole filling leaves alone, would otherwise block every swing over an obstacle edge; None: never swing
through what has not been seen), SIDE cells as walls, except those seen no higher than ``low_side_fraction``
of the step-over height (None: none), which count as their own height or as an unknown cell, whichever is
higher: the front face of a low bar, seen from the side, is not a wall. Footholds never stand on unknown cells
either way.

Body clearance: the body stands over the feet's midpoint (the pelvis); a stance is infeasible when terrain
inside the body footprint there (the disc of ``robot.body_radius_m`` grown by half a cell diagonal, or the
box ``robot.body_box_m`` turned to the stance's yaw) rises more than ``robot.body_clearance_height_m`` (the
larger of the step-over height and the largest step up) above the higher foot: a wall or a tall obstacle, not
a step the foot may take. Unknown and SIDE cells count as in the swing check. The body grid holds, per window
cell, the highest such terrain around it minus the clearance height, so the search compares it with the
higher foot; ``check_body`` False turns the check off.

Per window, :class:`TerrainModel` holds the map cells of the window, the swing grid (the disc max-filter of
the heights, :func:`disc_max_filter`), the body grid and lazily filled per-yaw-bin foothold grids (feasibility,
cost, height), filled by the compiled search on first use of a lattice point. A model is reused while the map
version, the map object and the window are unchanged. The compiled rules are in
:mod:`bipedsim.planning.kernels.foothold`; this module is their Python side.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from bipedsim.errors import OptionsError
from bipedsim.grid import FramedRaster, GridFrame
from bipedsim.planning.footsteps.types import Foothold
from bipedsim.planning.kernels.body import body_clear
from bipedsim.planning.kernels.disc_max import strip_max_filter
from bipedsim.planning.kernels.foothold import eval_foothold, foothold_terms, swing_clear
from bipedsim.planning.kernels.footstep_astar import WindowArrays
from bipedsim.robot.spec import RobotSpec
from bipedsim.sensing.heightmap import SIDE, UNKNOWN
from bipedsim.sensing.tiled_heightmap import AnyHeightMap

#: Height used for walls (SIDE cells) and, by default, unknown cells in the swing grid [m].
WALL_HEIGHT_M = 1.0e6
#: The support tolerance widens by this many standard deviations of the sensed heights.
NOISE_SUPPORT_SIGMAS = 3.0


def map_frame(hm: AnyHeightMap) -> GridFrame:
    """The grid frame of a height map."""
    return hm.frame


def noise_support_tol_m(hm: AnyHeightMap, config: TerrainConfig, box: tuple[int, int, int, int] | None = None) -> float:
    """The support tolerance for the cells ``box`` of ``hm`` (see the module docstring) [m]."""
    return config.support_tol_m + NOISE_SUPPORT_SIGMAS * hm.height_std_m(box)


@dataclass(frozen=True)
class TerrainConfig:
    """Foothold and swing limits and weights (settable from YAML as ``footsteps.terrain.*``).

    Heights of the swing check are fractions of the robot's ``step_over_height_m``, so that one setting
    suits every robot; :meth:`unknown_swing_height_for` and :meth:`low_side_height_for` give them in metres.

    Attributes:
        yaw_bins: number of discrete foot yaws (dyaw of the footstep set is rounded to these).
        lattice_cells: map cells per lattice cell (state resolution = this times the map cell size).
        support_tol_m: a sole cell supports the foot when it is within this of the foothold height [m].
        min_support_fraction: least supported fraction of the sole for a feasible foothold.
        max_unknown_fraction: largest fraction of unknown cells allowed under the sole (0: none).
        support_weight: cost per unsupported fraction of the sole.
        roughness_weight: cost per metre of mean gap between the sole and the terrain (deviation from the
            resting plane).
        max_slope_rad: steepest plane a sole may rest on, tilted [rad] (the hard slope limit).
        slope_weight: cost per radian of slope of the resting plane.
        bump_weight: cost per metre of the largest bump under the sole (the cell highest above the best-fit
            plane).
        height_change_weight: step cost per metre of height change between stance and new foot.
        swing_radius_m: half-width of the swept swing corridor [m]; None = half the foot width + one cell.
        unknown_swing_fraction: unknown cells count as this fraction of the step-over height in the swing
            check; None: unknown cells block every swing.
        low_side_fraction: SIDE cells seen no higher than this fraction of the step-over height are low faces,
            not walls, in the swing check; None: every SIDE cell is a wall.
        check_body: check each stance's body footprint (module docstring, "Body clearance").
    """

    yaw_bins: int = 16
    lattice_cells: int = 2
    support_tol_m: float = 0.015
    min_support_fraction: float = 0.9
    max_unknown_fraction: float = 0.0
    support_weight: float = 0.3
    roughness_weight: float = 5.0
    max_slope_rad: float = 0.2
    slope_weight: float = 0.5
    bump_weight: float = 2.0
    height_change_weight: float = 1.0
    swing_radius_m: float | None = None
    unknown_swing_fraction: float | None = 0.8
    low_side_fraction: float | None = 1.0
    check_body: bool = True

    def __post_init__(self) -> None:
        for name in ("yaw_bins", "lattice_cells"):
            if getattr(self, name) < 1:
                raise OptionsError(f"footsteps.terrain.{name} must be at least 1, got {getattr(self, name)}")
        for name in ("min_support_fraction", "max_unknown_fraction"):
            if not 0.0 <= getattr(self, name) <= 1.0:
                raise OptionsError(f"footsteps.terrain.{name} must lie in [0, 1], got {getattr(self, name)}")
        for name in ("support_tol_m", "support_weight", "roughness_weight", "height_change_weight", "slope_weight",
                     "bump_weight"):
            if not getattr(self, name) >= 0.0:
                raise OptionsError(f"footsteps.terrain.{name} must be >= 0, got {getattr(self, name)}")
        if not 0.0 <= self.max_slope_rad < math.pi / 2:
            raise OptionsError(f"footsteps.terrain.max_slope_rad must lie in [0, pi/2), got {self.max_slope_rad}")
        for name in ("swing_radius_m", "unknown_swing_fraction", "low_side_fraction"):
            value = getattr(self, name)
            if value is not None and not value >= 0.0:
                raise OptionsError(f"footsteps.terrain.{name} must be >= 0 or null, got {value}")

    @classmethod
    def strict_swing(cls) -> TerrainConfig:
        """The settings with unknown cells and every SIDE cell blocking swings (used on ground-truth maps)."""
        return cls(unknown_swing_fraction=None, low_side_fraction=None)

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
        """The swing corridor's half-width [m] for ``robot`` on a map of ``cell_size_m`` cells."""
        return self.swing_radius_m if self.swing_radius_m is not None else robot.foot_width_m / 2 + cell_size_m

    def unknown_swing_height_for(self, robot: RobotSpec) -> float:
        """Height of unknown cells in the swing check [m] (``inf``: they block)."""
        if self.unknown_swing_fraction is None:
            return math.inf
        return self.unknown_swing_fraction * robot.step_over_height_m

    def low_side_height_for(self, robot: RobotSpec) -> float | None:
        """SIDE cells up to this height are low faces in the swing check [m]; None: every SIDE cell is a wall."""
        if self.low_side_fraction is None:
            return None
        return self.low_side_fraction * robot.step_over_height_m


def footprint_offsets(robot: RobotSpec, config: TerrainConfig, cell_size_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Map-cell offsets of the sole, per yaw bin, relative to the cell holding the foothold centre
    (:func:`sole_offsets` of the robot's sole and the config's yaw bins)."""
    return sole_offsets(robot.foot_length_m, robot.foot_width_m, config.yaw_bins, config.yaw_step_rad, cell_size_m)


def sole_offsets(foot_length_m: float, foot_width_m: float, yaw_bins: int, yaw_step_rad: float,
                 cell_size_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Map-cell offsets of a ``foot_length_m`` x ``foot_width_m`` sole, per yaw bin (bin ``b`` at yaw
    ``b * yaw_step_rad``), relative to the cell holding the sole's centre: the cells whose centres lie in it.

    Returns:
        offsets: (yaw_bins, m, 2) int32 ``(dix, diy)``, padded with zeros past ``counts[b]``.
        counts: (yaw_bins,) int32 number of valid offsets per bin.
    """
    half_l, half_w = foot_length_m / 2, foot_width_m / 2
    reach = int(math.ceil(math.hypot(half_l, half_w) / cell_size_m)) + 1
    d = np.arange(-reach, reach + 1)
    gx, gy = np.meshgrid(d, d)
    px, py = gx.ravel() * cell_size_m, gy.ravel() * cell_size_m
    per_bin = []
    for b in range(yaw_bins):
        yaw = b * yaw_step_rad
        c, s = math.cos(yaw), math.sin(yaw)
        u = c * px + s * py
        v = -s * px + c * py
        inside = (np.abs(u) <= half_l + 1e-9) & (np.abs(v) <= half_w + 1e-9)
        per_bin.append(np.stack([gx.ravel()[inside], gy.ravel()[inside]], axis=1))
    m = max(len(p) for p in per_bin)
    offsets = np.zeros((yaw_bins, m, 2), np.int32)
    counts = np.zeros(yaw_bins, np.int32)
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
    return disc_max_filter(h, radius_m, cell_size_m)


def disc_max_filter(values: np.ndarray, radius_m: float, cell_size_m: float) -> np.ndarray:
    """``ndimage.maximum_filter(values, footprint=disc_footprint(...), mode="nearest")``, computed fast.

    The disc is a stack of row strips: a running maximum along the rows, widened one cell at a time, then the
    maximum of the strips shifted by their row offsets (:mod:`bipedsim.planning.kernels.disc_max`; equal to the
    2-D filter, tested; far cheaper).

    Args:
        values: (ny, nx) float array.
        radius_m: disc radius [m]; cell_size_m: cell size [m].

    Returns:
        (ny, nx) array of the same dtype.
    """
    fp = disc_footprint(radius_m, cell_size_m)
    if fp.shape[0] == 1:
        return values.copy()
    halves = (fp.sum(axis=1) // 2).astype(np.int64)
    return strip_max_filter(np.ascontiguousarray(values), halves)


def box_footprint(length_m: float, width_m: float, yaw_rad: float, cell_size_m: float) -> np.ndarray:
    """(2r+1, 2r+1) bool: cells whose centres lie in the box ``length_m`` x ``width_m`` turned by ``yaw_rad``."""
    half_l, half_w = length_m / 2, width_m / 2
    r = int(math.ceil(math.hypot(half_l, half_w) / cell_size_m))
    d = np.arange(-r, r + 1) * cell_size_m
    px, py = np.meshgrid(d, d)
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    u, v = c * px + s * py, -s * px + c * py
    return np.asarray((np.abs(u) <= half_l + 1e-9) & (np.abs(v) <= half_w + 1e-9))


def body_grid(heights_m: np.ndarray, state: np.ndarray, robot: RobotSpec, config: TerrainConfig,
              cell_size_m: float) -> np.ndarray:
    """The window's body grid (module docstring, "Body clearance").

    Args:
        heights_m: (ny, nx) float heights; state: (ny, nx) uint8 cell states.
        robot: the robot (body footprint, clearance height); config: the terrain settings.
        cell_size_m: cell size [m].

    Returns:
        (body_bins, ny, nx) float32: the highest terrain in the body footprint around each cell minus the
        clearance height; one bin for a disc, ``config.yaw_bins`` for a box (the stance's yaw bin).
        ``check_body`` False: all ``-inf``, one bin.
    """
    ny, nx = heights_m.shape
    if not config.check_body:
        return np.full((1, ny, nx), -np.inf, np.float32)
    h = heights_m.astype(np.float32, copy=True)
    unknown = min(config.unknown_swing_height_for(robot), WALL_HEIGHT_M)
    side = state == SIDE
    low_side = config.low_side_height_for(robot)
    if low_side is not None:
        low = side & (h <= low_side)
        h[low] = np.maximum(h[low], unknown)
        side &= ~low
    h[side] = WALL_HEIGHT_M
    h[state == UNKNOWN] = unknown
    clearance = np.float32(robot.body_clearance_height_m)
    if robot.body_box_m is None:
        # the disc grows by half a cell diagonal: the midpoint may lie anywhere in the cell it is looked up in
        radius_m = robot.body_radius_m + cell_size_m * math.sqrt(0.5)
        return (disc_max_filter(h, radius_m, cell_size_m) - clearance)[None]
    from scipy import ndimage  # imported on need: only a box body takes it

    out = np.empty((config.yaw_bins, ny, nx), np.float32)
    for b in range(config.yaw_bins):
        fp = box_footprint(*robot.body_box_m, b * config.yaw_step_rad, cell_size_m)
        out[b] = ndimage.maximum_filter(h, footprint=fp, mode="nearest") - clearance
    return out


@dataclass
class TerrainModel(FramedRaster):
    """One planning window's terrain arrays (see the module docstring).

    Attributes:
        box: (ix0, iy0, ix1, iy1) half-open map-cell box of the window.
        frame: the window's grid frame (its cell [0, 0] is map cell ``(ix0, iy0)``).
        k: map cells per lattice cell.
        heights: (ny, nx) float32 window heights.
        state: (ny, nx) uint8 window states.
        swing: (ny, nx) float32 swing grid.
        body: (body_bins, ny, nx) float32 body grid (:func:`body_grid`).
        fp_off, fp_n: sole offsets per yaw bin (:func:`footprint_offsets`).
        fh_status: (nly, nlx, yaw_bins) int8 lazily filled foothold state (FH_UNSEEN/FH_OK/FH_BAD).
        fh_z: (nly, nlx, yaw_bins) float32 foothold heights [m].
        fh_cost: (nly, nlx, yaw_bins) float32 location costs.
        key: what the model was built from (map identity, version, box); equal key -> reuse.
        support_tol_m: support tolerance of this window, widened for sensing noise [m].
    """

    box: tuple[int, int, int, int]
    frame: GridFrame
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
    body: np.ndarray = field(default_factory=lambda: np.full((1, 1, 1), -np.inf, np.float32))
    _arrays: WindowArrays | None = field(default=None, init=False, repr=False, compare=False)

    @property
    def arrays(self) -> WindowArrays:
        """The window's arrays as the compiled search takes them."""
        if self._arrays is None:
            self._arrays = WindowArrays(self.heights, self.state, self.swing, self.fp_off, self.fp_n,
                                        self.fh_status, self.fh_z, self.fh_cost, self.k, self.body)
        return self._arrays

    @property
    def lattice_shape(self) -> tuple[int, int]:
        """(nly, nlx)."""
        return (int(self.fh_status.shape[0]), int(self.fh_status.shape[1]))

    @property
    def lattice_cell_m(self) -> float:
        return self.k * self.cell_size_m

    def lattice_index(self, x_m: float, y_m: float) -> tuple[int, int]:
        """Nearest lattice point ``(i, j)`` of a world position (may be outside the lattice)."""
        fx, fy = self.frame.cell_coords(x_m, y_m)
        return int(math.floor((fx - 0.5) / self.k + 0.5)), int(math.floor((fy - 0.5) / self.k + 0.5))

    def lattice_xy(self, i: int, j: int) -> tuple[float, float]:
        """World position of lattice point ``(i, j)`` (the centre of window cell ``(k*i, k*j)``) [m]."""
        x, y = self.frame.cell_center_xy(self.k * i, self.k * j)
        return float(x), float(y)

    def in_lattice(self, i: int, j: int) -> bool:
        nly, nlx = self.lattice_shape
        return 0 <= i < nlx and 0 <= j < nly

    def to_cells(self, x_m: float, y_m: float) -> tuple[float, float]:
        """World position -> continuous window cell coordinates."""
        return self.frame.cell_coords(x_m, y_m)


def build_terrain_model(hm: AnyHeightMap, box: tuple[int, int, int, int], robot: RobotSpec,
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
           robot.foot_width_m, robot.step_over_height_m, robot.body_radius_m, robot.body_box_m, robot.max_step_up_m)
    if previous is not None and previous.key == key:
        return previous
    c = hm.cell_size_m
    window = hm.window(clipped)
    heights = np.ascontiguousarray(window.heights_m, dtype=np.float32)
    state = np.ascontiguousarray(window.state, dtype=np.uint8)
    swing = swing_grid(heights, state, config.swing_radius_for(robot, c), c, config.unknown_swing_height_for(robot),
                       config.low_side_height_for(robot))
    fp_off, fp_n = footprint_offsets(robot, config, c)
    k = config.lattice_cells
    nlx = (ix1 - ix0 + k - 1) // k
    nly = (iy1 - iy0 + k - 1) // k
    shape = (nly, nlx, config.yaw_bins)
    return TerrainModel(
        box=clipped, frame=map_frame(hm).window(clipped), k=k,
        heights=heights, state=state, swing=swing, fp_off=fp_off, fp_n=fp_n,
        fh_status=np.zeros(shape, np.int8), fh_z=np.zeros(shape, np.float32),
        fh_cost=np.zeros(shape, np.float32), key=key, support_tol_m=noise_support_tol_m(hm, config, clipped),
        body=body_grid(heights, state, robot, config, c))


def evaluate_pose(hm: AnyHeightMap, x_m: float, y_m: float, yaw_rad: float, robot: RobotSpec,
                  config: TerrainConfig) -> tuple[bool, float, float]:
    """Evaluate a sole centred in the map cell holding ``(x_m, y_m)`` at the yaw bin nearest ``yaw_rad``.

    Returns:
        (feasible, z_m, location cost) as the search computes them, with the whole map as the window.
    """
    terms = footing(hm, x_m, y_m, yaw_rad, robot, config)
    return (False, 0.0, 0.0) if terms is None else (True, terms.z_m, terms.cost)


@dataclass(frozen=True)
class Footing:
    """How a sole rests on the terrain and its location cost terms (the search's own numbers).

    Attributes:
        z_m: height of the resting plane at the sole centre [m].
        support: supported fraction of the sole.
        slope_rad: slope of the resting plane (0 for a flat footing).
        roughness_m: mean gap between the resting plane and the terrain [m].
        bump_m: the largest bump under the sole: the cell highest above the best-fit plane [m].
        pitch_rad, roll_rad: the sole's tilt about its own y (toe down positive) and x (left edge up positive)
            axes that puts it on the resting plane.
        cost: the location cost (weighted sum of the terms).
    """

    z_m: float
    support: float
    slope_rad: float
    roughness_m: float
    bump_m: float
    pitch_rad: float
    roll_rad: float
    cost: float

    def as_dict(self) -> dict[str, float]:
        """The terms for reports, rounded."""
        return {"support": round(self.support, 4), "slope_rad": round(self.slope_rad, 4),
                "roughness_m": round(max(0.0, self.roughness_m), 5), "bump_m": round(max(0.0, self.bump_m), 5),
                "cost": round(self.cost, 5)}


def plane_tilt_rad(gx: float, gy: float, yaw_rad: float) -> tuple[float, float]:
    """``(pitch, roll)`` [rad] of a sole at ``yaw_rad`` resting on a plane of gradient ``(dz/dx, dz/dy)``.

    The sole frame is ``Rz(yaw) @ Ry(pitch) @ Rx(roll)``; its x axis then runs up the plane's slope along the
    foot and its y axis along the plane across it.
    """
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    gu, gv = c * gx + s * gy, -s * gx + c * gy
    pitch = -math.atan(gu)
    roll = math.atan(gv * math.cos(pitch))
    return pitch, roll


def lattice_tilt_rad(model: TerrainModel, i: int, j: int, b: int, config: TerrainConfig) -> tuple[float, float]:
    """``(pitch, roll)`` [rad] of the sole at lattice point ``(i, j)``, yaw bin ``b`` of a window (0, 0: flat)."""
    ok, _, _, _, _, _, gx, gy = foothold_terms(model.heights, model.state, model.k * i, model.k * j, b, model.fp_off,
                                               model.fp_n, model.support_tol_m, config.min_support_fraction,
                                               config.max_unknown_fraction, model.cell_size_m, config.max_slope_rad)
    if not ok or (gx == 0.0 and gy == 0.0):
        return 0.0, 0.0
    return plane_tilt_rad(gx, gy, config.bin_yaw_rad(b))


def footing(hm: AnyHeightMap, x_m: float, y_m: float, yaw_rad: float, robot: RobotSpec,
            config: TerrainConfig, support_tol_m: float | None = None) -> Footing | None:
    """The footing of a sole centred in the map cell holding ``(x_m, y_m)`` at the yaw bin nearest ``yaw_rad``
    (None: infeasible), with the whole map as the window (read over the sole's cells only, which is the
    same); ``support_tol_m``: the map's :func:`noise_support_tol_m` when the caller has it (None: computed
    here, a pass over the whole map)."""
    cx, cy = map_frame(hm).cell_of(x_m, y_m)
    fp_off, fp_n = _sole_offsets(robot.foot_length_m, robot.foot_width_m, config.yaw_bins, config.yaw_step_rad,
                                 hm.cell_size_m)
    b = config.yaw_bin(yaw_rad)
    reach = int(np.abs(fp_off).max()) + 1
    ox, oy = max(0, cx - reach), max(0, cy - reach)
    sole = hm.window((ox, oy, cx + reach + 1, cy + reach + 1))
    heights = np.ascontiguousarray(sole.heights_m, dtype=np.float32)
    state = np.ascontiguousarray(sole.state, dtype=np.uint8)
    cx, cy = cx - ox, cy - oy
    tol = noise_support_tol_m(hm, config) if support_tol_m is None else support_tol_m
    ok, z, cost = eval_foothold(heights, state, cx, cy, b, fp_off, fp_n, tol, config.min_support_fraction,
                                config.max_unknown_fraction, config.support_weight, config.roughness_weight,
                                hm.cell_size_m, config.max_slope_rad, config.slope_weight, config.bump_weight)
    if not ok:
        return None
    _, _, frac, slope, rough, bump, gx, gy = foothold_terms(
        heights, state, cx, cy, b, fp_off, fp_n, tol, config.min_support_fraction, config.max_unknown_fraction,
        hm.cell_size_m, config.max_slope_rad)
    pitch, roll = plane_tilt_rad(gx, gy, config.bin_yaw_rad(b))
    return Footing(float(z), float(frac), float(slope), float(rough), float(bump), pitch, roll, float(cost))


#: :func:`footprint_offsets` by what they depend on (sole length and width, yaw bins, bin step, cell size).
_SOLE_OFFSETS: dict[tuple[float, float, int, float, float], tuple[np.ndarray, np.ndarray]] = {}


def _sole_offsets(foot_length_m: float, foot_width_m: float, yaw_bins: int, yaw_step_rad: float,
                  cell_size_m: float) -> tuple[np.ndarray, np.ndarray]:
    """:func:`sole_offsets`, kept for the next foothold (the caller must not change them)."""
    key = (foot_length_m, foot_width_m, yaw_bins, yaw_step_rad, cell_size_m)
    hit = _SOLE_OFFSETS.get(key)
    if hit is None:
        if len(_SOLE_OFFSETS) >= 8:
            _SOLE_OFFSETS.clear()
        hit = _SOLE_OFFSETS[key] = sole_offsets(*key)
    return hit


def foothold_is_feasible(heightmap: AnyHeightMap, foothold: Foothold, robot: RobotSpec,
                         terrain: TerrainConfig | None = None) -> bool:
    """Whether the sole at ``foothold`` is a feasible foothold on ``heightmap`` (the search's own test)."""
    return evaluate_pose(heightmap, foothold.x_m, foothold.y_m, foothold.yaw_rad, robot,
                         terrain or TerrainConfig())[0]


def foothold_cost(heightmap: AnyHeightMap, foothold: Foothold, robot: RobotSpec,
                  terrain: TerrainConfig | None = None) -> tuple[float, float] | None:
    """``(z_m, location cost)`` of a feasible foothold, None when infeasible."""
    ok, z, c = evaluate_pose(heightmap, foothold.x_m, foothold.y_m, foothold.yaw_rad, robot,
                             terrain or TerrainConfig())
    return (z, c) if ok else None


def swing_is_clear(heightmap: AnyHeightMap, start: Foothold, end: Foothold, robot: RobotSpec,
                   terrain: TerrainConfig | None = None) -> bool:
    """Whether the swing from ``start`` to ``end`` clears the terrain (the search's own test).

    The foothold heights are taken from the feet themselves (``z_m``); ``terrain`` None: the strictest
    swing settings (:meth:`TerrainConfig.strict_swing`: unknown and SIDE cells block).
    """
    cfg = terrain or TerrainConfig.strict_swing()
    frame = map_frame(heightmap)
    c = frame.cell_size_m
    r = cfg.swing_radius_for(robot, c)
    margin = int(math.ceil(r / c)) + 2
    ax, ay = frame.cell_coords(start.x_m, start.y_m)
    bx, by = frame.cell_coords(end.x_m, end.y_m)
    ix0 = max(0, int(math.floor(min(ax, bx))) - margin)
    iy0 = max(0, int(math.floor(min(ay, by))) - margin)
    ix1 = min(frame.nx, int(math.floor(max(ax, bx))) + margin + 1)
    iy1 = min(frame.ny, int(math.floor(max(ay, by))) + margin + 1)
    if ix1 <= ix0 or iy1 <= iy0:
        return False
    near = heightmap.window((ix0, iy0, ix1, iy1))
    grid = swing_grid(near.heights_m, near.state, r, c,
                      cfg.unknown_swing_height_for(robot), cfg.low_side_height_for(robot))
    limit = max(start.z_m, end.z_m) + robot.step_over_height_m
    return bool(swing_clear(grid, ax - ix0, ay - iy0, bx - ix0, by - iy0, limit))


def body_is_clear(heightmap: AnyHeightMap, a: Foothold, b: Foothold, robot: RobotSpec,
                  terrain: TerrainConfig | None = None) -> bool:
    """Whether the stance of feet ``a`` and ``b`` keeps its body clear of the terrain (the search's own test).

    The foot heights are taken from the feet (``z_m``); ``terrain`` None: the strictest swing settings
    (:meth:`TerrainConfig.strict_swing`: unknown and SIDE cells are walls).
    """
    cfg = terrain or TerrainConfig.strict_swing()
    frame = map_frame(heightmap)
    c = frame.cell_size_m
    reach = robot.body_radius_m if robot.body_box_m is None else math.hypot(*robot.body_box_m) / 2
    margin = int(math.ceil(reach / c)) + 2
    ax, ay = frame.cell_coords(a.x_m, a.y_m)
    bx, by = frame.cell_coords(b.x_m, b.y_m)
    mx, my = int(math.floor(0.5 * (ax + bx))), int(math.floor(0.5 * (ay + by)))
    ix0, iy0 = max(0, mx - margin), max(0, my - margin)
    ix1, iy1 = min(frame.nx, mx + margin + 1), min(frame.ny, my + margin + 1)
    if ix1 <= ix0 or iy1 <= iy0:
        return False
    near = heightmap.window((ix0, iy0, ix1, iy1))
    grid = body_grid(near.heights_m, near.state, robot, cfg, c)
    return bool(body_clear(grid, ax - ix0, ay - iy0, a.z_m, cfg.yaw_bin(a.yaw_rad), bx - ix0, by - iy0, b.z_m,
                           cfg.yaw_bin(b.yaw_rad), cfg.yaw_bins))
