"""Offscreen rendering of a PyBullet client: the EGL plugin when it works, otherwise TinyRenderer.

PyBullet's ``eglRenderer`` plugin renders through EGL (a GPU, or Mesa's llvmpipe on the CPU) in DIRECT mode.
When EGL cannot start, the plugin ends the whole process (``exit(1)``, "failed to EGL with glad") instead of
returning an error, so whether it works is first probed in a child process (once per process, cached).
Choices: ``egl`` (fails with :class:`RendererError` when the probe fails), ``tiny`` (PyBullet's built-in
software renderer, always there) and ``auto`` (EGL when the probe succeeds, else TinyRenderer).

The plugin prints to stdout from C; loading it is done with file descriptors 1 and 2 silenced.

Measured traps (pybullet 3.2.7): once loaded into a client the plugin serves EVERY later ``getCameraImage`` of
that client, whatever ``renderer`` flag is passed; ``unloadPlugin`` leaves renders returning the last image and a
second ``loadPlugin`` after an unload crashes the process (segfault). So the plugin is never unloaded; loading
it again into a client that has it is harmless (PyBullet returns the same plugin id without re-initialising).
Bodies created BEFORE the plugin was loaded are invisible to it: attach the renderer (:meth:`Renderer.open`)
right after connecting, before the building and the robot are loaded. A client that already holds bodies gets
TinyRenderer in ``auto`` and a :class:`RendererError` for an explicit ``egl``. A shapeless marker body carrying
user data records that a client has the plugin, so later :meth:`Renderer.open` calls find it.
"""

from __future__ import annotations

import contextlib
import ctypes
import functools
import logging
import os
import pkgutil
import subprocess
import sys
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np
import pybullet as p

from bipedsim.errors import RendererError
from bipedsim.render.camera import CameraView

log = logging.getLogger(__name__)

RENDERER_CHOICES = ("egl", "tiny", "auto")

#: User-data key on the marker body of a client that has the EGL plugin loaded (value: the plugin id).
EGL_MARKER_KEY = "bipedsim.egl_plugin"
#: Where the shapeless marker body sits (far below the floor, out of every view and ray).
EGL_MARKER_XYZ = (0.0, 0.0, -60.0)

#: Seconds the EGL probe may take (it imports pybullet and renders one small frame).
EGL_PROBE_TIMEOUT_S = 60.0

_PROBE = """
import pkgutil, sys
import pybullet as p
loader = pkgutil.get_loader("eglRenderer")
if loader is None:
    sys.exit(3)
c = p.connect(p.DIRECT)
if p.loadPlugin(loader.get_filename(), "_eglRendererPlugin", physicsClientId=c) < 0:
    sys.exit(4)
v = p.createVisualShape(p.GEOM_BOX, halfExtents=[0.5, 0.5, 0.5], rgbaColor=[1, 0, 0, 1], physicsClientId=c)
p.createMultiBody(0, -1, v, physicsClientId=c)
view = p.computeViewMatrix([3, 3, 3], [0, 0, 0], [0, 0, 1], physicsClientId=c)
proj = p.computeProjectionMatrixFOV(60, 1.0, 0.1, 20, physicsClientId=c)
img = p.getCameraImage(32, 32, view, proj, renderer=p.ER_BULLET_HARDWARE_OPENGL, physicsClientId=c)
import numpy as np
rgb = np.reshape(np.asarray(img[2], dtype=np.uint8), (32, 32, 4))[..., :3]
sys.exit(0 if rgb.std() > 1 else 5)
"""

_PROBE_REASONS = {3: "the eglRenderer plugin is not part of this pybullet build",
                  4: "pybullet could not load the eglRenderer plugin",
                  5: "the EGL renderer produced a blank image"}


def egl_plugin_path() -> str | None:
    """File of PyBullet's ``eglRenderer`` plugin, or None when this pybullet build has none."""
    loader = pkgutil.get_loader("eglRenderer")
    if loader is None:
        return None
    get_filename = getattr(loader, "get_filename", None)
    return str(get_filename()) if get_filename is not None else None


@functools.lru_cache(maxsize=1)
def egl_available() -> tuple[bool, str]:
    """Whether the EGL plugin loads and renders here, probed in a child process (cached).

    Returns:
        ``(ok, reason)``: reason is empty when ok, else a short explanation for error messages.
    """
    if egl_plugin_path() is None:
        return False, _PROBE_REASONS[3]
    try:
        res = subprocess.run([sys.executable, "-c", _PROBE], capture_output=True, text=True,
                             timeout=EGL_PROBE_TIMEOUT_S, check=False)
    except (OSError, subprocess.TimeoutExpired) as exc:
        return False, f"the EGL probe did not finish ({exc})"
    if res.returncode == 0:
        return True, ""
    tail = (res.stdout + res.stderr).strip().splitlines()
    detail = _PROBE_REASONS.get(res.returncode) or (tail[-1] if tail else f"exit status {res.returncode}")
    return False, f"EGL does not start here: {detail} (Debian/Ubuntu: apt-get install libegl1 libegl-mesa0)"


@contextlib.contextmanager
def quiet_fds() -> Iterator[None]:
    """Silence C-level stdout and stderr for the block (PyBullet's plugins print from C)."""
    libc = None
    with contextlib.suppress(OSError):
        libc = ctypes.CDLL(None)
    try:
        sys.stdout.flush()
        sys.stderr.flush()
        saved = (os.dup(1), os.dup(2))
    except (OSError, ValueError, AttributeError):
        yield
        return
    null = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(null, 1)
        os.dup2(null, 2)
        yield
    finally:
        if libc is not None:
            libc.fflush(None)
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in (*saved, null):
            os.close(fd)


def disconnect(client: int) -> None:
    """Disconnect ``client`` if connected, quietly (the EGL plugin and the GUI print from C as they close)."""
    if p.isConnected(client):
        with quiet_fds():
            p.disconnect(client)


def egl_plugin_in(client: int) -> int | None:
    """The id of the EGL plugin that :meth:`Renderer.open` loaded into ``client``, or None."""
    for i in range(p.getNumBodies(physicsClientId=client)):
        body = p.getBodyUniqueId(i, physicsClientId=client)
        uid = p.getUserDataId(body, EGL_MARKER_KEY, physicsClientId=client)
        if uid >= 0:
            value = p.getUserData(uid, physicsClientId=client)
            return int(value.decode() if isinstance(value, bytes) else value)
    return None


def resolve_renderer(choice: str) -> str:
    """The renderer to use for ``choice`` (``egl``, ``tiny`` or ``auto``): ``"egl"`` or ``"tiny"``.

    Raises:
        RendererError: an unknown choice, or ``egl`` asked for where it does not work.
    """
    if choice not in RENDERER_CHOICES:
        raise RendererError(f"renderer {choice!r} is not one of {', '.join(RENDERER_CHOICES)}")
    if choice == "tiny":
        return "tiny"
    ok, reason = egl_available()
    if ok:
        return "egl"
    if choice == "egl":
        raise RendererError(f"renderer egl: {reason}; use --renderer tiny or auto")
    log.info("EGL renderer unavailable (%s); using TinyRenderer", reason)
    return "tiny"


def view_matrix(client: int, camera: CameraView) -> tuple[float, ...]:
    """PyBullet's 16-float (column-major) view matrix of ``camera``."""
    return tuple(p.computeViewMatrix(camera.eye_xyz, camera.target_xyz, camera.up_xyz, physicsClientId=client))


def projection_matrix(client: int, camera: CameraView, aspect: float) -> tuple[float, ...]:
    """PyBullet's 16-float (column-major) perspective projection of ``camera`` at ``aspect`` = width / height."""
    return tuple(p.computeProjectionMatrixFOV(camera.fov_deg, aspect, camera.near_m, camera.far_m,
                                              physicsClientId=client))


def render(client: int, camera: CameraView, width: int, height: int, hardware: bool = False,
           shadows: bool = False) -> np.ndarray:
    """Render ``client`` through ``camera``.

    Args:
        client: PyBullet client id (with the EGL plugin loaded when ``hardware``).
        camera: the view.
        width, height: image size [px].
        hardware: ask for the plugin renderer (EGL) rather than TinyRenderer.
        shadows: cast shadows from the light (costs about 70% more time on TinyRenderer).

    Returns:
        (height, width, 3) uint8 RGB image.
    """
    _, _, rgba, _, _ = p.getCameraImage(
        width, height, view_matrix(client, camera), projection_matrix(client, camera, width / height),
        shadow=int(shadows), lightDirection=(0.4, -0.6, 1.0),
        renderer=p.ER_BULLET_HARDWARE_OPENGL if hardware else p.ER_TINY_RENDERER,
        flags=p.ER_NO_SEGMENTATION_MASK, physicsClientId=client)
    img = np.asarray(rgba, dtype=np.uint8).reshape(height, width, 4)
    return np.ascontiguousarray(img[..., :3])


@dataclass
class Renderer:
    """A resolved renderer attached to one client.

    Attributes:
        client: the PyBullet client it renders.
        name: ``"egl"`` or ``"tiny"``.
        plugin_id: the loaded EGL plugin's id (None for TinyRenderer).
        shadows: whether frames cast shadows.
    """

    client: int
    name: str
    plugin_id: int | None = None
    shadows: bool = False

    @classmethod
    def open(cls, client: int, choice: str = "auto", shadows: bool = False) -> Renderer:
        """Resolve ``choice`` and attach the renderer to ``client`` (loads the EGL plugin there).

        For EGL, call this before any body is created in ``client`` (see the module notes); a client that
        already has the plugin gets it again whatever ``choice`` says.

        Raises:
            RendererError: the choice is unknown, or EGL was asked for and does not work.
        """
        existing = egl_plugin_in(client)
        if existing is not None:
            if choice == "tiny":
                log.warning("client %d has the EGL plugin loaded; its frames come from EGL", client)
            return cls(client=client, name="egl", plugin_id=existing, shadows=shadows)
        name = resolve_renderer(choice)
        plugin_id = None
        if name == "egl" and p.getNumBodies(physicsClientId=client) > 0:
            reason = ("bodies created before the EGL plugin is loaded are invisible to it; open the renderer "
                      "right after connecting, before loading the building")
            if choice == "egl":
                raise RendererError(f"renderer egl: {reason}")
            log.info("%s; using TinyRenderer", reason)
            name = "tiny"
        if name == "egl":
            path = egl_plugin_path()
            assert path is not None
            with quiet_fds():
                plugin_id = p.loadPlugin(path, "_eglRendererPlugin", physicsClientId=client)
            if plugin_id < 0:
                if choice == "egl":
                    raise RendererError("renderer egl: pybullet could not load the eglRenderer plugin")
                log.info("EGL plugin did not load into client %d; using TinyRenderer", client)
                name, plugin_id = "tiny", None
            else:
                marker = p.createMultiBody(0, -1, -1, basePosition=EGL_MARKER_XYZ, physicsClientId=client)
                p.addUserData(marker, EGL_MARKER_KEY, str(plugin_id), physicsClientId=client)
        log.debug("renderer %s for client %d", name, client)
        return cls(client=client, name=name, plugin_id=plugin_id, shadows=shadows)

    def render(self, camera: CameraView, width: int, height: int) -> np.ndarray:
        """(height, width, 3) uint8 RGB image of the client through ``camera``."""
        if self.name == "egl":
            with quiet_fds():
                return render(self.client, camera, width, height, hardware=True, shadows=self.shadows)
        return render(self.client, camera, width, height, hardware=False, shadows=self.shadows)

    def close(self) -> None:
        """Detach from the client. The EGL plugin stays loaded there (see the module notes)."""
        self.plugin_id = None
