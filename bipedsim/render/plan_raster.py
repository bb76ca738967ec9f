"""``plan.png`` drawn directly into pixels: the map from above with the planned soles, the feet's path and the goal.

The quick form of the plan picture (no plotting library: the command's whole process stays short). North is
up, one map cell is ``scale`` pixels (a big map is sampled, a small one enlarged), the map in the shared
colours (terrain heights in the height colour map, walls grey, unknown pale grey, side-only hits pink), faint
grid lines at the world's whole multiples of :func:`grid_step_m` metres, the start stance striped white, the planned
soles in the feet's colours with a black edge, the feet midpoints as a white line edged black and the goal
as a star. The annotated figure (axes, colour bar, legend) is
:func:`bipedsim.render.plan_figure.save_plan_png`.
"""

from __future__ import annotations

import math
import struct
import zlib
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from bipedsim.atomic import atomic_path
from bipedsim.render import style
from bipedsim.sensing.heightmap import SIDE, SURFACE, UNKNOWN, HeightMap

#: The picture's longer side is at most this many pixels (a bigger map is sampled) ...
MAX_SIDE_PX = 1600
#: ... and at least this many where whole-pixel enlargement allows (a small map is enlarged).
MIN_SIDE_PX = 800


def grid_step_m(extent_m: float) -> float:
    """Spacing of the grid lines [m] for a map ``extent_m`` wide: 1 m, or 5 m beyond 25 m."""
    return 1.0 if extent_m <= 25.0 else 5.0


def map_pixels(hm: HeightMap, stride: int) -> np.ndarray:
    """(ny', nx', 3) uint8 colours of every ``stride``-th cell of ``hm`` (row 0 at the map's south edge).

    Terrain up to its scale's top is coloured by height (:data:`bipedsim.render.style.HEIGHT_CMAP`, scaled
    as :func:`bipedsim.render.figures.map_top_m` scales it); taller cells grey, unknown pale grey, side hits
    pink. A map with no terrain above the floor takes the colour map's bottom colour without loading it.
    """
    h = hm.heights_m[::stride, ::stride]
    state = hm.state[::stride, ::stride]
    known = hm.known
    top = style.terrain_top_m(hm.heights_m[known])
    surface = state == SURFACE
    tall = surface & (h > max(top, style.TERRAIN_CEILING_M))
    terrain = surface & ~tall
    shade = np.clip(h / top, 0.0, 1.0)
    if terrain.any() and float(shade[terrain].max()) > 0.0:
        from matplotlib import colormaps

        rgb = colormaps[style.HEIGHT_CMAP](shade, bytes=True)[..., :3]
    else:
        rgb = np.broadcast_to(_bytes(style.HEIGHT_CMAP_BOTTOM), (*h.shape, 3)).copy()
    rgb[tall] = _bytes(style.TALL)
    rgb[state == UNKNOWN] = _bytes(style.UNKNOWN)
    rgb[state == SIDE] = _bytes(style.SIDE_HIT)
    return rgb


def plan_raster(hm: HeightMap, plan: Any, foot_length_m: float, foot_width_m: float,
                goal_xy: tuple[float, float]) -> np.ndarray:
    """The plan picture (module doc) as an (H, W, 3) uint8 image, row 0 at the top (north).

    Args:
        hm: the map to show (e.g. the window of the ground-truth map the search used).
        plan: the :class:`~bipedsim.planning.footsteps.FootstepPlan` (``start``, ``footholds``, ``midpoints_xy()``).
        foot_length_m, foot_width_m: the sole rectangle [m].
        goal_xy: the goal [m].
    """
    ny, nx = hm.shape
    longest = max(nx, ny)
    stride = max(1, -(-longest // MAX_SIDE_PX))
    enlarge = max(1, MIN_SIDE_PX // longest) if stride == 1 else 1
    cells = map_pixels(hm, stride)
    img = np.repeat(np.repeat(cells, enlarge, axis=0), enlarge, axis=1)
    px_m = hm.cell_size_m * stride / enlarge  # metres per pixel
    canvas = _Canvas(img, hm.origin_xy, px_m)
    canvas.grid(grid_step_m(max(hm.size_xy)))
    for f in plan.start.left, plan.start.right:
        canvas.sole(f.x_m, f.y_m, f.yaw_rad, foot_length_m, foot_width_m, style.foot_colour(f.side), striped=True)
    for f in plan.footholds:
        canvas.sole(f.x_m, f.y_m, f.yaw_rad, foot_length_m, foot_width_m, style.foot_colour(f.side))
    mids = plan.midpoints_xy()
    canvas.polyline(mids, 2.6, (0, 0, 0))
    canvas.polyline(mids, 1.0, (255, 255, 255))
    canvas.star(goal_xy[0], goal_xy[1], max(10.0, 0.25 / px_m), _bytes(style.GOAL))
    return img[::-1]


def save_plan_raster_png(hm: HeightMap, plan: Any, foot_length_m: float, foot_width_m: float, path: str | Path,
                         goal_xy: tuple[float, float]) -> None:
    """Write :func:`plan_raster` to ``path`` as a PNG, atomically."""
    write_png(path, plan_raster(hm, plan, foot_length_m, foot_width_m, goal_xy))


def write_png(path: str | Path, rgb: np.ndarray) -> None:
    """Write an (H, W, 3) uint8 image (row 0 at the top) to ``path`` as an 8-bit RGB PNG, atomically."""
    h, w, _ = rgb.shape
    rows = np.concatenate([np.zeros((h, 1), np.uint8), np.ascontiguousarray(rgb, np.uint8).reshape(h, w * 3)],
                          axis=1)  # filter type 0 (none) before each row

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(rows.tobytes(), 6)) + chunk(b"IEND", b""))
    with atomic_path(path) as tmp:
        tmp.write_bytes(png)


def _bytes(rgb: Sequence[float]) -> np.ndarray:
    return np.asarray([round(255 * max(0.0, min(1.0, float(c)))) for c in rgb[:3]], np.uint8)


class _Canvas:
    """Drawing into an image whose row 0 is the map's south edge; positions in world metres."""

    def __init__(self, img: np.ndarray, origin_xy: tuple[float, float], px_m: float) -> None:
        self.img = img
        self.x0, self.y0 = float(origin_xy[0]), float(origin_xy[1])
        self.px_m = px_m

    def to_px(self, x_m: np.ndarray | float, y_m: np.ndarray | float) -> tuple[Any, Any]:
        """Pixel coordinates (column, row; pixel centres at whole numbers + 0.5) of world points."""
        return (np.asarray(x_m) - self.x0) / self.px_m, (np.asarray(y_m) - self.y0) / self.px_m

    def grid(self, step_m: float) -> None:
        """Faint lines at the world's whole multiples of ``step_m`` [m] along x and y."""
        h, w, _ = self.img.shape
        for axis, size, start in ((1, w, self.x0), (0, h, self.y0)):
            first = math.ceil(start / step_m - 1e-9) * step_m
            at = np.round((np.arange(first, start + size * self.px_m, step_m) - start) / self.px_m).astype(np.int64)
            lines = at[(at >= 0) & (at < size)]
            view = self.img[:, lines] if axis == 1 else self.img[lines]
            blended = (0.75 * view.astype(np.float32) + 0.25 * 255.0).astype(np.uint8)
            if axis == 1:
                self.img[:, lines] = blended
            else:
                self.img[lines] = blended

    def _box(self, cx: float, cy: float, r: float) -> tuple[int, int, int, int] | None:
        h, w, _ = self.img.shape
        c0, c1 = max(0, int(math.floor(cx - r))), min(w, int(math.ceil(cx + r)) + 1)
        r0, r1 = max(0, int(math.floor(cy - r))), min(h, int(math.ceil(cy + r)) + 1)
        return None if c0 >= c1 or r0 >= r1 else (c0, r0, c1, r1)

    def _fill_convex(self, corners: np.ndarray, colour: np.ndarray, edge_px: float, striped: bool = False) -> None:
        """Fill a convex polygon of pixel corners (counter-clockwise) with a black edge ``edge_px`` wide."""
        cx, cy = corners.mean(axis=0)
        box = self._box(float(cx), float(cy), float(np.abs(corners - (cx, cy)).max()) + 1.0)
        if box is None:
            return
        c0, r0, c1, r1 = box
        px, py = np.meshgrid(np.arange(c0, c1) + 0.5, np.arange(r0, r1) + 0.5)
        inside = np.full(px.shape, np.inf)
        for a, b in zip(corners, np.roll(corners, -1, axis=0), strict=True):
            inside = np.minimum(inside, _edge_distance(px, py, (float(a[0]), float(a[1])), (float(b[0]), float(b[1]))))
        region = self.img[r0:r1, c0:c1]
        fill = inside >= 0
        if striped:
            stripes = ((px + py) // 3) % 2 == 0
            region[fill & stripes] = 255
            region[fill & ~stripes] = colour
        else:
            region[fill] = colour
        region[fill & (inside < edge_px)] = 0

    def sole(self, x: float, y: float, yaw: float, length_m: float, width_m: float, colour: Sequence[float],
             striped: bool = False) -> None:
        c, s = math.cos(yaw), math.sin(yaw)
        local = [(-length_m / 2, -width_m / 2), (length_m / 2, -width_m / 2), (length_m / 2, width_m / 2),
                 (-length_m / 2, width_m / 2)]
        u, v = self.to_px(np.array([x + c * a - s * b for a, b in local]),
                          np.array([y + s * a + c * b for a, b in local]))
        self._fill_convex(np.stack([u, v], axis=1), _bytes(colour), 1.0, striped)

    def polyline(self, xy_m: np.ndarray, width_px: float, colour: tuple[int, int, int]) -> None:
        """A line through the points ``xy_m`` (n, 2) [m], ``width_px`` wide."""
        if len(xy_m) < 2:
            return
        u, v = self.to_px(xy_m[:, 0], xy_m[:, 1])
        seg = np.hypot(np.diff(u), np.diff(v))
        n = max(2, int(np.ceil(seg.sum() * 2)) + 1)
        along = np.concatenate([[0.0], np.cumsum(seg)])
        t = np.linspace(0.0, along[-1], n)
        su, sv = np.interp(t, along, u), np.interp(t, along, v)
        h, w, _ = self.img.shape
        r = width_px / 2
        offs = np.arange(-math.ceil(r), math.ceil(r) + 1)
        ou, ov = np.meshgrid(offs, offs)
        disc = ou ** 2 + ov ** 2 <= r * r + 0.25
        cols = (np.floor(su)[:, None] + ou[disc][None, :]).astype(np.int64).ravel()
        rows = (np.floor(sv)[:, None] + ov[disc][None, :]).astype(np.int64).ravel()
        ok = (cols >= 0) & (cols < w) & (rows >= 0) & (rows < h)
        self.img[rows[ok], cols[ok]] = colour

    def star(self, x: float, y: float, radius_px: float, colour: np.ndarray) -> None:
        """A five-pointed star (its points ``radius_px`` from the centre, pointing north), black-edged: the union
        of five convex kites (centre, notch, point, notch)."""
        cx, cy = self.to_px(x, y)
        box = self._box(float(cx), float(cy), radius_px + 1.0)
        if box is None:
            return
        c0, r0, c1, r1 = box
        px, py = np.meshgrid(np.arange(c0, c1) + 0.5 - float(cx), np.arange(r0, r1) + 0.5 - float(cy))
        star = np.zeros(px.shape, bool)
        edge = np.zeros(px.shape, bool)
        inner = 0.4 * radius_px
        for k in range(5):
            a = math.pi / 2 + k * 2 * math.pi / 5
            point = (radius_px * math.cos(a), radius_px * math.sin(a))
            n0 = (inner * math.cos(a - math.pi / 5), inner * math.sin(a - math.pi / 5))
            n1 = (inner * math.cos(a + math.pi / 5), inner * math.sin(a + math.pi / 5))
            kite = [(0.0, 0.0), n0, point, n1]  # counter-clockwise
            dist = [_edge_distance(px, py, kite[i], kite[(i + 1) % 4]) for i in range(4)]
            inside = np.minimum.reduce(dist) >= 0
            star |= inside
            edge |= inside & (np.minimum(dist[1], dist[2]) < 1.2)
        region = self.img[r0:r1, c0:c1]
        region[star] = colour
        region[edge] = 0


def _edge_distance(px: np.ndarray, py: np.ndarray, a: tuple[float, float], b: tuple[float, float]) -> np.ndarray:
    """Signed distance [px] of points from the line ``a -> b``, positive on its left (inside a counter-clockwise
    polygon)."""
    ex, ey = b[0] - a[0], b[1] - a[1]
    return np.asarray(((py - a[1]) * ex - (px - a[0]) * ey) / (math.hypot(ex, ey) or 1.0))
