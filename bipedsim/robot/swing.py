"""Swing-foot and pelvis trajectories for one step of the kinematic biped (pure numpy).

A step is parameterised by its phase ``s`` in [0, 1]. The swing foot travels horizontally (position and
yaw, minimum-jerk progress ``h(s)``) during ``[move_start, move_end]``; its sole height is the straight
line between the two footholds' heights at that progress plus a lift ``L * w(s)``, where the envelope ``w``
rises during ``[0, lift_phase]``, holds 1, and falls during ``[1 - lift_phase, 1]``. The lift ``L`` is the
lowest that keeps the sole ``margin_m`` above every terrain cell its (slightly inflated) footprint sweeps,
apart from the cells of the footholds it leaves and lands on, and at least ``min_lift_m``.

The pelvis moves from its standing pose over the old pair of feet to the one over the new pair, swaying
towards the stance foot mid-step; its height follows the feet and is lowered wherever a leg would otherwise
be stretched beyond ``reach_fraction`` of its length.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import numpy as np

from bipedsim.angles import wrap_angle
from bipedsim.robot.footpose import FootPose
from bipedsim.robot.leg_ik import position_ankle_in_sole, position_hip_in_pelvis
from bipedsim.robot.spec_types import LegGeometry
from bipedsim.sensing.heightmap import UNKNOWN
from bipedsim.sensing.tiled_heightmap import AnyHeightMap

log = logging.getLogger(__name__)

#: Swept terrain is cleared by raising the apex only where the lift weight is at least this (near the
#: footholds the foot cannot rise fast enough; such steps are flagged infeasible instead).
MIN_LIFT_WEIGHT = 0.1
#: The lift never exceeds the largest clearance the swept terrain asks for by more than this [m].
MAX_EXTRA_APEX_M = 0.15


@dataclass(frozen=True)
class SwingConfig:
    """Swing-foot settings.

    Attributes:
        min_lift_m: the foot rises at least this far above the line between the footholds [m].
        margin_m: sole clearance above the swept terrain [m].
        footprint_margin_m: the footprint checked against the terrain is the sole grown by this on every
            side [m].
        lift_phase: fraction of the step spent lifting (and again lowering); at most 0.5.
        move_start, move_end: phases between which the foot travels horizontally.
        samples: phases at which the swept footprint is checked.
    """

    min_lift_m: float = 0.05
    margin_m: float = 0.03
    footprint_margin_m: float = 0.01
    lift_phase: float = 0.3
    move_start: float = 0.2
    move_end: float = 0.8
    samples: int = 96

    def __post_init__(self) -> None:
        if not 0.0 < self.lift_phase <= 0.5:
            raise ValueError(f"lift_phase must be in (0, 0.5], got {self.lift_phase}")
        if not 0.0 <= self.move_start < self.move_end <= 1.0:
            raise ValueError("need 0 <= move_start < move_end <= 1")


@dataclass(frozen=True)
class PelvisConfig:
    """Pelvis settings.

    Attributes:
        hip_above_ankle_m: nominal height of the pelvis frame (hip joints) above the mean ankle height [m];
            below the stretched leg length so the knees stay bent.
        sway_fraction: mid-step, the pelvis moves this fraction of the way towards the stance foot.
        reach_fraction: a leg is never stretched beyond this fraction of ``thigh + shin``.
    """

    hip_above_ankle_m: float = 0.55
    sway_fraction: float = 0.5
    reach_fraction: float = 0.97


@dataclass(frozen=True)
class SwingTrajectory:
    """The swing foot through one step.

    Attributes:
        phase: (n,) float64 phases in [0, 1].
        position_sole_in_world: (n, 3) float64 sole centre [m].
        yaw_rad: (n,) float64 foot yaw [rad].
        apex_z_m: highest sole height of the step [m].
        lift_m: the lift ``L`` above the line between the footholds [m].
        terrain_max_m: highest swept terrain that had to be cleared (``-inf`` when none) [m].
        within_step_over: False when that terrain stands higher than ``step_over_height_m`` above the
            higher foothold (the step should not have been planned; it is cleared anyway).
        feasible: False when some swept terrain is not cleared by ``margin_m`` (terrain right next to a
            foothold, which the foot cannot rise over in time).
    """

    phase: np.ndarray
    position_sole_in_world: np.ndarray
    yaw_rad: np.ndarray
    apex_z_m: float
    lift_m: float
    terrain_max_m: float
    within_step_over: bool
    feasible: bool


def min_jerk(t: np.ndarray | float) -> np.ndarray:
    """Minimum-jerk profile ``10t^3 - 15t^4 + 6t^5`` of ``t`` clipped to [0, 1]."""
    u = np.clip(np.asarray(t, dtype=np.float64), 0.0, 1.0)
    return u**3 * (10.0 + u * (-15.0 + 6.0 * u))


def travel_progress(phase: np.ndarray, cfg: SwingConfig) -> np.ndarray:
    """(n,) horizontal progress of the swing foot in [0, 1] at phases (n,)."""
    return min_jerk((np.asarray(phase, dtype=np.float64) - cfg.move_start) / (cfg.move_end - cfg.move_start))


def lift_envelope(phase: np.ndarray, cfg: SwingConfig) -> np.ndarray:
    """(n,) lift weight in [0, 1] at phases (n,): rises, holds 1, falls."""
    s = np.asarray(phase, dtype=np.float64)
    return np.where(s <= 0.5, min_jerk(s / cfg.lift_phase), min_jerk((1.0 - s) / cfg.lift_phase))


def horizontal_path(swing_from: FootPose, swing_to: FootPose, progress: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray]:
    """Sole xy (n, 2) and yaw (n,) at horizontal progress values (n,), yaw along the shorter way round."""
    h = np.asarray(progress, dtype=np.float64)
    a = np.array([swing_from.x_m, swing_from.y_m])
    b = np.array([swing_to.x_m, swing_to.y_m])
    xy = a[None, :] + h[:, None] * (b - a)[None, :]
    dyaw = float(wrap_angle(swing_to.yaw_rad - swing_from.yaw_rad))
    return xy, swing_from.yaw_rad + h * dyaw


def _footprint_offsets(length_m: float, width_m: float, spacing_m: float) -> np.ndarray:
    nx = max(2, int(math.ceil(length_m / spacing_m)) + 1)
    ny = max(2, int(math.ceil(width_m / spacing_m)) + 1)
    gx, gy = np.meshgrid(np.linspace(-length_m / 2, length_m / 2, nx), np.linspace(-width_m / 2, width_m / 2, ny))
    return np.stack([gx.ravel(), gy.ravel()], axis=1)


def _inside(points_xy: np.ndarray, foot: FootPose, half_l: float, half_w: float) -> np.ndarray:
    d = points_xy - np.array([foot.x_m, foot.y_m])
    c, s = math.cos(foot.yaw_rad), math.sin(foot.yaw_rad)
    u = d[..., 0] * c + d[..., 1] * s
    v = -d[..., 0] * s + d[..., 1] * c
    tol = 1e-6  # points on the foothold's own outline belong to it
    return (np.abs(u) <= half_l + tol) & (np.abs(v) <= half_w + tol)


def swept_terrain_heights(heightmap: AnyHeightMap | None, swing_from: FootPose, swing_to: FootPose,
                          foot_length_m: float, foot_width_m: float, phase: np.ndarray,
                          cfg: SwingConfig) -> np.ndarray:
    """Highest terrain (n,) under the inflated swing footprint at each phase (n,), ``-inf`` where none.

    Cells of any observed state count (SIDE cells hold a lower bound of a wall's height); UNKNOWN cells and
    cells off the map do not. Points inside the start foothold's footprint are ignored during the first
    half of the travel, points inside the landing foothold's during the second half.
    """
    s = np.asarray(phase, dtype=np.float64)
    out = np.full(len(s), -np.inf)
    if heightmap is None:
        return out
    half_l = foot_length_m / 2 + cfg.footprint_margin_m
    half_w = foot_width_m / 2 + cfg.footprint_margin_m
    offsets = _footprint_offsets(2 * half_l, 2 * half_w, min(heightmap.cell_size_m, 0.02))  # (m, 2)
    h = travel_progress(s, cfg)
    xy, yaw = horizontal_path(swing_from, swing_to, h)
    c, sn = np.cos(yaw), np.sin(yaw)
    pts = np.empty((len(s), len(offsets), 2))
    pts[..., 0] = xy[:, None, 0] + c[:, None] * offsets[None, :, 0] - sn[:, None] * offsets[None, :, 1]
    pts[..., 1] = xy[:, None, 1] + sn[:, None] * offsets[None, :, 0] + c[:, None] * offsets[None, :, 1]
    ix, iy = heightmap.cell_index(pts.reshape(-1, 2))
    ok = heightmap.in_bounds(ix, iy)
    z_flat = np.full(len(ix), -np.inf)
    heights, state = heightmap.cells_at(ix[ok], iy[ok])
    z_flat[ok] = np.where(state != UNKNOWN, heights.astype(np.float64), -np.inf)
    first_half = (h <= 0.5)[:, None]
    skip = (first_half & _inside(pts, swing_from, half_l, half_w)) | (
        ~first_half & _inside(pts, swing_to, half_l, half_w))
    out[:] = np.where(skip, -np.inf, z_flat.reshape(len(s), len(offsets))).max(axis=1)
    return out


def swing_trajectory(swing_from: FootPose, swing_to: FootPose, heightmap: AnyHeightMap | None,
                     step_over_height_m: float, foot_length_m: float, foot_width_m: float,
                     phase: np.ndarray, cfg: SwingConfig = SwingConfig(),
                     lift_m: float | None = None) -> SwingTrajectory:
    """The swing foot's sole poses at the given phases.

    Args:
        swing_from: foothold the foot leaves.
        swing_to: foothold it lands on.
        heightmap: terrain to clear (ground truth or sensed); None for a bare floor.
        step_over_height_m: the robot's step-over height; only used to flag steps over taller terrain.
        foot_length_m, foot_width_m: sole rectangle [m].
        phase: (n,) phases in [0, 1] to evaluate (phase 1 is exactly ``swing_to``).
        cfg: swing settings.
        lift_m: use this lift instead of computing it from the terrain (replaying a recorded step); the
            trajectory is then flagged within step-over height and feasible.
    """
    if lift_m is not None:
        return _trajectory(swing_from, swing_to, phase, cfg, float(lift_m), -math.inf, True, True)
    s_check = np.linspace(0.0, 1.0, cfg.samples + 1)
    terrain = swept_terrain_heights(heightmap, swing_from, swing_to, foot_length_m, foot_width_m, s_check, cfg)
    # between two check phases the foot may lie over terrain of either: demand both at each end
    terrain = np.maximum(terrain, np.maximum(np.r_[terrain[1:], -np.inf], np.r_[-np.inf, terrain[:-1]]))
    z_high = max(swing_from.z_m, swing_to.z_m)
    w = lift_envelope(s_check, cfg)
    z_base = swing_from.z_m + (swing_to.z_m - swing_from.z_m) * travel_progress(s_check, cfg)
    need = terrain + cfg.margin_m
    active = np.isfinite(terrain) & (need > z_base + 1e-9)
    use = active & (w >= MIN_LIFT_WEIGHT)
    lift = cfg.min_lift_m
    if np.any(use):
        lift = max(lift, float(np.max((need[use] - z_base[use]) / w[use])))
    if np.any(active):
        lift = min(lift, max(float(np.max(need[active] - z_base[active])), cfg.min_lift_m) + MAX_EXTRA_APEX_M)
    feasible = not bool(np.any(active & (z_base + lift * w < need - 1e-9)))
    terrain_max = float(np.max(terrain)) if np.any(np.isfinite(terrain)) else -math.inf
    within = not (terrain_max - z_high > step_over_height_m)
    if not within:
        log.warning("swing from (%.2f, %.2f) to (%.2f, %.2f) clears terrain %.3f m above the higher foot, "
                    "more than the step-over height %.3f m", swing_from.x_m, swing_from.y_m, swing_to.x_m,
                    swing_to.y_m, terrain_max - z_high, step_over_height_m)
    return _trajectory(swing_from, swing_to, phase, cfg, float(lift), terrain_max, within, feasible)


def _trajectory(swing_from: FootPose, swing_to: FootPose, phase: np.ndarray, cfg: SwingConfig, lift_m: float,
                terrain_max_m: float, within_step_over: bool, feasible: bool) -> SwingTrajectory:
    """The sole poses at ``phase`` (n,) for a given lift ``lift_m``."""
    s_check = np.linspace(0.0, 1.0, cfg.samples + 1)
    z_base = swing_from.z_m + (swing_to.z_m - swing_from.z_m) * travel_progress(s_check, cfg)
    s = np.asarray(phase, dtype=np.float64)
    xy, yaw = horizontal_path(swing_from, swing_to, travel_progress(s, cfg))
    z = swing_from.z_m + (swing_to.z_m - swing_from.z_m) * travel_progress(s, cfg) + lift_m * lift_envelope(s, cfg)
    pos = np.column_stack([xy, z])
    apex = float(np.max(z_base + lift_m * lift_envelope(s_check, cfg)))
    return SwingTrajectory(phase=s, position_sole_in_world=pos, yaw_rad=yaw, apex_z_m=apex, lift_m=lift_m,
                           terrain_max_m=terrain_max_m, within_step_over=within_step_over, feasible=feasible)


def max_hip_height(hip_xy: np.ndarray, ankle_xyz: np.ndarray, reach_m: float) -> np.ndarray:
    """Highest hip joint z (n,) that keeps hips (n, 2) within ``reach_m`` of ankles (n, 3).

    Where the horizontal distance alone exceeds the reach, the hip is put level with the ankle.
    """
    d2 = np.sum((np.asarray(hip_xy) - np.asarray(ankle_xyz)[..., :2]) ** 2, axis=-1)
    return np.asarray(ankle_xyz)[..., 2] + np.sqrt(np.maximum(reach_m**2 - d2, 0.0))


def _hips_xy(leg: LegGeometry, side: str, pelvis_xy: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    hx, hy, _ = position_hip_in_pelvis(leg, side)
    return np.column_stack([pelvis_xy[:, 0] + np.cos(yaw) * hx - np.sin(yaw) * hy,
                            pelvis_xy[:, 1] + np.sin(yaw) * hx + np.cos(yaw) * hy])


def _ankles(leg: LegGeometry, side: str, sole_xyz: np.ndarray, sole_yaw: np.ndarray) -> np.ndarray:
    """Ankle joints (n, 3) of soles at (n, 3) with yaws (n,) (flat feet)."""
    ax, ay, az = position_ankle_in_sole(leg, side)
    out = np.array(sole_xyz, dtype=np.float64, copy=True)
    if ax != 0.0 or ay != 0.0:
        c, s = np.cos(sole_yaw), np.sin(sole_yaw)
        out[:, 0] += c * ax - s * ay
        out[:, 1] += s * ax + c * ay
    out[:, 2] += az
    return out


def _pelvis_height(leg: LegGeometry, cfg: PelvisConfig, pelvis_xy: np.ndarray, yaw: np.ndarray,
                   z_nominal: np.ndarray, feet: dict[str, tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    """Nominal heights (n,) lowered so that no leg with a sole at ``feet[side]`` = (xyz (n, 3), yaw (n,)) is
    over-stretched."""
    reach = cfg.reach_fraction * leg.reach
    z = np.asarray(z_nominal, dtype=np.float64).copy()
    for side, (sole, sole_yaw) in feet.items():
        ankle = _ankles(leg, side, sole, sole_yaw)
        hip_z_in_pelvis = position_hip_in_pelvis(leg, side)[2]
        z = np.minimum(z, max_hip_height(_hips_xy(leg, side, pelvis_xy, yaw), ankle, reach) - hip_z_in_pelvis)
    return z


def nominal_pelvis_z_m(leg: LegGeometry, cfg: PelvisConfig, left_z_m: float, right_z_m: float) -> float:
    """Pelvis frame height when standing at the nominal posture on soles at heights ``left_z_m``, ``right_z_m``.

    The closed-form leg stands over the mean sole height; a leg with a home posture (``hip_above_ankle_m``)
    stands over the higher sole, so that the leg on the higher foothold is not folded beyond its ankle's
    range (the lower leg is then stretched, within ``reach_fraction``, by the reach limit).
    """
    if leg.hip_above_ankle_m is None:
        base, hip_above = (left_z_m + right_z_m) / 2, cfg.hip_above_ankle_m
    else:
        base, hip_above = max(left_z_m, right_z_m), leg.hip_above_ankle_m
    ankle_z = float(position_ankle_in_sole(leg, "left")[2])
    return base + ankle_z + hip_above - float(position_hip_in_pelvis(leg, "left")[2])


def standing_pelvis(left: FootPose, right: FootPose, leg: LegGeometry, cfg: PelvisConfig = PelvisConfig()
                    ) -> tuple[np.ndarray, float]:
    """Pelvis pose over two planted feet: midpoint, mean yaw, nominal height lowered to keep reach.

    Returns:
        ``(position_pelvis_in_world (3,), yaw_pelvis_rad)``.
    """
    yaw = left.yaw_rad + 0.5 * float(wrap_angle(right.yaw_rad - left.yaw_rad))
    xy = np.array([[(left.x_m + right.x_m) / 2, (left.y_m + right.y_m) / 2]])
    z_nom = np.array([nominal_pelvis_z_m(leg, cfg, left.z_m, right.z_m)])
    yaws = np.array([yaw])
    z = _pelvis_height(leg, cfg, xy, yaws, z_nom,
                       {"left": (left.position_in_world[None, :], np.array([left.yaw_rad])),
                        "right": (right.position_in_world[None, :], np.array([right.yaw_rad]))})
    return np.array([xy[0, 0], xy[0, 1], z[0]]), float(wrap_angle(yaw))


def pelvis_trajectory(stance: FootPose, stance_side: str, swing_from: FootPose, swing_to: FootPose,
                      swing: SwingTrajectory, leg: LegGeometry, cfg: PelvisConfig = PelvisConfig()
                      ) -> tuple[np.ndarray, np.ndarray]:
    """Pelvis poses along a step, at the swing trajectory's phases.

    Phase 0 is the standing pose over ``(stance, swing_from)`` and phase 1 the one over ``(stance, swing_to)``.

    Returns:
        ``(position_pelvis_in_world (n, 3), yaw_pelvis_rad (n,))``.
    """
    swing_side = "right" if stance_side == "left" else "left"
    feet0 = {stance_side: stance, swing_side: swing_from}
    feet1 = {stance_side: stance, swing_side: swing_to}
    p0, yaw0 = standing_pelvis(feet0["left"], feet0["right"], leg, cfg)
    p1, yaw1 = standing_pelvis(feet1["left"], feet1["right"], leg, cfg)
    s = swing.phase
    g = min_jerk(s)
    base = p0[None, :2] + g[:, None] * (p1 - p0)[None, :2]
    sway = cfg.sway_fraction * np.sin(np.pi * s) ** 2
    xy = base + sway[:, None] * (np.array([stance.x_m, stance.y_m])[None, :] - base)
    yaw = yaw0 + g * float(wrap_angle(yaw1 - yaw0))
    z_nom = p0[2] + g * (p1[2] - p0[2])
    z = _pelvis_height(leg, cfg, xy, yaw, z_nom,
                       {stance_side: (np.repeat(stance.position_in_world[None, :], len(s), axis=0),
                                      np.full(len(s), stance.yaw_rad)),
                        swing_side: (swing.position_sole_in_world, swing.yaw_rad)})
    return np.column_stack([xy, z]), np.asarray(wrap_angle(yaw), dtype=np.float64)
