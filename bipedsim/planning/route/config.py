"""Settings of the route planner (the ``route:`` section of the run options)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal, get_args

from bipedsim.errors import OptionsError

#: The option names of the linking rules (:data:`bipedsim.planning.route.linking.LINKING_RULES`).
LinkingMethod = Literal["geodesic", "los", "nearest"]
LINKING_OPTIONS: tuple[str, ...] = get_args(LinkingMethod)


@dataclass(frozen=True)
class RouteConfig:
    """Settings of the route planner.

    Attributes:
        linking: ``geodesic`` (the k nearest vertices along the free floor, through doors), ``los`` (k nearest
            vertices in line of sight, fall back to the nearest) or ``nearest`` (the paper: the single nearest
            vertex, walls ignored); see :mod:`bipedsim.planning.route.linking`.
        k_link: how many vertices start and goal are each linked to (``geodesic`` and ``los``).
        expiry_s: a blocked edge may be used again this long after it was blocked [s]; None: never.
        direct_link: with ``geodesic`` or ``los``, also link start straight to goal when they see each other.
        block_stretch_m: a block made with the robot's position also blocks the stretch of floor ahead of it
            along the edge, this long [m]: later start/goal links and graph edges across it are not used.
        block_width_m: full width of that blocked stretch [m].
    """

    linking: LinkingMethod = "geodesic"
    k_link: int = 3
    expiry_s: float | None = None
    direct_link: bool = True
    block_stretch_m: float = 3.0
    block_width_m: float = 0.8

    def __post_init__(self) -> None:
        if self.linking not in LINKING_OPTIONS:
            raise OptionsError(f"route linking must be 'geodesic', 'los' or 'nearest', got {self.linking!r}")
        if self.k_link < 1:
            raise OptionsError(f"route k_link must be at least 1, got {self.k_link}")
        if self.expiry_s is not None and not (self.expiry_s > 0 and math.isfinite(self.expiry_s)):
            raise OptionsError(f"route expiry_s must be a positive number of seconds or None, got {self.expiry_s}")
        if not (self.block_stretch_m > 0 and self.block_width_m > 0):
            raise OptionsError("route block_stretch_m and block_width_m must be > 0")
