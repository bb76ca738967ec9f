"""The robot description (``robots/*.yaml``), loaded into a validated frozen dataclass."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from bipedsim.errors import RobotSpecError
from bipedsim.robot.leg_chain import LegChain
from bipedsim.robot.spec_types import Footstep, LegGeometry
from bipedsim.robot.urdf_legs import build_legs
from bipedsim.robot.urdf_model import UrdfError, load_urdf
from bipedsim.specio import SpecReader, join

__all__ = ["Footstep", "LegGeometry", "RobotSpec", "load_robot", "parse_robot"]

TOP_KEYS = ("name", "urdf", "base_link", "sensor_link", "foot", "stance_width", "max_step_up", "max_step_down",
            "step_over_height", "body_radius", "body_box", "legs", "home", "ik", "footsteps", "description")
IK_CHOICES = ("auto", "numerical")
#: Per-footstep limits (defaults: the robot-wide ``max_step_up``, ``max_step_down``, ``step_over_height``).
STEP_LIMIT_KEYS = ("max_step_up", "max_step_down", "clearance")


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
        body_radius_m: body footprint radius [m]: the mid tier's clearance, and the footstep planner's body
            disc around the feet's midpoint unless ``body_box_m`` is given.
        body_box_m: (length along the stance's yaw, width) of a box body footprint for the footstep planner's
            body check [m]; None: the disc of ``body_radius_m``.
        legs: leg geometry (measured from the URDF) for the pelvis planner and the closed-form IK.
        footsteps: the transition set (left-foot swing relative to the right stance foot).
        source: the YAML file it was read from.
        base_link: the URDF's root link (the pelvis); its frame is the pelvis frame.
        sensor_link: the link the raycast sensor sits on (None: the sensor settings' height and offset).
        chains: ``"left"``/``"right"`` -> the leg's chain from the hip to the sole frame.
        home_rad: joint name -> angle of the home posture [rad] (joints not named stay at 0).
        closed_form: True when the closed-form leg IK applies; else the numerical IK is used.
        description: one line about the robot (listed by ``bipedsim worlds``).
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
    base_link: str = "pelvis"
    sensor_link: str | None = None
    chains: dict[str, LegChain] = field(default_factory=dict, compare=False)
    home_rad: dict[str, float] = field(default_factory=dict)
    closed_form: bool = True
    description: str = ""
    body_box_m: tuple[float, float] | None = None

    @property
    def body_clearance_height_m(self) -> float:
        """Terrain higher than this above the higher foot, inside the body footprint, collides with the body [m].

        The larger of the step-over height and the largest step up: what a foot may step onto is no wall.
        """
        return max(self.step_over_height_m, self.max_step_up_m)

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


#: Largest URDF file read [bytes].
MAX_URDF_BYTES = 16_000_000


def check_urdf(r: SpecReader, urdf: Path) -> None:
    """The ``urdf`` file must exist and be a URDF (XML whose root is ``<robot>``); errors name the robot file's
    ``urdf`` line and never quote the file's content."""
    import xml.etree.ElementTree as ET

    if not urdf.is_file():
        r.fail("urdf", f"URDF file not found: {urdf}" if not urdf.is_dir() else f"{urdf} is a folder, not a URDF")
    try:
        if urdf.stat().st_size > MAX_URDF_BYTES:
            r.fail("urdf", f"{urdf} is larger than {MAX_URDF_BYTES // 1_000_000} MB; not a URDF")
        text = urdf.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        r.fail("urdf", f"cannot read {urdf} as a URDF ({exc.__class__.__name__})")
    if "<!ENTITY" in text:
        r.fail("urdf", f"{urdf}: XML entities are not allowed in a URDF")
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        r.fail("urdf", f"{urdf} is not a URDF (not XML: {exc.msg if hasattr(exc, 'msg') else 'parse error'})")
    if root.tag != "robot":
        r.fail("urdf", f"{urdf} is not a URDF (its XML root is <{root.tag[:40]}>, expected <robot>)")


def parse_robot(r: SpecReader) -> RobotSpec:
    """Validate a parsed robot YAML document, its URDF included (see ``docs/manual/robots.md``)."""
    d = r.mapping(r.data, "", TOP_KEYS)
    urdf = r.resolve_path(r.require(d, "urdf"), "urdf")
    check_urdf(r, urdf)
    try:
        model = load_urdf(urdf)
    except UrdfError as exc:
        r.fail("urdf", str(exc))
    base = r.string(d.get("base_link", model.root), "base_link")
    if base not in model.links:
        r.fail("base_link", f"link {base!r} is not in the URDF {urdf.name}")
    if base != model.root:
        r.fail("base_link", f"{base!r} must be the URDF's root link ({model.root!r})")
    sensor = None
    if "sensor_link" in d:
        sensor = r.string(d["sensor_link"], "sensor_link")
        if sensor not in model.links:
            r.fail("sensor_link", f"link {sensor!r} is not in the URDF {urdf.name}")
    foot = r.mapping(r.require(d, "foot"), "foot", ("length", "width"))
    foot_l = r.number(r.require(foot, "length", "foot"), "foot.length", positive=True)
    foot_w = r.number(r.require(foot, "width", "foot"), "foot.width", positive=True)
    home_d = r.mapping(d.get("home", {}) or {}, "home")
    home: dict[str, float] = {}
    for name, value in home_d.items():
        key = join("home", str(name))
        if name not in model.joints or model.joints[name].kind not in ("revolute", "continuous"):
            r.fail(key, f"{name!r} is not a revolute joint of the URDF {urdf.name}")
        j = model.joints[name]
        home[str(name)] = r.number(value, key, minimum=j.lower_rad, maximum=j.upper_rad)
    ik = r.string(d.get("ik", "auto"), "ik", IK_CHOICES)
    legs = build_legs(r, model, base, r.mapping(r.require(d, "legs"), "legs", ("left", "right")), home,
                      foot_l, foot_w, ik == "numerical")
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
    reach_m = 2.0 * legs.geometry.reach
    for i, s in enumerate(steps):
        length_m = (s.dx_m**2 + s.dy_m**2) ** 0.5
        if length_m > reach_m:
            r.fail(join("footsteps", i), f"a step of {length_m:g} m is longer than the legs reach "
                   f"(2 x the hip-to-ankle reach = {reach_m:g} m)")
    body_box = None
    if d.get("body_box") is not None:
        box = r.mapping(d["body_box"], "body_box", ("length", "width"))
        body_box = (r.number(r.require(box, "length", "body_box"), "body_box.length", positive=True),
                    r.number(r.require(box, "width", "body_box"), "body_box.width", positive=True))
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
        foot_length_m=foot_l,
        foot_width_m=foot_w,
        stance_width_m=r.number(r.require(d, "stance_width"), "stance_width", positive=True),
        max_step_up_m=r.number(r.require(d, "max_step_up"), "max_step_up", nonneg=True),
        max_step_down_m=r.number(r.require(d, "max_step_down"), "max_step_down", nonneg=True),
        step_over_height_m=r.number(r.require(d, "step_over_height"), "step_over_height", positive=True),
        body_radius_m=r.number(d.get("body_radius", 0.25), "body_radius", positive=True),
        legs=legs.geometry,
        footsteps=tuple(steps),
        source=r.path,
        base_link=base,
        sensor_link=sensor,
        chains=legs.chains,
        home_rad=home,
        closed_form=legs.closed_form,
        description=r.string(d["description"], "description").strip() if d.get("description") is not None else "",
        body_box_m=body_box,
    )
