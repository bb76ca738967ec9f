"""A URDF file read into plain data: links, joints (origin, axis, limits) and the sole geometry of a link.

Only what the kinematic biped needs is read: the kinematic tree and the collision (else visual) shapes of a
link, whose horizontal extent is compared with the robot description's foot rectangle. Parsing uses the
standard library's ``xml.etree``; mesh extents come from trimesh.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np


class UrdfError(ValueError):
    """The URDF file cannot be read (the robot description turns it into a one-line error)."""


def rotation_rpy(rpy: np.ndarray) -> np.ndarray:
    """(3, 3) rotation of URDF roll-pitch-yaw angles (fixed axes x, y, z)."""
    r, p, y = (float(v) for v in rpy)
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def transform(xyz: np.ndarray, rotation: np.ndarray) -> np.ndarray:
    """(4, 4) homogeneous transform of a translation (3,) and a rotation (3, 3)."""
    t = np.eye(4)
    t[:3, :3] = rotation
    t[:3, 3] = xyz
    return t


@dataclass(frozen=True)
class UrdfJoint:
    """One joint.

    Attributes:
        name, kind: joint name and URDF type (``revolute``, ``continuous``, ``prismatic``, ``fixed``, ...).
        parent, child: link names.
        origin: (4, 4) float64 child joint frame in the parent link frame.
        axis: (3,) float64 unit axis in the joint frame.
        lower_rad, upper_rad: joint limits (``-inf``/``inf`` for a continuous joint).
    """

    name: str
    kind: str
    parent: str
    child: str
    origin: np.ndarray
    axis: np.ndarray
    lower_rad: float
    upper_rad: float


@dataclass(frozen=True)
class UrdfModel:
    """A URDF's kinematic tree.

    Attributes:
        path: the file.
        root: the root link (no parent joint).
        links: link name -> its XML element (for geometry).
        joints: joint name -> joint.
    """

    path: Path
    root: str
    links: dict[str, ET.Element]
    joints: dict[str, UrdfJoint]

    def parent_joint(self, link: str) -> UrdfJoint | None:
        """The joint whose child is ``link`` (None for the root)."""
        for j in self.joints.values():
            if j.child == link:
                return j
        return None

    def path_between(self, base: str, tip: str) -> list[UrdfJoint] | None:
        """Joints from ``base`` down to ``tip`` in order, or None when ``tip`` does not hang below ``base``."""
        chain: list[UrdfJoint] = []
        link = tip
        while link != base:
            j = self.parent_joint(link)
            if j is None:
                return None
            chain.append(j)
            link = j.parent
        return chain[::-1]

    def fixed_transform(self, base: str, tip: str) -> np.ndarray | None:
        """(4, 4) pose of ``tip`` in ``base`` when every joint between them sits at zero; None if unrelated."""
        chain = self.path_between(base, tip)
        if chain is None:
            return None
        t = np.eye(4)
        for j in chain:
            t = t @ j.origin
        return t

    def sole_points(self, link: str) -> np.ndarray:
        """(m, 3) float64 corner points of the link's collision shapes (else visual shapes), in the link frame.

        Boxes and cylinders give their bounding-box corners, spheres their extreme points, meshes their
        vertices' bounds. Empty (0, 3) when the link has no shape.
        """
        el = self.links[link]
        for tag in ("collision", "visual"):
            pts = [_shape_points(s, self.path.parent) for s in el.findall(tag)]
            pts = [p for p in pts if len(p)]
            if pts:
                return np.vstack(pts)
        return np.zeros((0, 3))


def _floats(text: str | None, n: int, default: float = 0.0) -> np.ndarray:
    if text is None:
        return np.full(n, default)
    vals = [float(v) for v in text.split()]
    if len(vals) != n:
        raise UrdfError(f"expected {n} numbers, got {text!r}")
    return np.array(vals)


def _origin(el: ET.Element | None) -> np.ndarray:
    if el is None:
        return np.eye(4)
    return transform(_floats(el.get("xyz"), 3), rotation_rpy(_floats(el.get("rpy"), 3)))


def _box_corners(half: np.ndarray) -> np.ndarray:
    signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], dtype=np.float64)
    return signs * half[None, :]


def _shape_points(shape: ET.Element, folder: Path) -> np.ndarray:
    """Corner points (m, 3) of one ``<collision>``/``<visual>`` element in its link's frame."""
    t = _origin(shape.find("origin"))
    g = shape.find("geometry")
    if g is None or len(g) == 0:
        return np.zeros((0, 3))
    geom = g[0]
    if geom.tag == "box":
        pts = _box_corners(_floats(geom.get("size"), 3) / 2)
    elif geom.tag == "sphere":
        r = float(geom.get("radius", "0"))
        pts = _box_corners(np.array([r, r, r]))
    elif geom.tag == "cylinder":
        r, h = float(geom.get("radius", "0")), float(geom.get("length", "0"))
        pts = _box_corners(np.array([r, r, h / 2]))
    elif geom.tag == "mesh":
        import trimesh

        name = geom.get("filename", "")
        file = folder / name.replace("package://", "")
        if not file.is_file():
            return np.zeros((0, 3))
        mesh = trimesh.load_mesh(str(file))
        scale = _floats(geom.get("scale"), 3, 1.0)
        lo, hi = mesh.bounds * scale[None, :]
        pts = _box_corners((hi - lo) / 2) + (lo + hi)[None, :] / 2
    else:
        return np.zeros((0, 3))
    return pts @ t[:3, :3].T + t[:3, 3][None, :]


def load_urdf(path: str | Path) -> UrdfModel:
    """Read a URDF file.

    Raises:
        UrdfError: unreadable XML, a joint without parent or child, or no single root link.
    """
    p = Path(path)
    try:
        tree = ET.parse(p)
    except (OSError, ET.ParseError) as exc:
        raise UrdfError(f"cannot read URDF {p}: {exc}") from None
    robot = tree.getroot()
    links = {el.get("name", ""): el for el in robot.findall("link")}
    joints: dict[str, UrdfJoint] = {}
    for el in robot.findall("joint"):
        name, kind = el.get("name", ""), el.get("type", "")
        parent, child = el.find("parent"), el.find("child")
        if parent is None or child is None:
            raise UrdfError(f"joint {name!r} has no parent or child")
        lim = el.find("limit")
        if kind == "continuous" or lim is None:
            lo, hi = -math.inf, math.inf
        else:
            lo, hi = float(lim.get("lower", "0")), float(lim.get("upper", "0"))
        axis = _floats(el.find("axis").get("xyz") if el.find("axis") is not None else None, 3)  # type: ignore[union-attr]
        if el.find("axis") is None:
            axis = np.array([1.0, 0.0, 0.0])
        n = float(np.linalg.norm(axis))
        joints[name] = UrdfJoint(name, kind, parent.get("link", ""), child.get("link", ""), _origin(el.find("origin")),
                                 axis / n if n > 0 else axis, lo, hi)
    children = {j.child for j in joints.values()}
    roots = [name for name in links if name not in children]
    if len(roots) != 1:
        raise UrdfError(f"{p}: expected one root link, found {roots}")
    return UrdfModel(p, roots[0], links, joints)
