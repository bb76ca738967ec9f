"""The building loaded into PyBullet: static concave collision meshes plus, where something renders, OBJ visual meshes.

Every PyBullet call names its client, so several scenes can live in one process. Visual meshes are written
as OBJ files named by their content hash (PyBullet caches meshes by file name for the whole process, and the
EGL renderer crashes on in-memory visual vertices).
"""

from __future__ import annotations

import hashlib
import logging
import math
import os
import tempfile
from collections.abc import Iterable
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import pybullet as p
import trimesh

from bipedsim.errors import OptionsError
from bipedsim.pbclient import connect
from bipedsim.world.building import COLORS, BuildingMeshes, build_meshes, obstacle_mesh_local, obstacle_pose
from bipedsim.world.model import Obstacle, World

log = logging.getLogger(__name__)

#: PyBullet's limit on vertices per mesh shape is 131,072; stay below it with a margin.
MAX_VERTICES_PER_SHAPE = 120_000


def mesh_cache_dir() -> Path:
    """Folder for the OBJ visual meshes (``$BIPEDSIM_CACHE`` or a per-user temp folder)."""
    root = os.environ.get("BIPEDSIM_CACHE")
    d = Path(root) if root else Path(tempfile.gettempdir()) / f"bipedsim-{os.getuid()}" / "meshes"
    try:
        d.mkdir(parents=True, exist_ok=True)
        why = None if os.access(d, os.W_OK | os.X_OK) else "Permission denied"
    except OSError as exc:
        why = exc.strerror or exc.__class__.__name__
    if why is not None:
        where = "BIPEDSIM_CACHE " if root else "mesh cache "
        raise OptionsError(f"{where}{d}: cannot write there ({why}); set BIPEDSIM_CACHE to a writable folder")
    return d


#: Part of every OBJ's name: change it when the way the OBJ text is made from a mesh changes.
_OBJ_FORMAT = b"flat-normals-v1"


def write_obj(mesh: trimesh.Trimesh) -> Path:
    """Write ``mesh`` with flat-shaded normals to an OBJ named by its content; returns the path.

    The name hashes the mesh's vertices and faces, so a mesh already in the cache is not exported again
    (exporting a building of thousands of walls as text takes seconds).
    """
    digest_in = hashlib.sha1(_OBJ_FORMAT)
    digest_in.update(np.ascontiguousarray(mesh.vertices, dtype=np.float64).tobytes())
    digest_in.update(np.ascontiguousarray(mesh.faces, dtype=np.int64).tobytes())
    path = mesh_cache_dir() / f"{digest_in.hexdigest()[:20]}.obj"
    if not path.exists():
        flat = mesh.copy()
        flat.unmerge_vertices()
        text = flat.export(file_type="obj", include_normals=True, include_texture=False)
        assert isinstance(text, str)
        tmp = path.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(text)
        os.replace(tmp, path)
    return path


def split_mesh(mesh: trimesh.Trimesh, max_vertices: int = MAX_VERTICES_PER_SHAPE) -> list[trimesh.Trimesh]:
    """Split a mesh into pieces of at most ``max_vertices`` vertices each (by face order)."""
    if len(mesh.vertices) <= max_vertices:
        return [mesh]
    faces_per_piece = max(1, max_vertices // 3)
    pieces = []
    for start in range(0, len(mesh.faces), faces_per_piece):
        sub = mesh.submesh([np.arange(start, min(start + faces_per_piece, len(mesh.faces)))], append=True)
        assert isinstance(sub, trimesh.Trimesh)
        pieces.append(sub)
    return pieces


def _quat_yaw(yaw_rad: float) -> tuple[float, float, float, float]:
    return (0.0, 0.0, float(np.sin(yaw_rad / 2)), float(np.cos(yaw_rad / 2)))


@dataclass
class BuildingScene:
    """A world's building in a PyBullet client.

    Attributes:
        world: the world it was built from.
        client: the PyBullet physics client id; pass it to every PyBullet call.
        static_bodies: body ids of floor, walls, stairs, the obstacles that stay put (merged), ramps, terrain
            (heightfields) and pit bottoms, by part name (a part may have several bodies).
        obstacle_bodies: body id of each movable obstacle (those named in ``movable``) and of each obstacle
            added later, in order; those with an ``id`` are also in ``obstacle_ids``.
        visuals: whether bodies have visual meshes (False: collision shapes only, nothing to render).
        body_obstacles: the obstacle each body of ``obstacle_bodies`` was made from (at its first pose).
    """

    world: World
    client: int
    owns_client: bool
    meshes: BuildingMeshes
    static_bodies: dict[str, list[int]] = field(default_factory=dict)
    obstacle_bodies: list[int] = field(default_factory=list)
    obstacle_ids: dict[str, int] = field(default_factory=dict)
    visuals: bool = True
    body_obstacles: dict[int, Obstacle] = field(default_factory=dict)

    @classmethod
    def create(cls, world: World, client: int | None = None, movable: Iterable[str] | None = None,
               visuals: bool = True) -> BuildingScene:
        """Build ``world`` in ``client``, or in a new DIRECT-mode client that the scene then owns.

        With ``visuals=False`` the bodies have collision shapes only: rays see the same, but nothing renders
        (exporting the visual meshes of a large building takes seconds).

        Obstacles named in ``movable`` (default: those the world's events move or remove) get a body each, so
        that :meth:`move_body` can place them; all other obstacles are merged into static meshes (one PyBullet
        body per obstacle takes about 1 ms to create, and worlds may hold 100k).
        """
        owns = client is None
        cid = connect(p.DIRECT) if client is None else client
        scene = cls(world=world, client=cid, owns_client=owns, meshes=build_meshes(world, movable),
                    visuals=visuals)
        scene._load()
        return scene

    def _load(self) -> None:
        for name, mesh in self.meshes.parts().items():
            if mesh is None:
                continue
            self.static_bodies[name] = [self._add_body(piece, COLORS[name]) for piece in split_mesh(mesh)]
        for obstacle, mesh in self.meshes.movable:
            self.add_obstacle(obstacle, mesh)
        log.debug("scene %s: %d static bodies, %d movable obstacles", self.world.name,
                  sum(len(b) for b in self.static_bodies.values()), len(self.obstacle_bodies))

    def _add_body(self, mesh: trimesh.Trimesh, rgba: tuple[float, float, float, float],
                  position: tuple[float, float, float] = (0.0, 0.0, 0.0), yaw_rad: float = 0.0) -> int:
        col = p.createCollisionShape(
            p.GEOM_MESH, vertices=np.asarray(mesh.vertices, dtype=np.float64),
            indices=np.asarray(mesh.faces, dtype=np.int32).ravel(), physicsClientId=self.client)
        vis = -1
        if self.visuals:
            vis = p.createVisualShape(p.GEOM_MESH, fileName=str(write_obj(mesh)), rgbaColor=rgba,
                                      physicsClientId=self.client)
        return p.createMultiBody(baseMass=0, baseCollisionShapeIndex=col, baseVisualShapeIndex=vis,
                                 basePosition=position, baseOrientation=_quat_yaw(yaw_rad),
                                 physicsClientId=self.client)

    def add_obstacle(self, obstacle: Obstacle, mesh: trimesh.Trimesh | None = None) -> int:
        """Add one obstacle body (its mesh in its own frame, placed at its pose); returns the body id."""
        position, yaw = obstacle_pose(obstacle)
        body = self._add_body(mesh if mesh is not None else obstacle_mesh_local(obstacle), COLORS["obstacles"],
                              position, yaw)
        self.obstacle_bodies.append(body)
        self.body_obstacles[body] = obstacle
        if obstacle.id is not None:
            self.obstacle_ids[obstacle.id] = body
        return body

    def standing_obstacles(self) -> list[Obstacle]:
        """Every obstacle of the scene where it stands now: the merged static ones as in the world, and each
        obstacle body at its current pose (read from PyBullet; removed obstacles are parked far below)."""
        movable = {id(o) for o, _ in self.meshes.movable}
        out = [o for o in self.world.obstacles if id(o) not in movable]
        for body in self.obstacle_bodies:
            (x, y, z), (_, _, qz, qw) = p.getBasePositionAndOrientation(body, physicsClientId=self.client)
            out.append(replace(self.body_obstacles[body], center_xy=(x, y), base_z_m=z,
                               yaw_rad=2.0 * math.atan2(qz, qw)))
        return out

    def move_body(self, body: int, position: tuple[float, float, float], yaw_rad: float) -> None:
        """Place a body at a new pose; rays see it at once."""
        p.resetBasePositionAndOrientation(body, position, _quat_yaw(yaw_rad), physicsClientId=self.client)

    def close(self) -> None:
        """Disconnect the client if this scene created it."""
        if self.owns_client and p.isConnected(self.client):
            p.disconnect(self.client)

    def __enter__(self) -> BuildingScene:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
