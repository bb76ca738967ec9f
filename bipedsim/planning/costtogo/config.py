"""Settings of the cost-to-go grid (tier 2)."""

from __future__ import annotations

from dataclasses import dataclass

from bipedsim.errors import OptionsError


@dataclass(frozen=True)
class CostToGoConfig:
    """Settings of the cost-to-go grid.

    Attributes:
        cell_size_m: coarse cell edge [m], 0.05-0.1.
        unknown_cost_factor: cost per metre of walking through unknown cells (>= 1).
        straddle_cost_factor: cost per metre inside a band of low narrow obstacles (>= 1).
        step_over_penalty_m: extra cost of one crossing of such a band [m].
        body_radius_m: clearance kept from blocked cells [m]; None = the robot's ``body_radius_m``.
        straddle_width_m: widest obstacle that can be stepped over [m]; None = longest forward step minus the
            foot length.
        floor_window_m: half-size of the square window in which the local floor is the lowest height [m].
        raised_tolerance_m: relief below this is floor [m].
        slope_cost_per_rad: extra cost factor per radian of slope of walkable ground (ramps are slower).
        roughness_cost_per_m: extra cost factor per metre of height deviation of walkable ground (rubble).
        cache_goals: how many goals' cost grids are kept for reuse.
    """

    cell_size_m: float = 0.1
    unknown_cost_factor: float = 1.5
    straddle_cost_factor: float = 1.5
    step_over_penalty_m: float = 0.3
    body_radius_m: float | None = None
    straddle_width_m: float | None = None
    floor_window_m: float = 0.25
    raised_tolerance_m: float = 0.03
    slope_cost_per_rad: float = 1.0
    roughness_cost_per_m: float = 20.0
    cache_goals: int = 4

    def __post_init__(self) -> None:
        if not 0.05 - 1e-9 <= self.cell_size_m <= 0.1 + 1e-9:
            raise OptionsError(f"costtogo cell_size_m must be within 0.05-0.1 m, got {self.cell_size_m:g}")
        if self.unknown_cost_factor < 1.0 or self.straddle_cost_factor < 1.0:
            raise OptionsError("costtogo cost factors must be >= 1 (the heuristic counts metres of walking)")
        for name in ("step_over_penalty_m", "floor_window_m", "raised_tolerance_m", "slope_cost_per_rad",
                     "roughness_cost_per_m"):
            if getattr(self, name) < 0:
                raise OptionsError(f"costtogo {name} must be >= 0")
        for name in ("body_radius_m", "straddle_width_m"):
            v = getattr(self, name)
            if v is not None and v < 0:
                raise OptionsError(f"costtogo {name} must be >= 0")
        if self.cache_goals < 1:
            raise OptionsError("costtogo cache_goals must be >= 1")
