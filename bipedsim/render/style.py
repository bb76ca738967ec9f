"""The colours every figure and the video share: feet, plans, routes, blocks, walls, heights.

One scheme everywhere: the **left** foot is blue and the **right** foot orange (a pair colour-blind readers tell
apart); a foothold **planned** is the plain colour, one **executed** (stepped on) a darker shade, and the
unexecuted tail of a partial plan a pale one. The **route** is green, anything **blocked** red, the
**subgoal** yellow, the **goal** a gold star and the **start** a black square. **Walls** are dark grey, cells
**taller than the terrain scale** (walls, tall obstacles) light grey, **unknown** cells pale grey, cells seen
only from the side pink. Heights use one colour map (``viridis``) scaled to the terrain (see :func:`terrain_top_m`).

Colours are RGB tuples in 0..1 (matplotlib and PyBullet take them as they are; :func:`rgba` adds alpha).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

RGB = tuple[float, float, float]


def _mix(rgb: RGB, other: RGB, t: float) -> RGB:
    return (rgb[0] + (other[0] - rgb[0]) * t, rgb[1] + (other[1] - rgb[1]) * t, rgb[2] + (other[2] - rgb[2]) * t)


_WHITE: RGB = (1.0, 1.0, 1.0)
_BLACK: RGB = (0.0, 0.0, 0.0)

#: Feet: planned (plain), executed (dark), the tail of a partial plan (pale).
LEFT: RGB = (0.12, 0.38, 0.88)
RIGHT: RGB = (0.96, 0.52, 0.06)
LEFT_EXECUTED: RGB = _mix(LEFT, _BLACK, 0.45)
RIGHT_EXECUTED: RGB = _mix(RIGHT, _BLACK, 0.45)
LEFT_PARTIAL: RGB = _mix(LEFT, _WHITE, 0.55)
RIGHT_PARTIAL: RGB = _mix(RIGHT, _WHITE, 0.55)

ROUTE: RGB = (0.10, 0.68, 0.20)
#: A later route (after a replan), drawn over the first.
ROUTE_FINAL: RGB = (0.05, 0.45, 0.12)
BLOCKED: RGB = (0.88, 0.06, 0.06)
SUBGOAL: RGB = (1.00, 0.82, 0.00)
#: The sensor's rays (a sample of the last scan) in the video.
RAY: RGB = (1.00, 0.92, 0.35)
GOAL: RGB = (1.00, 0.80, 0.10)
START: RGB = (0.05, 0.05, 0.05)
GRAPH: RGB = (0.45, 0.45, 0.45)
WALL: RGB = (0.30, 0.30, 0.30)
TALL: RGB = (0.62, 0.62, 0.62)
UNKNOWN: RGB = (0.88, 0.88, 0.88)
SIDE_HIT: RGB = (1.00, 0.45, 0.75)

#: Route-graph vertex kinds of a generated graph.
VERTEX_KINDS: dict[str, RGB] = {"junction": (0.12, 0.47, 0.71), "door": (0.80, 0.30, 0.60),
                                "end": (0.35, 0.70, 0.90), "bend": (0.55, 0.55, 0.55)}

#: The colour map of heights in every figure.
HEIGHT_CMAP = "viridis"
#: Its colour at the bottom of the scale (the floor), for pictures drawn without loading the colour map.
HEIGHT_CMAP_BOTTOM: RGB = (0.267004, 0.004874, 0.329415)
#: Heights above this are not terrain a biped walks on (walls, tall obstacles): grey, off the colour scale [m].
TERRAIN_CEILING_M = 0.6
#: The colour scale spans at least this much [m] (a flat floor is not stretched over noise).
MIN_SCALE_M = 0.1


def foot_colour(side: str, executed: bool = False, partial: bool = False) -> RGB:
    """The colour of a foothold of ``side`` (``left``/``right``), stepped on or planned (or a partial plan's)."""
    if side == "left":
        return LEFT_EXECUTED if executed else LEFT_PARTIAL if partial else LEFT
    return RIGHT_EXECUTED if executed else RIGHT_PARTIAL if partial else RIGHT


def rgba(rgb: Sequence[float], alpha: float = 1.0) -> tuple[float, float, float, float]:
    """``rgb`` with an alpha channel."""
    return (float(rgb[0]), float(rgb[1]), float(rgb[2]), float(alpha))


def hex_colour(rgb: Sequence[float]) -> str:
    """``#rrggbb`` of an RGB colour in 0..1."""
    r, g, b = (int(round(255 * max(0.0, min(1.0, float(c))))) for c in rgb[:3])
    return f"#{r:02x}{g:02x}{b:02x}"


def terrain_top_m(heights_m: np.ndarray, ceiling_m: float = TERRAIN_CEILING_M) -> float:
    """Top of the height colour scale: the tallest height at or below ``ceiling_m`` (at least ``MIN_SCALE_M``).

    Args:
        heights_m: (n,) or (ny, nx) float heights of the cells to show [m].
        ceiling_m: heights above are walls or tall obstacles, drawn grey off the scale.
    """
    h = np.asarray(heights_m, dtype=np.float64)
    terrain = h[np.isfinite(h) & (h <= ceiling_m)]
    return max(MIN_SCALE_M, float(terrain.max()) if terrain.size else MIN_SCALE_M)
