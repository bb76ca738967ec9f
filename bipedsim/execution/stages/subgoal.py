"""Subgoal stage: the point on the route the lower tiers plan towards this cycle."""

from __future__ import annotations

from dataclasses import replace

from bipedsim.planning.route import Route, SightTest, Subgoal, SubgoalConfig, SubgoalSelector


class SubgoalStage:
    """Chooses the subgoal on the current route; :meth:`reset` with every new route.

    Args:
        config: the selection settings; a carrot without its own ``sensor_range_m`` uses ``sensor_range_m``.
        sensor_range_m: the sensor's range [m].
        sees: line of sight on the floor plan (a ``vertex`` subgoal is left early only for one in sight);
            None: none.
        sees_clear: line of sight with the body's clearance from the walls (a ``vertex`` subgoal skips to
            vertices seen so); None: no skipping.
    """

    def __init__(self, config: SubgoalConfig, sensor_range_m: float, sees: SightTest | None = None,
                 sees_clear: SightTest | None = None) -> None:
        if config.method == "carrot" and config.sensor_range_m is None:
            config = replace(config, sensor_range_m=sensor_range_m)
        self.config = config
        self.selector = SubgoalSelector(config, sees, sees_clear)

    def reset(self, route: Route) -> None:
        """Follow ``route`` from its start."""
        self.selector.reset(route)

    def __call__(self, midpoint_xy: tuple[float, float]) -> Subgoal:
        """The subgoal for feet whose midpoint is at ``midpoint_xy`` [m]."""
        return self.selector.update(midpoint_xy)


def subgoal_xy(subgoal: Subgoal) -> tuple[float, float]:
    """The subgoal's position as floats [m]."""
    return (float(subgoal.position_xy[0]), float(subgoal.position_xy[1]))
