"""The robot's raycast sensor: a fan of rays from the head, fused into a sensed height map."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from bipedsim.sensing.carve import carve_free_space
from bipedsim.sensing.heightmap import fill_small_holes
from bipedsim.sensing.rays import cast_rays
from bipedsim.sensing.sparse_fill import fill_sparse_holes
from bipedsim.sensing.tiled_heightmap import AnyHeightMap

#: Hits whose surface normal has at least this z component count as seen from above.
UP_NORMAL_Z = 0.7
#: Side hits move this many range-noise standard deviations further into the face they hit.
SIDE_PUSH_SIGMAS = 2.0
#: Automatic gap-filling radius, in ray spacings at the sensor height.
GAP_FILL_SPACINGS = 1.5


@dataclass(frozen=True)
class SensorConfig:
    """Raycast sensor settings (frames: the sensor sits above the robot's stance midpoint, facing its yaw).

    Attributes:
        height_m: sensor height above the floor under the robot [m].
        forward_m: offset of the sensor ahead of the stance midpoint [m].
        pitch_rad: downward tilt of the fan's centre line [rad] (positive looks down).
        hfov_rad: horizontal field of view [rad].
        vfov_rad: vertical field of view [rad].
        resolution_rad: angle between neighbouring rays [rad].
        range_m: maximum ray length [m].
        noise_std_m: standard deviation of Gaussian range noise [m] (0 = exact).
        dropout: probability that a ray returns nothing.
        gap_fill_radius_m: half-size of the square searched for hits around a gap between sparse rays on flat
            floor (:mod:`bipedsim.sensing.sparse_fill`) [m]; None = ``GAP_FILL_SPACINGS`` ray spacings at the
            sensor height, used from two map cells up (finer sensing leaves only one-cell holes); 0 = off.
        num_threads: PyBullet raycast threads (0 = all cores).
        look_around_scans: head headings of a look-around, evenly spread over a full turn from the body yaw,
            the forward one included; 1 = no look-around. 4 overlap the 120-degree fans by 30 degrees (3 would
            leave a thin unseen seam where the fans meet, their origins being ``forward_m`` off the pan axis).
        look_around_at_start: look around before planning the first step (a robot facing a wall then sees the
            floor behind it to turn on).
        look_around_on_escalation: also look around in the cycle after each monitor escalation (longer search,
            blocked edge).
    """

    height_m: float = 1.2
    forward_m: float = 0.05
    pitch_rad: float = math.radians(40.0)
    hfov_rad: float = math.radians(120.0)
    vfov_rad: float = math.radians(90.0)
    resolution_rad: float = math.radians(1.0)
    range_m: float = 4.0
    noise_std_m: float = 0.0
    dropout: float = 0.0
    gap_fill_radius_m: float | None = None
    num_threads: int = 0
    look_around_scans: int = 4
    look_around_at_start: bool = True
    look_around_on_escalation: bool = True

    def __post_init__(self) -> None:
        from bipedsim.errors import OptionsError

        for name in ("height_m", "hfov_rad", "vfov_rad", "resolution_rad", "range_m"):
            if not getattr(self, name) > 0:
                raise OptionsError(f"sensor.{name} must be positive, got {getattr(self, name)}")
        if self.noise_std_m < 0:
            raise OptionsError(f"sensor.noise_std_m must not be negative, got {self.noise_std_m}")
        if not 0.0 <= self.dropout < 1.0:
            raise OptionsError(f"sensor.dropout must be in [0, 1), got {self.dropout}")
        if self.gap_fill_radius_m is not None and self.gap_fill_radius_m < 0:
            raise OptionsError(f"sensor.gap_fill_radius_m must not be negative, got {self.gap_fill_radius_m}")
        if self.look_around_scans < 1:
            raise OptionsError(f"sensor.look_around_scans must be at least 1, got {self.look_around_scans}")
        from bipedsim import limits

        rays = (self.hfov_rad / self.resolution_rad + 1.0) * (self.vfov_rad / self.resolution_rad + 1.0)
        too_many = limits.RAYS.exceeded(round(rays))
        if too_many is not None:
            raise OptionsError(f"sensor.resolution_rad {self.resolution_rad:g} over a {self.hfov_rad:g} x "
                               f"{self.vfov_rad:g} rad field of view: {too_many}")

    def look_around_offsets_rad(self) -> np.ndarray:
        """(look_around_scans - 1,) head yaw offsets from the body yaw of the extra look-around scans [rad].

        Evenly spaced over a full turn, in (-pi, pi], alternating left and right of the forward scan.
        """
        n = self.look_around_scans
        k = np.arange(1, n)
        offsets = 2.0 * math.pi * k / n
        offsets = np.where(offsets > math.pi + 1e-9, offsets - 2.0 * math.pi, offsets)
        order = np.argsort(np.abs(offsets), kind="stable")
        return np.asarray(offsets[order], dtype=float)

    def gap_fill_radius_for(self, cell_size_m: float) -> float:
        """The gap-filling radius on a map of ``cell_size_m`` cells [m] (0: off)."""
        if self.gap_fill_radius_m is not None:
            return self.gap_fill_radius_m
        radius_m = GAP_FILL_SPACINGS * self.resolution_rad * self.height_m
        return radius_m if radius_m >= 2.0 * cell_size_m else 0.0

    def directions_in_sensor(self) -> np.ndarray:
        """Unit ray directions (n, 3) float in the sensor frame (x ahead, z up)."""
        naz = max(1, int(round(self.hfov_rad / self.resolution_rad)) + 1)
        nel = max(1, int(round(self.vfov_rad / self.resolution_rad)) + 1)
        az = np.linspace(-self.hfov_rad / 2, self.hfov_rad / 2, naz)
        el = -self.pitch_rad + np.linspace(-self.vfov_rad / 2, self.vfov_rad / 2, nel)
        el = el[el > -math.pi / 2 + 1e-6]
        a, e = np.meshgrid(az, el)
        return np.stack([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)], axis=-1).reshape(-1, 3)


@dataclass(frozen=True)
class Scan:
    """One sensor scan.

    Attributes:
        origin_xyz: (3,) sensor position in the world frame [m].
        points_xyz: (m, 3) float hit points of the rays that returned [m].
        from_above: (m,) bool, True where the hit surface faces up.
        rays_cast: number of rays cast (hits or not).
        range_std_m: standard deviation of the range noise of every hit [m] (0 = exact).
    """

    origin_xyz: np.ndarray
    points_xyz: np.ndarray
    from_above: np.ndarray
    rays_cast: int
    range_std_m: float = 0.0

    def height_variance_m2(self) -> np.ndarray:
        """(m,) variance of each hit's height [m^2]: the range noise projected on the ray's vertical part."""
        if self.range_std_m <= 0 or len(self.points_xyz) == 0:
            return np.zeros(len(self.points_xyz))
        d = self.points_xyz - self.origin_xyz
        dz = d[:, 2] / np.maximum(np.linalg.norm(d, axis=1), 1e-9)
        return (self.range_std_m * dz) ** 2


class RaycastSensor:
    """A raycast sensor in a PyBullet client.

    Args:
        client: the PyBullet client holding the building.
        config: sensor settings.
    """

    def __init__(self, client: int, config: SensorConfig | None = None) -> None:
        self.client = client
        self.config = config or SensorConfig()
        self._dirs = self.config.directions_in_sensor()

    @property
    def rays_per_scan(self) -> int:
        return len(self._dirs)

    def origin(self, x_m: float, y_m: float, yaw_rad: float, ground_z_m: float = 0.0) -> np.ndarray:
        c = self.config
        return np.array([x_m + c.forward_m * math.cos(yaw_rad), y_m + c.forward_m * math.sin(yaw_rad),
                         ground_z_m + c.height_m])

    def scan(self, x_m: float, y_m: float, yaw_rad: float, ground_z_m: float = 0.0,
             rng: np.random.Generator | None = None) -> Scan:
        """Cast the fan from a robot at ``(x, y, yaw)`` standing at ``ground_z_m``.

        Noise and dropout draw from ``rng`` (required when either is enabled).
        """
        c = self.config
        cy, sy = math.cos(yaw_rad), math.sin(yaw_rad)
        rot = np.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
        dirs = self._dirs @ rot.T
        origin = self.origin(x_m, y_m, yaw_rad, ground_z_m)
        ends = origin + dirs * c.range_m
        hits = cast_rays(self.client, np.broadcast_to(origin, ends.shape), ends, c.num_threads)
        keep = hits.hit
        dist = hits.fraction * c.range_m
        if c.noise_std_m > 0 or c.dropout > 0:
            if rng is None:
                raise ValueError("sensor noise or dropout needs a numpy Generator (rng)")
            if c.noise_std_m > 0:
                dist = dist + rng.normal(0.0, c.noise_std_m, size=len(dist))
            if c.dropout > 0:
                keep = keep & (rng.random(len(dist)) >= c.dropout)
        pts = origin + dirs[keep] * dist[keep, None]
        normal = hits.normal[keep]
        up = normal[:, 2] >= UP_NORMAL_Z
        return Scan(origin_xyz=origin, points_xyz=pts, from_above=up, rays_cast=len(dirs),
                    range_std_m=c.noise_std_m)

    def sense_into(self, heightmap: AnyHeightMap, x_m: float, y_m: float, yaw_rad: float,
                   ground_z_m: float = 0.0, rng: np.random.Generator | None = None) -> Scan:
        """Scan and fuse the hits into ``heightmap``; side hits are pushed half a cell into the face."""
        scan = self.scan(x_m, y_m, yaw_rad, ground_z_m, rng)
        fuse_scan(heightmap, scan, gap_fill_radius_m=self.config.gap_fill_radius_for(heightmap.cell_size_m))
        return scan

    def look_around_into(self, heightmap: AnyHeightMap, x_m: float, y_m: float, yaw_rad: float,
                         ground_z_m: float = 0.0, rng: np.random.Generator | None = None) -> list[Scan]:
        """Pan the head: one scan fused into ``heightmap`` per offset of :meth:`SensorConfig.look_around_offsets_rad`.

        The body stays at ``(x, y, yaw_rad)`` (world frame); each scan's fan faces ``yaw_rad`` plus the head
        offset, and its origin, ``forward_m`` ahead of the stance midpoint along the head's heading, turns with
        the head. The forward scan is not repeated here (:meth:`sense_into` takes it).
        """
        return [self.sense_into(heightmap, x_m, y_m, yaw_rad + float(offset), ground_z_m, rng)
                for offset in self.config.look_around_offsets_rad()]


def fuse_scan(heightmap: AnyHeightMap, scan: Scan, carve: bool = True, fill_holes: bool = True,
              gap_fill_radius_m: float = 0.0) -> int:
    """Fuse ``scan`` into ``heightmap``.

    With ``carve``, cells that rays flew beneath are cleared first (see :mod:`bipedsim.sensing.carve`); then
    side hits move half a cell away from the sensor, into the face (plus ``SIDE_PUSH_SIGMAS`` of the range
    noise, so a noisy hit short of a face does not mark the floor in front of it), and all hits are fused with
    their height variances; with ``fill_holes``, sampling holes amid flat known floor are filled
    (:func:`fill_small_holes`) and, with ``gap_fill_radius_m`` > 0, so are wider gaps between sparse rays
    (:func:`bipedsim.sensing.sparse_fill.fill_sparse_holes`).
    """
    if carve:
        carve_free_space(heightmap, scan.origin_xyz, scan.points_xyz)
    pts = scan.points_xyz.copy()
    side = ~scan.from_above
    if side.any():
        d = pts[side, :2] - scan.origin_xyz[:2]
        norm = np.linalg.norm(d, axis=1, keepdims=True)
        push_m = 0.5 * heightmap.cell_size_m + SIDE_PUSH_SIGMAS * scan.range_std_m
        pts[side, :2] += d / np.maximum(norm, 1e-9) * push_m
    touched = heightmap.fuse(pts, scan.from_above, scan.height_variance_m2())
    if fill_holes and heightmap.changed_box is not None:
        box = heightmap.changed_box
        fill_small_holes(heightmap, box)
        if gap_fill_radius_m > 0:
            fill_sparse_holes(heightmap, gap_fill_radius_m, box)
    return touched
