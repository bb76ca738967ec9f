"""A footstep set derived from the robot's kinematics (``bipedsim robot footsteps``).

Candidate landings of the LEFT swing foot relative to the RIGHT stance foot lie on the footstep planner's
lattice: ``dx`` and ``dy`` multiples of ``lattice_m``, ``dyaw`` multiples of ``yaw_step_rad`` up to
``max_turn_steps`` of them. A candidate is kept when

- its sole rectangle stays ``foot_gap_m`` clear of the stance foot's (a rectangle grown by the gap on every
  side, tested with separating axes);
- the walking step to it from the nominal stance (right foot at the origin, left foot ``stance_width`` to its
  left, as :mod:`bipedsim.robot.reach_check` steps it) is reachable by the leg IK at every pose, with every leg
  joint at least ``joint_margin_rad`` inside its URDF limits, and the pelvis never lower than
  ``max_pelvis_drop`` (a fraction of its standing height) below where it stands, on a level floor: the pelvis
  planner lowers the pelvis when a leg would stretch too far, so a step that makes it crouch is beyond the
  legs' comfortable reach;
- the same step is reachable landing ``max_step_up`` higher and ``max_step_down`` lower (so that
  ``bipedsim robot check`` passes the derived set).

The search walks out from ``dx = 0`` along each ``(dy, dyaw)`` line and stops at the first unreachable
landing each way (the reachable region is taken to be star-shaped around the in-place step).

Each kept landing is costed ``base_cost + length_cost_per_m * length + turn_cost_per_rad * |dyaw|``, where
``length`` is its distance from the in-place landing ``(0, nominal_dy)`` (backward steps count
``backward_factor`` times), ``nominal_dy`` being the stance width on the lattice.

The set of ``count`` is the in-place step, the extremes (longest forward and backward step, widest and
narrowest side step, sharpest turn out and in, each the cheapest of its kind) and then farthest-point sampling
in ``(dx, dy, dyaw)`` scaled by the kept landings' extent, ties broken by cost and then by grid order. The
whole derivation is deterministic.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from bipedsim.robot.biped import BipedPose, KinematicBiped
from bipedsim.robot.reach_check import step_from_nominal_stance
from bipedsim.robot.spec_types import Footstep

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class DerivationConfig:
    """How a footstep set is derived (see the module docstring).

    Attributes:
        count: size of the set.
        lattice_m: the planner's lattice spacing [m]; every ``dx``/``dy`` is a multiple of it.
        yaw_step_rad: the planner's yaw bin [rad]; every ``dyaw`` is a multiple of it.
        max_turn_steps: largest ``|dyaw|`` in yaw bins.
        foot_gap_m: least clearance between the two sole rectangles [m].
        joint_margin_rad: least distance of every leg joint from its limits on a level step [rad].
        max_pelvis_drop: largest dip of the pelvis below its standing height during a level step, as a
            fraction of that height.
        frames: poses per step checked by the IK.
        base_cost: cost of every step (of stepping in place).
        length_cost_per_m: cost per metre of the landing's distance from the in-place landing.
        backward_factor: a backward step's length costs this many times more.
        turn_cost_per_rad: cost per radian of turning.
    """

    count: int = 20
    lattice_m: float = 0.04
    yaw_step_rad: float = 2.0 * math.pi / 16
    max_turn_steps: int = 2
    foot_gap_m: float = 0.02
    joint_margin_rad: float = 0.05
    max_pelvis_drop: float = 0.02
    frames: int = 8
    base_cost: float = 0.10
    length_cost_per_m: float = 1.0
    backward_factor: float = 1.5
    turn_cost_per_rad: float = 0.2

    def __post_init__(self) -> None:
        if self.count < 1:
            raise ValueError(f"count must be at least 1, got {self.count}")
        if not (self.lattice_m > 0 and self.yaw_step_rad > 0):
            raise ValueError("lattice_m and yaw_step_rad must be positive")


@dataclass(frozen=True)
class Landing:
    """A kept candidate: lattice indices, pose and cost of the landing, and its IK margin.

    Attributes:
        i, j, k: ``dx = i * lattice_m``, ``dy = j * lattice_m``, ``dyaw = k * yaw_step_rad``.
        dx_m, dy_m, dyaw_rad: the landing of the left swing foot in the right stance foot's frame [m, rad].
        cost: the transition's cost.
        margin_rad: least distance of a leg joint from its limits over the level step [rad].
        pelvis_drop_m: largest dip of the pelvis below its standing height over the level step [m].
    """

    i: int
    j: int
    k: int
    dx_m: float
    dy_m: float
    dyaw_rad: float
    cost: float
    margin_rad: float
    pelvis_drop_m: float

    def footstep(self) -> Footstep:
        """The landing as a footstep of the robot's set (values rounded to 0.1 mm and 0.1 mrad)."""
        return Footstep(round(self.dx_m, 4), round(self.dy_m, 4), round(self.dyaw_rad, 4), round(self.cost, 3))


@dataclass(frozen=True)
class Derivation:
    """A derived footstep set and what it was chosen from.

    Attributes:
        footsteps: the chosen set, in the order chosen.
        kept: every landing that passed the checks.
        tried: candidates checked by the IK.
    """

    footsteps: tuple[Footstep, ...]
    kept: tuple[Landing, ...]
    tried: int


def rectangle_corners(x_m: float, y_m: float, yaw_rad: float, length_m: float, width_m: float) -> np.ndarray:
    """(4, 2) float64 corners of a rectangle centred at ``(x_m, y_m)`` [m], its length along ``yaw_rad``."""
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    hl, hw = length_m / 2, width_m / 2
    local = np.array([[hl, hw], [-hl, hw], [-hl, -hw], [hl, -hw]])
    return local @ np.array([[c, s], [-s, c]]) + np.array([x_m, y_m])


def rectangles_overlap(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether two convex quadrilaterals (4, 2) overlap (separating-axis test; touching counts as overlap)."""
    for poly in (a, b):
        edges = np.roll(poly, -1, axis=0) - poly
        for ex, ey in edges:
            axis = np.array([-ey, ex])
            pa, pb = a @ axis, b @ axis
            if pa.max() < pb.min() or pb.max() < pa.min():
                return False
    return True


def feet_collide(dx_m: float, dy_m: float, dyaw_rad: float, length_m: float, width_m: float, gap_m: float) -> bool:
    """Whether the landing's sole comes within ``gap_m`` of the stance sole at the origin (yaw 0)."""
    stance = rectangle_corners(0.0, 0.0, 0.0, length_m + 2 * gap_m, width_m + 2 * gap_m)
    return rectangles_overlap(stance, rectangle_corners(dx_m, dy_m, dyaw_rad, length_m, width_m))


def _margin(biped: KinematicBiped, poses: list[BipedPose]) -> float:
    """Least distance of any leg joint from its limits over ``poses`` [rad] (-inf when a pose is unreachable)."""
    if not all(p.reachable for p in poses):
        return -math.inf
    margin = math.inf
    for chain in biped.robot.chains.values():
        for n, lo, hi in zip(chain.joint_names, chain.lower_rad, chain.upper_rad, strict=True):
            q = np.array([p.joint_angles_rad[n] for p in poses])
            margin = min(margin, float(np.min(q - lo)), float(np.min(hi - q)))
    return margin


def landing_cost(dx_m: float, dy_m: float, dyaw_rad: float, nominal_dy_m: float, cfg: DerivationConfig) -> float:
    """Cost of a landing (module docstring)."""
    length = math.hypot(dx_m * (cfg.backward_factor if dx_m < 0 else 1.0), dy_m - nominal_dy_m)
    return cfg.base_cost + cfg.length_cost_per_m * length + cfg.turn_cost_per_rad * abs(dyaw_rad)


def kept_landings(biped: KinematicBiped, cfg: DerivationConfig) -> tuple[list[Landing], int]:
    """Every candidate that passes the collision and IK checks (module docstring), and the number IK-checked."""
    robot = biped.robot
    lat = cfg.lattice_m
    nominal_j = int(math.floor(robot.stance_width_m / lat + 0.5))
    nominal_dy = nominal_j * lat
    max_i = int(math.floor(2 * robot.legs.reach / lat))
    min_j = int(math.ceil(robot.foot_width_m / lat - 1e-9))
    max_j = nominal_j + max_i
    heights = sorted({robot.max_step_up_m, -robot.max_step_down_m} - {0.0})
    w = robot.stance_width_m / 2
    standing_z = float(biped.stance_pose((0.0, w, 0.0, 0.0), (0.0, -w, 0.0, 0.0)).position_pelvis_in_world[2])
    max_drop = cfg.max_pelvis_drop * standing_z
    tried = 0
    kept: list[Landing] = []

    def check(i: int, j: int, k: int) -> Landing | None:
        nonlocal tried
        dx, dy, dyaw = i * lat, j * lat, k * cfg.yaw_step_rad
        tried += 1
        level = step_from_nominal_stance(biped, dx, dy, dyaw, 0.0, cfg.frames)
        margin = _margin(biped, level)
        drop = standing_z - min(float(p.position_pelvis_in_world[2]) for p in level)
        if margin < cfg.joint_margin_rad or drop > max_drop:
            return None
        for dz in heights:
            if not all(p.reachable for p in step_from_nominal_stance(biped, dx, dy, dyaw, dz, cfg.frames)):
                return None
        return Landing(i, j, k, dx, dy, dyaw, landing_cost(dx, dy, dyaw, nominal_dy, cfg), margin, drop)

    def collides(i: int, j: int, k: int) -> bool:
        return feet_collide(i * lat, j * lat, k * cfg.yaw_step_rad, robot.foot_length_m, robot.foot_width_m,
                            cfg.foot_gap_m)

    for k in range(-cfg.max_turn_steps, cfg.max_turn_steps + 1):
        for j in range(min_j, max_j + 1):
            line: list[Landing] = []
            reached_any = False
            for direction in (1, -1):
                i = 0 if direction == 1 else -1
                while abs(i) <= max_i:
                    if not collides(i, j, k):
                        got = check(i, j, k)
                        if got is None:
                            break
                        reached_any = True
                        line.append(got)
                    i += direction
            kept.extend(sorted(line, key=lambda la: la.i))
            if not reached_any and j > nominal_j:
                break  # wider still is out of reach
    log.info("%d landings kept of %d checked by the IK", len(kept), tried)
    return kept, tried


def _extremes(kept: list[Landing], nominal_j: int) -> list[Landing]:
    """The in-place step and the extreme steps of each kind, the cheapest of each (module docstring)."""
    def pick(cands: list[Landing], key: Callable[[Landing], float]) -> Landing | None:
        return min(cands, key=lambda la: (key(la), la.cost, la.k, la.j, la.i)) if cands else None

    straight = [la for la in kept if la.k == 0]
    ahead = [la for la in straight if la.j == nominal_j]
    side = [la for la in straight if la.i == 0]
    out = [pick(kept, lambda la: abs(la.i) + abs(la.j - nominal_j) + abs(la.k)),
           pick(ahead, lambda la: -la.i), pick(ahead, lambda la: la.i),
           pick(side, lambda la: -la.j), pick(side, lambda la: la.j),
           pick(kept, lambda la: -la.k), pick(kept, lambda la: la.k)]
    seen: list[Landing] = []
    for la in out:
        if la is not None and la not in seen:
            seen.append(la)
    return seen


def spread_selection(kept: list[Landing], count: int, nominal_j: int) -> list[Landing]:
    """``count`` landings: the extremes, then farthest-point sampling (module docstring)."""
    if not kept:
        return []
    chosen = _extremes(kept, nominal_j)[:count]
    pts = np.array([[la.dx_m, la.dy_m, la.dyaw_rad] for la in kept])
    span = pts.max(axis=0) - pts.min(axis=0)
    pts = pts / np.where(span > 0, span, 1.0)
    index = {id(la): n for n, la in enumerate(kept)}
    dist = np.full(len(kept), np.inf)
    for la in chosen:
        dist = np.minimum(dist, np.linalg.norm(pts - pts[index[id(la)]], axis=1))
    costs = np.array([la.cost for la in kept])
    while len(chosen) < min(count, len(kept)):
        # farthest first; among (nearly) equally far ones the cheapest, then the first in grid order
        far = float(dist.max())
        if far <= 0.0:
            break
        ties = np.flatnonzero(dist >= far - 1e-9)
        n = int(ties[np.argmin(costs[ties])])
        chosen.append(kept[n])
        dist = np.minimum(dist, np.linalg.norm(pts - pts[n], axis=1))
    return chosen


def derive_footsteps(biped: KinematicBiped, cfg: DerivationConfig | None = None) -> Derivation:
    """Derive a footstep set for ``biped.robot`` (module docstring).

    Args:
        biped: the robot loaded in a PyBullet client (its pose is changed).
        cfg: derivation settings.

    Returns:
        The derivation; ``footsteps`` is empty when no landing passed the checks.
    """
    cfg = cfg or DerivationConfig()
    kept, tried = kept_landings(biped, cfg)
    nominal_j = int(math.floor(biped.robot.stance_width_m / cfg.lattice_m + 0.5))
    chosen = spread_selection(kept, cfg.count, nominal_j)
    return Derivation(tuple(la.footstep() for la in chosen), tuple(kept), tried)
