"""The robot description (``robots/*.yaml``), loaded into a validated frozen dataclass."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from bipedsim.errors import RobotSpecError
from bipedsim.specio import SpecReader, join

#: Per-footstep limits (defaults: the robot-wide ``max_step_up``, ``max_step_down``, ``step_over_height``).
STEP_LIMIT_KEYS = ("max_step_up", "max_step_down", "clearance")
TOP_KEYS = ("name", "urdf", "foot", "stance_width", "max_step_up", "max_step_down", "step_over_height",
            "body_radius", "legs", "footsteps")


@dataclass(frozen=True)
class Footstep:
    """One transition of the footstep set: where the LEFT swing foot lands relative to the RIGHT stance foot.

    Attributes:
        dx_m: ahead of the stance foot, along its yaw [m].
        dy_m: to the left of the stance foot [m] (positive; the right-foot swing mirrors it).
        dyaw_rad: yaw of the new foot relative to the stance foot [rad].
        cost: the transition's own cost (in metres of walking, comparable with the cost-to-go).
        max_step_up_m, max_step_down_m: this step's height limits [m]; None: the robot's.
        clearance_m: this step's swing clearance (its step-over height) [m]; None: the robot's.
    """

    dx_m: float
    dy_m: float
    dyaw_rad: float
    cost: float
    max_step_up_m: float | None = None
    max_step_down_m: float | None = None
    clearance_m: float | None = None

    def mirrored(self) -> Footstep:
        """The same transition for a right-foot swing relative to a left stance foot."""
        return Footstep(self.dx_m, -self.dy_m, -self.dyaw_rad, self.cost, self.max_step_up_m,
                        self.max_step_down_m, self.clearance_m)


@dataclass(frozen=True)
class LegGeometry:
    """Leg dimensions of the URDF biped [m]: hip spacing, thigh and shin lengths, ankle joint above the sole."""

    hip_width_m: float = 0.18
    thigh_m: float = 0.30
    shin_m: float = 0.30
    ankle_height_m: float = 0.05


@dataclass(frozen=True)
class RobotSpec:
    """A validated robot description.

    Attributes:
        name: robot name.
        urdf_path: absolute path of the URDF file.
        foot_length_m, foot_width_m: sole rectangle, centred on the foothold [m].
        stance_width_m: nominal distance between the feet's centres [m].
        max_step_up_m, max_step_down_m: largest height change between consecutive footholds [m] (a footstep
            may lower them for itself).
        step_over_height_m: swing clearance: swept terrain must stay below this above the feet [m] (a
            footstep's ``clearance`` may lower it for itself).
        body_radius_m: body footprint radius for the mid tier [m].
        legs: leg geometry for the kinematic biped.
        footsteps: the transition set (left-foot swing relative to the right stance foot).
    """

    name: str
    urdf_path: Path
    foot_length_m: float
    foot_width_m: float
    stance_width_m: float
    max_step_up_m: float
    max_step_down_m: float
    step_over_height_m: float
    body_radius_m: float
    legs: LegGeometry
    footsteps: tuple[Footstep, ...]
    source: Path | None = None

    @property
    def max_step_length_m(self) -> float:
        """Longest reach of any transition from the stance foot [m]."""
        return max((f.dx_m**2 + f.dy_m**2) ** 0.5 for f in self.footsteps)

    def step_limits(self) -> np.ndarray:
        """(T, 3) float64 ``[max_step_up_m, max_step_down_m, clearance_m]`` of each transition (the robot's
        values where a footstep has none)."""
        return np.array([[self.max_step_up_m if f.max_step_up_m is None else f.max_step_up_m,
                          self.max_step_down_m if f.max_step_down_m is None else f.max_step_down_m,
                          self.step_over_height_m if f.clearance_m is None else f.clearance_m]
                         for f in self.footsteps], np.float64).reshape(-1, 3)


def load_robot(path: str | Path = "biped") -> RobotSpec:
    """Load a robot description; a bundled one may be named without a path (``"biped"``).

    Raises:
        RobotSpecError: the file is missing or any value is invalid (file, key and line in the message).
    """
    from bipedsim.resources import resolve_robot

    r = SpecReader.from_file(resolve_robot(path), RobotSpecError)
    return parse_robot(r)


def parse_robot(r: SpecReader) -> RobotSpec:
    d = r.mapping(r.data, "", TOP_KEYS)
    urdf = r.resolve_path(r.require(d, "urdf"), "urdf")
    foot = r.mapping(r.require(d, "foot"), "foot", ("length", "width"))
    legs_d = r.mapping(d.get("legs", {}) or {}, "legs", ("hip_width", "thigh", "shin", "ankle_height"))
    defaults = LegGeometry()
    legs = LegGeometry(
        *(r.number(legs_d.get(k, getattr(defaults, f"{k}_m")), join("legs", k), positive=True)
          for k in ("hip_width", "thigh", "shin", "ankle_height")))
    steps = []
    for i, s in enumerate(r.sequence(r.require(d, "footsteps"), "footsteps")):
        k = join("footsteps", i)
        m = r.mapping(s, k, ("dx", "dy", "dyaw", "cost") + STEP_LIMIT_KEYS)
        dy = r.number(r.require(m, "dy", k), join(k, "dy"), positive=True)
        limits = [r.number(m[name], join(k, name), nonneg=True) if name in m else None for name in STEP_LIMIT_KEYS]
        steps.append(Footstep(r.number(r.require(m, "dx", k), join(k, "dx")), dy,
                              r.number(m.get("dyaw", 0.0), join(k, "dyaw"), minimum=-1.6, maximum=1.6),
                              r.number(r.require(m, "cost", k), join(k, "cost"), positive=True), *limits))
    if not steps:
        r.fail("footsteps", "needs at least one transition")
    foot_w = r.number(r.require(foot, "width", "foot"), "foot.width", positive=True)
    robot_wide = {name: r.number(r.require(d, name), name, positive=name == "step_over_height", nonneg=True)
                  for name in ("max_step_up", "max_step_down", "step_over_height")}
    for i, s in enumerate(steps):
        for name, value, top in (("max_step_up", s.max_step_up_m, "max_step_up"),
                                 ("max_step_down", s.max_step_down_m, "max_step_down"),
                                 ("clearance", s.clearance_m, "step_over_height")):
            if value is not None and value > robot_wide[top]:
                r.fail(join(join("footsteps", i), name), f"{value:g} m exceeds the robot's {top} "
                       f"({robot_wide[top]:g} m); a footstep may only lower it")
    for i, s in enumerate(steps):
        if s.dy_m < foot_w:
            r.fail(join(join("footsteps", i), "dy"), f"{s.dy_m:g} m puts the feet on top of each other "
                   f"(foot width {foot_w:g} m)")
    return RobotSpec(
        name=r.string(d.get("name", r.path.stem), "name"),
        urdf_path=urdf,
        foot_length_m=r.number(r.require(foot, "length", "foot"), "foot.length", positive=True),
        foot_width_m=foot_w,
        stance_width_m=r.number(r.require(d, "stance_width"), "stance_width", positive=True),
        max_step_up_m=r.number(r.require(d, "max_step_up"), "max_step_up", nonneg=True),
        max_step_down_m=r.number(r.require(d, "max_step_down"), "max_step_down", nonneg=True),
        step_over_height_m=r.number(r.require(d, "step_over_height"), "step_over_height", positive=True),
        body_radius_m=r.number(d.get("body_radius", 0.25), "body_radius", positive=True),
        legs=legs,
        footsteps=tuple(steps),
        source=r.path,
    )
