"""Cameras for offscreen video: a smoothly trailing follow camera, an overhead view, and both in one frame.

A :class:`CameraView` is one pinhole camera (eye, target, up, field of view). A :class:`CameraRig` turns the
robot's pose into the list of :class:`Viewport` s that make up one video frame: one full-frame view for
``follow`` and ``overhead``; for ``both`` the follow view fills the frame and a picture-in-picture overhead view
of the whole building sits in the top-right corner.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import pybullet as p

from bipedsim.angles import wrap_angle
from bipedsim.errors import OptionsError

CAMERA_MODES = ("follow", "overhead", "both")

#: Picture-in-picture sizes and placements are rounded to this many pixels (H.264 macro blocks).
PIXEL_ALIGN = 16
#: The follow camera keeps a line of sight to this height above the robot's base [m].
SIGHT_HEIGHT_M = 1.0


@dataclass(frozen=True)
class CameraView:
    """One pinhole camera in the world frame.

    Attributes:
        eye_xyz: camera position [m].
        target_xyz: the point it looks at [m].
        up_xyz: the world direction that appears up in the image.
        fov_deg: vertical field of view [deg].
        near_m: near clipping distance [m].
        far_m: far clipping distance [m].
    """

    eye_xyz: tuple[float, float, float]
    target_xyz: tuple[float, float, float]
    up_xyz: tuple[float, float, float] = (0.0, 0.0, 1.0)
    fov_deg: float = 60.0
    near_m: float = 0.05
    far_m: float = 200.0


@dataclass(frozen=True)
class Viewport:
    """Where a view lands in the frame: pixel offset of its top-left corner and its size."""

    view: CameraView
    x_px: int
    y_px: int
    width_px: int
    height_px: int


@dataclass(frozen=True)
class FollowCameraConfig:
    """The trailing camera: behind and above the robot, smoothed.

    Attributes:
        distance_m: horizontal distance behind the robot.
        height_m: eye height above the floor.
        target_height_m: height of the point looked at, above the robot's base.
        lead_m: the target sits this far ahead of the robot, so the path ahead is in view.
        smoothing_time_s: time constant of the exponential smoothing of target and yaw (0 = rigid).
        fov_deg: vertical field of view.
        min_distance_m: the closest the camera comes when a wall behind the robot pushes it in.
        occluded_height_m: eye height above the floor when a wall hides the robot from the usual place; the
            camera rises towards it (and comes in towards ``min_distance_m``) instead of diving in close.
        occlusion_time_s: time constant of the camera's distance and height changes for a wall (in and up,
            and back out and down at half the rate), so the view never jumps.
    """

    distance_m: float = 3.2
    height_m: float = 2.8
    target_height_m: float = 0.4
    lead_m: float = 0.8
    smoothing_time_s: float = 0.6
    fov_deg: float = 60.0
    min_distance_m: float = 1.6
    occluded_height_m: float = 5.0
    occlusion_time_s: float = 0.5

    def __post_init__(self) -> None:
        if self.distance_m <= 0 or self.height_m <= 0:
            raise OptionsError("follow camera distance and height must be positive")
        if self.smoothing_time_s < 0:
            raise OptionsError("follow camera smoothing time must be >= 0")
        if not 1.0 < self.fov_deg < 170.0:
            raise OptionsError(f"follow camera field of view {self.fov_deg} deg is out of (1, 170)")


#: ``clearance(from_xyz, to_xyz) -> fraction`` of the way from ``from_xyz`` to ``to_xyz`` that is free.
Clearance = Callable[[tuple[float, float, float], tuple[float, float, float]], float]


def ray_clearance(client: int) -> Clearance:
    """A :data:`Clearance` that casts one PyBullet ray in ``client`` (overlay bodies are invisible to it)."""

    def clearance(a: tuple[float, float, float], b: tuple[float, float, float]) -> float:
        hit = p.rayTest(a, b, physicsClientId=client)[0]
        return 1.0 if hit[0] < 0 else float(hit[2])

    return clearance


class FollowCamera:
    """A camera trailing the robot with exponential smoothing of its target point and yaw.

    The first :meth:`update` snaps to the robot; later ones move a fraction ``1 - exp(-dt / tau)`` of the
    way towards it, so steps and turns become smooth camera motion. With a ``clearance`` function, a wall
    between the robot and the camera (tested by a ray from 1 m above the robot's base to the eye) makes the
    camera rise and come in a little, to the first of a few steeper placements that sees the robot, with
    distance and height smoothed (``occlusion_time_s``); it backs out again at half that rate. So the robot and
    the plan ahead stay in view without sudden close-ups.
    """

    def __init__(self, config: FollowCameraConfig | None = None, clearance: Clearance | None = None) -> None:
        self.config = config or FollowCameraConfig()
        self.clearance = clearance
        self._target_xy: tuple[float, float] | None = None
        self._yaw_rad = 0.0
        self._base_z_m = 0.0
        self._distance_m = self.config.distance_m
        self._height_m = self.config.height_m

    def _placements(self) -> list[tuple[float, float]]:
        """Eye placements (distance behind, height) from the usual one to the steepest, in 5 even steps."""
        c = self.config
        dd, dh = c.min_distance_m - c.distance_m, c.occluded_height_m - c.height_m
        return [(c.distance_m + dd * t, c.height_m + dh * t) for t in (0.0, 0.25, 0.5, 0.75, 1.0)]

    def _wanted(self, tx: float, ty: float, cy: float, sy: float) -> tuple[float, float]:
        """The first placement from which the robot's chest is in sight (the steepest if none is)."""
        c = self.config
        if self.clearance is None:
            return c.distance_m, c.height_m
        chest = (tx, ty, self._base_z_m + SIGHT_HEIGHT_M)
        best = (-1.0, (c.min_distance_m, c.occluded_height_m))
        for d, h in self._placements():
            free = self.clearance(chest, (tx - d * cy, ty - d * sy, self._base_z_m + h))
            if free >= 0.98:
                return d, h
            best = max(best, (free, (d, h)))
        return best[1]

    def reset(self) -> None:
        """Forget the smoothed state; the next update snaps to the robot."""
        self._target_xy = None

    def update(self, robot_xy: tuple[float, float], robot_yaw_rad: float, dt_s: float,
               robot_z_m: float = 0.0) -> CameraView:
        """Advance the smoothing by ``dt_s`` seconds towards the robot's pose and return the view."""
        c = self.config
        snap = self._target_xy is None or c.smoothing_time_s == 0
        alpha = 1.0 if snap else 1.0 - math.exp(-max(dt_s, 0.0) / c.smoothing_time_s)
        if self._target_xy is None or snap:
            self._target_xy = (float(robot_xy[0]), float(robot_xy[1]))
            self._yaw_rad = float(robot_yaw_rad)
            self._base_z_m = float(robot_z_m)
        else:
            tx, ty = self._target_xy
            self._target_xy = (tx + alpha * (robot_xy[0] - tx), ty + alpha * (robot_xy[1] - ty))
            self._yaw_rad = wrap_angle(self._yaw_rad + alpha * wrap_angle(robot_yaw_rad - self._yaw_rad))
            self._base_z_m += alpha * (robot_z_m - self._base_z_m)
        cy, sy = math.cos(self._yaw_rad), math.sin(self._yaw_rad)
        tx, ty = self._target_xy
        wanted_d, wanted_h = self._wanted(tx, ty, cy, sy)
        if snap:
            self._distance_m, self._height_m = wanted_d, wanted_h
        else:  # smoothly in and up for a wall, out and down at half the rate: no sudden close-ups
            closing = wanted_d < self._distance_m
            tau = c.occlusion_time_s * (1.0 if closing else 2.0)
            k = 1.0 - math.exp(-max(dt_s, 0.0) / tau) if tau > 0 else 1.0
            self._distance_m += k * (wanted_d - self._distance_m)
            self._height_m += k * (wanted_h - self._height_m)
        eye_z = self._base_z_m + self._height_m
        d = self._distance_m
        target = (tx + c.lead_m * cy, ty + c.lead_m * sy, self._base_z_m + c.target_height_m)
        eye = (tx - d * cy, ty - d * sy, eye_z)
        return CameraView(eye_xyz=eye, target_xyz=target, fov_deg=c.fov_deg)


def overhead_view(bounds_xy: tuple[tuple[float, float], tuple[float, float]], aspect: float,
                  fov_deg: float = 30.0, margin: float = 0.04, top_z_m: float = 2.5) -> CameraView:
    """A camera straight above a rectangle, looking down, framing all of it (+x right, +y up in the image).

    Args:
        bounds_xy: ``((x_min, y_min), (x_max, y_max))`` of the region to show [m]: the whole building, or a
            zoomed region.
        aspect: image width / height.
        fov_deg: vertical field of view; narrow keeps walls from leaning outwards.
        margin: extra fraction of the region shown around it.
        top_z_m: height of the tallest thing to keep inside the near plane [m].
    """
    (x0, y0), (x1, y1) = bounds_xy
    if x1 <= x0 or y1 <= y0 or aspect <= 0:
        raise OptionsError(f"overhead region {bounds_xy} is empty")
    half_h = (y1 - y0) / 2 * (1 + margin)
    half_w = (x1 - x0) / 2 * (1 + margin)
    half_h = max(half_h, half_w / aspect)
    t = math.tan(math.radians(fov_deg) / 2)
    # The floor (z = 0) must fit; stand off far enough above it.
    height = half_h / t
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    far = height + 10.0
    return CameraView(eye_xyz=(cx, cy, height), target_xyz=(cx, cy, 0.0), up_xyz=(0.0, 1.0, 0.0),
                      fov_deg=fov_deg, near_m=max(0.1, min(1.0, (height - top_z_m) / 2)), far_m=far)


def zoom_bounds(center_xy: tuple[float, float], half_size_m: float
                ) -> tuple[tuple[float, float], tuple[float, float]]:
    """A square region of half size ``half_size_m`` around ``center_xy`` (for a zoomed overhead view)."""
    x, y = center_xy
    return (x - half_size_m, y - half_size_m), (x + half_size_m, y + half_size_m)


def align_px(n: float, align: int = PIXEL_ALIGN) -> int:
    """``n`` rounded down to a multiple of ``align`` (at least ``align``)."""
    return max(align, int(n) // align * align)


class CameraRig:
    """The views of one video frame, in a camera mode (``follow``, ``overhead`` or ``both``).

    Args:
        mode: the camera mode.
        width_px, height_px: the frame size.
        bounds_xy: the building's extent ``((x_min, y_min), (x_max, y_max))`` for the overhead view.
        follow: settings of the trailing camera.
        overhead_zoom_m: when set, the overhead view is a square of this half size around the robot instead
            of the whole building.
        inset_fraction: width of the picture-in-picture view as a fraction of the frame width (``both``).
        clearance: keeps the follow camera on the robot's side of walls (see :func:`ray_clearance`).
    """

    def __init__(self, mode: str, width_px: int, height_px: int,
                 bounds_xy: tuple[tuple[float, float], tuple[float, float]],
                 follow: FollowCameraConfig | None = None, overhead_zoom_m: float | None = None,
                 inset_fraction: float = 0.34, clearance: Clearance | None = None) -> None:
        if mode not in CAMERA_MODES:
            raise OptionsError(f"camera mode {mode!r} is not one of {', '.join(CAMERA_MODES)}")
        if not 0.1 <= inset_fraction <= 0.6:
            raise OptionsError(f"inset fraction {inset_fraction} is out of [0.1, 0.6]")
        self.mode = mode
        self.width_px = width_px
        self.height_px = height_px
        self.bounds_xy = bounds_xy
        self.overhead_zoom_m = overhead_zoom_m
        self.follow = FollowCamera(follow, clearance)
        (x0, y0), (x1, y1) = bounds_xy
        inset_w = align_px(width_px * inset_fraction)
        inset_h = align_px(min(height_px * 0.6, inset_w * (y1 - y0) / max(x1 - x0, 1e-6)))
        self.inset_size_px = (inset_w, inset_h)

    def _overhead(self, robot_xy: tuple[float, float], aspect: float) -> CameraView:
        if self.overhead_zoom_m is not None:
            return overhead_view(zoom_bounds(robot_xy, self.overhead_zoom_m), aspect)
        return overhead_view(self.bounds_xy, aspect)

    def viewports(self, robot_xy: tuple[float, float], robot_yaw_rad: float, dt_s: float,
                  robot_z_m: float = 0.0) -> list[Viewport]:
        """The views of the next frame, back to front (later ones are drawn over earlier ones)."""
        w, h = self.width_px, self.height_px
        if self.mode == "overhead":
            return [Viewport(self._overhead(robot_xy, w / h), 0, 0, w, h)]
        follow = Viewport(self.follow.update(robot_xy, robot_yaw_rad, dt_s, robot_z_m), 0, 0, w, h)
        if self.mode == "follow":
            return [follow]
        iw, ih = self.inset_size_px
        pad = PIXEL_ALIGN
        inset = Viewport(overhead_view(self.bounds_xy, iw / ih) if self.overhead_zoom_m is None
                         else self._overhead(robot_xy, iw / ih), w - iw - pad, pad, iw, ih)
        return [follow, inset]
