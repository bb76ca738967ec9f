"""Blocked edges of the route graph: the blocks, their expiry, and the retries of edges whose block expired.

When the lower tiers cannot get along an edge, it is blocked. A block made with the robot's position also closes
the stretch of floor ahead of the robot along the edge (:func:`stretch_ahead`). A block may expire; a later route
that uses the expired edge (or crosses its stretch) again is recorded as an :class:`EdgeRetry`.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import shapely

from bipedsim.planning.route.graph import edge_key

log = logging.getLogger(__name__)

#: A stretch of floor: ((x0, y0), (x1, y1)), robot side first [m].
Stretch = tuple[tuple[float, float], tuple[float, float]]


@dataclass(frozen=True)
class BlockedEdge:
    """An edge the lower tiers could not get along.

    Attributes:
        u: one end (a graph vertex or a pseudo-vertex ``start``/``goal``).
        v: the other end.
        blocked_at_s: simulated time it was blocked [s].
        reason: why, in words (e.g. ``no progress``).
        expires_at_s: from this time on it may be used again [s]; None: never.
        stretch_xy: ((x0, y0), (x1, y1)): the blocked stretch of floor ahead of the robot along the edge when
            the block was made with its position [m]; None otherwise.
    """

    u: str
    v: str
    blocked_at_s: float
    reason: str = ""
    expires_at_s: float | None = None
    stretch_xy: Stretch | None = None

    def active(self, now_s: float) -> bool:
        """True while the block holds at simulated time ``now_s``."""
        return self.expires_at_s is None or now_s < self.expires_at_s

    @property
    def key(self) -> tuple[str, str]:
        return edge_key(self.u, self.v)


@dataclass(frozen=True)
class EdgeRetry:
    """A route used an edge again after its block expired.

    Attributes:
        u, v: the edge.
        blocked_at_s: when it had been blocked [s].
        expired_at_s: when the block expired [s].
        retried_at_s: simulated time of the plan that used it again [s].
        reason: why it had been blocked.
    """

    u: str
    v: str
    blocked_at_s: float
    expired_at_s: float
    retried_at_s: float
    reason: str = ""


def stretch_ahead(here_xy: tuple[float, float], head_xy: tuple[float, float], width_m: float,
                  length_m: float) -> Stretch | None:
    """The stretch of floor a block closes ahead of the robot at ``here_xy``, heading to ``head_xy``.

    The stretch starts ``width_m`` ahead of the robot (at most half way, so it stays clear of the robot itself)
    and reaches ``length_m`` ahead (at most to ``head_xy``).

    Args:
        here_xy: (x, y) where the robot stands [m].
        head_xy: (x, y) the end of the edge it heads for [m].
        width_m: full width of the blocked stretch [m].
        length_m: how far ahead the stretch reaches [m].

    Returns:
        ((x0, y0), (x1, y1)) [m], or None when the edge ahead is too short to hold one.
    """
    d = math.dist(here_xy, head_xy)
    if d <= 1e-9:
        return None
    hx, hy = (head_xy[0] - here_xy[0]) / d, (head_xy[1] - here_xy[1]) / d
    a = min(width_m, 0.5 * d)
    b = min(length_m, d)
    if b <= a:
        return None
    return ((here_xy[0] + a * hx, here_xy[1] + a * hy), (here_xy[0] + b * hx, here_xy[1] + b * hy))


def crosses(a_xy: tuple[float, float], b_xy: tuple[float, float], regions: Sequence[shapely.Geometry]) -> bool:
    """True when the segment ``a_xy -> b_xy`` (a point when they coincide) touches one of ``regions``."""
    if not regions:
        return False
    line = shapely.LineString([a_xy, b_xy]) if a_xy != b_xy else shapely.Point(a_xy)
    return any(bool(line.intersects(r)) for r in regions)


class EdgeBlocks:
    """The blocks of one route planner: those in force, every block ever made, and the retries.

    A block is keyed by its edge and its stretch: blocking the same edge at the same stretch again replaces
    (refreshes) the block; the same edge blocked at another stretch is a second block.

    Args:
        expiry_s: a block expires this long after it was made [s]; None: never.
    """

    def __init__(self, expiry_s: float | None = None) -> None:
        self.expiry_s = expiry_s
        self._blocks: dict[tuple[str | float, ...], BlockedEdge] = {}
        self._history: list[BlockedEdge] = []
        self._retries: list[EdgeRetry] = []

    def add(self, u: str, v: str, now_s: float, reason: str = "", stretch_xy: Stretch | None = None
            ) -> BlockedEdge:
        """Block the edge ``u -> v`` from ``now_s`` on (refreshing an equal block) and return the block."""
        expires = None if self.expiry_s is None else now_s + self.expiry_s
        block = BlockedEdge(u, v, float(now_s), reason, expires, stretch_xy)
        self._blocks[(*block.key, *_stretch_key(stretch_xy))] = block
        self._history.append(block)
        return block

    def active(self, now_s: float) -> list[BlockedEdge]:
        """The blocks that hold at ``now_s``, in the order they were made."""
        return [b for b in self._blocks.values() if b.active(now_s)]

    @property
    def history(self) -> tuple[BlockedEdge, ...]:
        """Every block ever made, in order (re-blocks included)."""
        return tuple(self._history)

    @property
    def retries(self) -> tuple[EdgeRetry, ...]:
        """Every time a route used an edge again after its block expired, in order."""
        return tuple(self._retries)

    def record_retries(self, vertices: Sequence[str], waypoints_xy: np.ndarray, now_s: float,
                       region_of: Callable[[BlockedEdge], shapely.Geometry | None]) -> None:
        """Record the expired blocks that a route planned at ``now_s`` uses again, and forget them.

        Args:
            vertices: the route's vertex names.
            waypoints_xy: (n, 2) float64 the route's waypoints [m].
            now_s: simulated time of the plan [s].
            region_of: the floor a block closes (None: the block closes only its edge).
        """
        polyline = shapely.LineString(waypoints_xy) if len(waypoints_xy) >= 2 else None
        used = {edge_key(a, b) for a, b in zip(vertices[:-1], vertices[1:], strict=True)}
        for key, block in list(self._blocks.items()):
            if block.active(now_s):
                continue
            region = region_of(block)
            again = block.key in used if region is None else (
                polyline is not None and bool(polyline.intersects(region)))
            if not again:
                continue
            assert block.expires_at_s is not None
            self._retries.append(EdgeRetry(block.u, block.v, block.blocked_at_s, block.expires_at_s,
                                           float(now_s), block.reason))
            del self._blocks[key]
            log.info("retrying edge (%s, %s), blocked at %.1f s", block.u, block.v, block.blocked_at_s)


def _stretch_key(stretch: Stretch | None) -> tuple[float, ...]:
    if stretch is None:
        return ()
    return tuple(round(c, 3) for p in stretch for c in p)
