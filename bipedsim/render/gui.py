"""The live window: PyBullet's own GUI showing a run as it happens, with the video's overlays.

:func:`open_gui_client` connects in GUI mode, failing at once with :class:`RendererError` when there is no
display (no ``$DISPLAY``, or the window cannot open: PyBullet ends the whole process when it cannot reach an X
server, so the connection is first tried in a child process). :class:`LiveWindow` is an executive observer:
it mirrors the scene in the window, poses the biped frame by frame, moves the same overlay bodies as the
video, writes the heads-up line as debug text above the robot, keeps the camera's target on the robot (the
mouse still turns and zooms it), and paces the frames to simulated time divided by ``speed``. Keys, read from
the window: space pauses and resumes, ``q`` quits (the run stops after the current cycle and its report is
still written).
"""

from __future__ import annotations

import logging
import math
import os
import subprocess
import sys
import time
from collections.abc import Callable
from typing import Any

import pybullet as p

from bipedsim.errors import OptionsError, RendererError
from bipedsim.execution.report import CycleRecord
from bipedsim.render.hud import hud_text
from bipedsim.render.overlays import Overlays, OverlayState
from bipedsim.render.renderer import quiet_fds
from bipedsim.render.run_video import executive_state
from bipedsim.robot.biped import BipedPose, KinematicBiped
from bipedsim.robot.spec import RobotSpec
from bipedsim.world import World
from bipedsim.world.event_player import EventPlayer
from bipedsim.world.scene import BuildingScene

log = logging.getLogger(__name__)

#: Seconds the child process may take to open and close a GUI window.
GUI_PROBE_TIMEOUT_S = 30.0
SPACE_KEY = ord(" ")
QUIT_KEY = ord("q")

_PROBE = """
import sys
import pybullet as p
c = p.connect(p.GUI)
sys.exit(0 if c >= 0 else 4)
"""


def gui_available() -> tuple[bool, str]:
    """Whether a PyBullet GUI window opens here (tried in a child process).

    Returns:
        ``(ok, reason)``: reason is empty when ok, else a short explanation.
    """
    if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
        return False, "no display ($DISPLAY is not set)"
    try:
        res = subprocess.run([sys.executable, "-c", _PROBE], capture_output=True, text=True,
                             timeout=GUI_PROBE_TIMEOUT_S, check=False)
    except (OSError, subprocess.TimeoutExpired) as exc:
        return False, f"the window did not open ({exc})"
    if res.returncode == 0:
        return True, ""
    lines = [ln for ln in (res.stdout + res.stderr).strip().splitlines() if ln.strip()]
    cannot = [ln for ln in lines if "cannot" in ln.lower() or "error" in ln.lower()]
    detail = (cannot or lines or [f"exit status {res.returncode}"])[-1].strip()
    return False, f"the window did not open on display {os.environ.get('DISPLAY', '?')!r} ({detail})"


def open_gui_client() -> int:
    """Connect to PyBullet in GUI mode, with its side panels hidden.

    Raises:
        RendererError: there is no display or the window cannot open.
    """
    ok, reason = gui_available()
    if not ok:
        raise RendererError(f"--gui needs a display: {reason}; run without --gui (or with --video) instead")
    with quiet_fds():  # the GUI prints its OpenGL set-up from C
        client = int(p.connect(p.GUI))
    if client < 0:
        raise RendererError("--gui: PyBullet could not open its window")
    # The window redraws continuously while rendering is on, which on a software OpenGL takes a core away
    # from planning: it is switched on only while a step is shown (see LiveWindow).
    for flag, value in ((p.COV_ENABLE_GUI, 0), (p.COV_ENABLE_SHADOWS, 1),
                        (p.COV_ENABLE_KEYBOARD_SHORTCUTS, 0), (p.COV_ENABLE_RENDERING, 0)):
        p.configureDebugVisualizer(flag, value, physicsClientId=client)
    return client


class Pacer:
    """Real-time pacing and the pause/quit keys of the live window.

    Args:
        frame_s: real seconds one frame should stay on screen.
        keys: returns the window's keyboard events (``{key code: state flags}``, as
            ``pybullet.getKeyboardEvents``).
        clock: monotonic clock [s].
        sleep: waits the given seconds.

    Attributes:
        paused: whether the run is paused (space toggles).
        quit: whether ``q`` was pressed.
    """

    def __init__(self, frame_s: float, keys: Callable[[], dict[int, int]],
                 clock: Callable[[], float] = time.monotonic, sleep: Callable[[float], None] = time.sleep) -> None:
        self.frame_s = frame_s
        self.keys = keys
        self.clock = clock
        self.sleep = sleep
        self.paused = False
        self.quit = False
        self._due_s: float | None = None

    def poll(self) -> None:
        """Read the keys: space toggles the pause, ``q`` quits."""
        for key, state in self.keys().items():
            if not state & p.KEY_WAS_TRIGGERED:
                continue
            if key == SPACE_KEY:
                self.paused = not self.paused
                log.info("live window %s", "paused" if self.paused else "resumed")
            elif key == QUIT_KEY:
                self.quit = True

    def wait(self) -> None:
        """Hold the frame just shown until its time is up, and stay here while paused (until resumed or quit)."""
        self.poll()
        while self.paused and not self.quit:
            self.sleep(0.05)
            self.poll()
            self._due_s = None  # after a pause the clock restarts from now
        now = self.clock()
        if self._due_s is None or now > self._due_s + self.frame_s:  # slower than real time: do not catch up
            self._due_s = now
        self._due_s += self.frame_s
        while not self.quit:
            left = self._due_s - self.clock()
            if left <= 0:
                break
            self.sleep(min(left, 0.05))
            self.poll()


class LiveWindow:
    """Executive observer showing each cycle in a GUI client, paced to simulated time / ``speed``.

    The executive plans in its own DIRECT client (every PyBullet call to a GUI client is a round trip to the
    window's thread, far too slow for sensing); the window holds a mirror of the scene: the building, the
    world events replayed by time, the URDF biped posed like the executive's, and the overlays.

    Args:
        client: a GUI client from :func:`open_gui_client`.
        world: the world the executive runs in.
        robot: its robot description.
        step_duration_s: simulated seconds per cycle.
        frames_per_step: poses shown per step.
        speed: how many times faster than real time to play.
    """

    def __init__(self, client: int, world: World, robot: RobotSpec, step_duration_s: float,
                 frames_per_step: int, speed: float = 1.0) -> None:
        if not (speed > 0 and math.isfinite(speed)):
            raise OptionsError(f"--speed {speed}: must be a positive number")
        self.client = client
        self.scene = BuildingScene.create(world, client)
        self.biped = KinematicBiped(client, robot)
        self.events = EventPlayer(world.events, self.scene)
        self.overlays = Overlays(client)
        self.pacer = Pacer(step_duration_s / frames_per_step / speed, self._keys)
        self._text_id = -1
        self._target_xyz: tuple[float, float, float] | None = None
        self._previous_s: float | None = None

    @property
    def quit(self) -> bool:
        """Whether the user quit (``q``) or closed the window."""
        return self.pacer.quit

    def _keys(self) -> dict[int, int]:
        try:
            return dict(p.getKeyboardEvents(physicsClientId=self.client))
        except p.error:  # the window was closed
            self.pacer.quit = True
            return {}

    def show(self, state: OverlayState) -> None:
        """Pose the overlays, the heads-up text and the camera for ``state`` (the robot already posed)."""
        c = self.client
        self.overlays.apply(state)
        x, y = state.robot_xy
        z = state.robot_z_m
        self._text_id = p.addUserDebugText(state.hud_text, (x, y, z + 1.75), textColorRGB=(0.05, 0.05, 0.05),
                                           textSize=1.4, replaceItemUniqueId=self._text_id, physicsClientId=c)
        if self._target_xyz is None:
            yaw_deg, pitch_deg, dist_m = math.degrees(state.robot_yaw_rad) - 90.0, -35.0, 4.5
            self._target_xyz = (x, y, z + 0.6)
        else:  # keep the user's view angles and zoom, move the target after the robot
            cam = p.getDebugVisualizerCamera(physicsClientId=c)
            yaw_deg, pitch_deg, dist_m = cam[8], cam[9], cam[10]
            tx, ty, tz = self._target_xyz
            a = 0.15  # smoothing of the camera target per frame
            self._target_xyz = (tx + a * (x - tx), ty + a * (y - ty), tz + a * (z + 0.6 - tz))
        p.resetDebugVisualizerCamera(dist_m, yaw_deg, pitch_deg, self._target_xyz, physicsClientId=c)

    def __call__(self, ex: Any, record: CycleRecord, poses: list[BipedPose]) -> None:
        if self.quit:
            return
        try:
            if self._previous_s is None:
                left, right = ex.report.start_footholds
                self.biped.set_stance(left[:4], right[:4])
            self.events.apply_due(self._previous_s or 0.0)  # as the executive did at the cycle's start
            self._previous_s = record.sim_time_s
            p.configureDebugVisualizer(p.COV_ENABLE_RENDERING, 1, physicsClientId=self.client)
            state = executive_state(ex, record, hud_text(record.step, record.sim_time_s, record.state))
            frames: list[BipedPose | None] = list(poses) if poses else [None] * ex.frames_per_step  # held
            for pose in frames:
                if pose is not None:
                    self.biped.apply(pose)
                self.show(state)
                self.pacer.wait()
                if self.quit:
                    break
            p.configureDebugVisualizer(p.COV_ENABLE_RENDERING, 0, physicsClientId=self.client)
        except p.error:  # the window was closed
            log.info("live window closed")
            self.pacer.quit = True
