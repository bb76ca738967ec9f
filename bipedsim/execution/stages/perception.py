"""Perception stage: the head's scan, a look-around when one is due, and the cells under the soles.

The robot plans only on what it has sensed, plus the cells under its own soles (it stands on them).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from bipedsim.execution.intents import Escalate, Intent, RestartProgressWindow
from bipedsim.execution.stance import stance_yaw_rad
from bipedsim.planning.footsteps import Stance
from bipedsim.robot.spec import RobotSpec
from bipedsim.sensing.heightmap import SURFACE, UNKNOWN
from bipedsim.sensing.raycast import RaycastSensor, Scan
from bipedsim.sensing.tiled_heightmap import AnyHeightMap

#: Cells within this of a sole that are still unknown get the foot's height [m].
SOLE_MARGIN_M = 0.06


@dataclass(frozen=True)
class Perception:
    """What one perception stage did.

    Attributes:
        ground_z_m: the mean height of both feet, the sensor's ground reference [m].
        look_around_scans: extra scans the head panned for (0: no look-around).
        intents: the look-around's escalation and progress-window restart (empty without a look-around).
    """

    ground_z_m: float
    look_around_scans: int
    intents: tuple[Intent, ...] = ()


class PerceptionStage:
    """Scans into the sensed height map from the current stance.

    The first cycle looks around (a robot facing a wall has seen no floor to turn on) when
    ``look_around_at_start`` is set; :meth:`request_look_around` asks for one in the next cycle.

    Args:
        sensor: the raycast sensor, bound to the scene's client; its config holds the look-around settings.
        robot: the robot (foot size, for the sole stamping).
        sole_margin_m: see :data:`SOLE_MARGIN_M`.

    Attributes:
        last_scan: the head's scan of the latest cycle (None before the first), e.g. for drawing its rays.
    """

    def __init__(self, sensor: RaycastSensor, robot: RobotSpec, sole_margin_m: float = SOLE_MARGIN_M) -> None:
        self.sensor = sensor
        self.robot = robot
        self.sole_margin_m = sole_margin_m
        cfg = sensor.config
        self.look_around_pending = cfg.look_around_at_start and cfg.look_around_scans > 1
        self.last_scan: Scan | None = None

    def request_look_around(self) -> None:
        """Look around in the next cycle, when the options ask for it after escalations."""
        cfg = self.sensor.config
        self.look_around_pending = cfg.look_around_on_escalation and cfg.look_around_scans > 1

    def __call__(self, heightmap: AnyHeightMap, stance: Stance, rng: np.random.Generator) -> Perception:
        """Sense into ``heightmap`` from ``stance`` (noise from ``rng``), then stamp the soles."""
        ground_z = (stance.left.z_m + stance.right.z_m) / 2
        x, y = stance.midpoint_xy
        yaw = stance_yaw_rad(stance)
        self.last_scan = self.sensor.sense_into(heightmap, x, y, yaw, ground_z, rng)
        scans = 0
        intents: tuple[Intent, ...] = ()
        if self.look_around_pending:
            self.look_around_pending = False
            scans = len(self.sensor.look_around_into(heightmap, x, y, yaw, ground_z, rng))
            offsets = [round(float(a), 4) for a in self.sensor.config.look_around_offsets_rad()]
            # the robot may need a few steps to turn towards floor it has only now seen
            intents = (Escalate("look_around", {"head_yaw_offsets_rad": offsets}), RestartProgressWindow())
        stamp_soles(heightmap, stance, self.robot, self.sole_margin_m)
        return Perception(ground_z, scans, intents)


def stamp_soles(heightmap: AnyHeightMap, stance: Stance, robot: RobotSpec, margin_m: float = SOLE_MARGIN_M) -> None:
    """The robot feels the ground under its soles: those cells become known at the foot's height.

    Cells within ``margin_m`` around a sole that are still UNKNOWN get the foot's height too (at the start
    the head cannot see its own feet, and the swing check needs a little room around the old foothold).
    """
    hm = heightmap
    c = hm.cell_size_m
    passes = []  # (ix, iy, overwrite, z) per foot and margin, in the order they are stamped
    for f in (stance.left, stance.right):
        for margin, overwrite in ((margin_m, False), (0.0, True)):
            hl, hw = robot.foot_length_m / 2 + margin, robot.foot_width_m / 2 + margin
            u = np.arange(-hl + c / 4, hl, c / 2)
            v = np.arange(-hw + c / 4, hw, c / 2)
            uu, vv = np.meshgrid(u, v)
            cy, sy = math.cos(f.yaw_rad), math.sin(f.yaw_rad)
            xy = np.stack([f.x_m + cy * uu.ravel() - sy * vv.ravel(), f.y_m + sy * uu.ravel() + cy * vv.ravel()], 1)
            ix, iy = hm.cell_index(xy)
            ok = hm.in_bounds(ix, iy)
            passes.append((ix[ok], iy[ok], overwrite, f.z_m))
    all_ix = np.concatenate([p[0] for p in passes])
    all_iy = np.concatenate([p[1] for p in passes])
    x0, y0 = (int(all_ix.min()), int(all_iy.min())) if len(all_ix) else (0, 0)
    x1, y1 = (int(all_ix.max()) + 1, int(all_iy.max()) + 1) if len(all_ix) else (0, 0)
    with hm.edit((x0, y0, x1, y1)) as w:
        for ix, iy, overwrite, z_m in passes:
            lx, ly = ix - x0, iy - y0
            if not overwrite:
                keep = w.state[ly, lx] == UNKNOWN
                lx, ly = lx[keep], ly[keep]
            w.heights_m[ly, lx] = np.float32(z_m)
            w.state[ly, lx] = SURFACE
        w.version += 1
