"""Offscreen video of a run: render the client each frame, draw the heads-up line, stream to H.264.

Use::

    recorder = VideoRecorder(client, VideoConfig(), "run.mp4")
    recorder.check()                      # RendererError now, before any planning, if this cannot work
    try:
        for each rendered frame:          # after posing the robot
            recorder.frame(OverlayState(...))
    finally:
        recorder.close()                  # always leaves a playable mp4 of the frames so far

Frames go straight to imageio-ffmpeg's bundled ffmpeg through ``imageio.get_writer(...).append_data``; no list
of frames is kept, so memory stays flat however long the run.
"""

from __future__ import annotations

import logging
import os
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pybullet as p
from PIL import Image

from bipedsim import limits
from bipedsim.atomic import default_file_mode as _default_file_mode
from bipedsim.errors import OptionsError, RendererError
from bipedsim.render.camera import (
    CAMERA_MODES,
    CameraRig,
    CameraView,
    FollowCameraConfig,
    overhead_view,
    ray_clearance,
)
from bipedsim.render.cards import CardStyle, draw_card
from bipedsim.render.hud import LEGEND, HudStyle, draw_hud, draw_legend
from bipedsim.render.overlays import PARK_XYZ, Overlays, OverlayState, OverlayStyle
from bipedsim.render.renderer import RENDERER_CHOICES, Renderer

log = logging.getLogger(__name__)

BoundsXY = tuple[tuple[float, float], tuple[float, float]]
X264_PRESETS = ("ultrafast", "superfast", "veryfast", "faster", "fast", "medium", "slow", "slower", "veryslow")


@dataclass(frozen=True)
class VideoConfig:
    """Settings of a video.

    Attributes:
        width, height: frame size [px]; multiples of 16 (H.264 macro blocks).
        fps: frames per second of the video.
        camera: ``follow`` (trailing the robot), ``overhead`` (the whole building, or a zoomed region
            around the robot with ``overhead_zoom_m``) or ``both`` (follow with an overhead inset).
        renderer: ``egl``, ``tiny`` or ``auto``.
        frames_per_step: frames rendered per footstep (swing arc and pelvis motion); the default 4 shows
            the foot rising, at its apex and coming down.
        codec: ffmpeg video codec.
        quality: imageio's 0..10 quality scale (10 = best, largest).
        shadows: cast shadows (about 1.7x the render time on TinyRenderer).
        overhead_zoom_m: half size of the square region shown by the overhead view around the robot
            (None: the whole building).
        follow: the trailing camera's settings.
        render_scale: render at this fraction of the frame size and scale up (bilinear); 0.5 (the default,
            which keeps a ``blocked_hallway`` video run within 3x the run's wall time on 2 cores) renders a
            quarter of the pixels, about 2x faster with EGL and 3-4x with TinyRenderer, at a softer picture;
            1 for full sharpness.
        preset: the x264 speed preset (``ultrafast`` .. ``veryslow``); the default ``ultrafast`` takes about
            5 ms of CPU per 1280x720 frame against 12 ms for ``veryfast``, for a file about 3x larger (about
            2 Mbit/s); only used with ``libx264``.
        title_s: how long the title card (world, options) is shown before the run [s]; 0: none.
        end_s: how long the end card (outcome, steps, path length) is shown after the run [s]; 0: none.
    """

    width: int = 1280
    height: int = 720
    fps: int = 30
    camera: str = "follow"
    renderer: str = "auto"
    frames_per_step: int = 4
    codec: str = "libx264"
    quality: float = 7.0
    shadows: bool = False
    overhead_zoom_m: float | None = None
    follow: FollowCameraConfig = FollowCameraConfig()
    render_scale: float = 0.5
    preset: str = "ultrafast"
    title_s: float = 2.0
    end_s: float = 2.0

    @property
    def title_frames(self) -> int:
        """Frames of the title card."""
        return round(self.title_s * self.fps)

    @property
    def end_frames(self) -> int:
        """Frames of the end card."""
        return round(self.end_s * self.fps)

    def __post_init__(self) -> None:
        for name in ("width", "height"):
            v = getattr(self, name)
            if not isinstance(v, int) or v < 16 or v % 16:
                raise OptionsError(f"video {name} {v!r} must be a positive multiple of 16 (e.g. 1280x720)")
            too_big = limits.FRAME_SIDE_PX.exceeded(v)
            if too_big is not None:
                raise OptionsError(f"video {name}: {too_big}")
        if not isinstance(self.fps, int) or not 1 <= self.fps <= 240:
            raise OptionsError(f"video fps {self.fps!r} must be an integer in 1..240")
        if self.camera not in CAMERA_MODES:
            raise OptionsError(f"camera {self.camera!r} is not one of {', '.join(CAMERA_MODES)}")
        if self.renderer not in RENDERER_CHOICES:
            raise OptionsError(f"renderer {self.renderer!r} is not one of {', '.join(RENDERER_CHOICES)}")
        if not isinstance(self.frames_per_step, int) or self.frames_per_step < 1:
            raise OptionsError(f"frames per step {self.frames_per_step!r} must be an integer >= 1")
        if not 0 <= self.quality <= 10:
            raise OptionsError(f"video quality {self.quality} is out of 0..10")
        if self.overhead_zoom_m is not None and self.overhead_zoom_m <= 0:
            raise OptionsError("overhead zoom must be positive")
        if not 0.1 <= self.render_scale <= 1.0:
            raise OptionsError(f"render scale {self.render_scale} is out of [0.1, 1]")
        if not self.codec:
            raise OptionsError("video codec must not be empty")
        if self.preset not in X264_PRESETS:
            raise OptionsError(f"x264 preset {self.preset!r} is not one of {', '.join(X264_PRESETS)}")
        if not (0 <= self.title_s <= 60 and 0 <= self.end_s <= 60):
            raise OptionsError(f"title/end card durations {self.title_s}/{self.end_s} s are out of 0..60 s")


def client_bounds_xy(client: int) -> BoundsXY:
    """Extent in x, y of every body in ``client`` (overlay bodies parked under the floor excluded)."""
    lo = np.full(2, np.inf)
    hi = np.full(2, -np.inf)
    for i in range(p.getNumBodies(physicsClientId=client)):
        body = p.getBodyUniqueId(i, physicsClientId=client)
        amin, amax = p.getAABB(body, -1, physicsClientId=client)
        if amax[2] < PARK_XYZ[2] + 10 or amin[2] > amax[2]:
            continue
        lo = np.minimum(lo, amin[:2])
        hi = np.maximum(hi, amax[:2])
    if not np.all(np.isfinite(lo)) or np.any(hi - lo <= 0):
        return (-5.0, -5.0), (5.0, 5.0)
    return (float(lo[0]), float(lo[1])), (float(hi[0]), float(hi[1]))


def write_video_info(video_path: str | Path, config: VideoConfig, frames: int, renderer: str,
                     render_s: float, encode_s: float) -> Path:
    """Write ``<video>.json`` beside a video (atomically): its settings and frame layout, for tools that pick
    frames by cycle (frame of cycle ``i`` (0-based), pose ``k``: ``title_frames + i * frames_per_step + k``).

    Returns:
        The JSON file's path.
    """
    from dataclasses import asdict

    from bipedsim.atomic import write_json_atomic

    info = {"video": Path(video_path).name, "frames": frames, "renderer": renderer,
            "title_frames": config.title_frames, "end_frames": config.end_frames,
            "render_s": round(render_s, 3), "encode_s": round(encode_s, 3), "config": asdict(config)}
    target = Path(video_path).with_suffix(".json")
    write_json_atomic(target, info)
    return target


def check_encoder(codec: str, width: int = 16, height: int = 16) -> None:
    """Encode two black frames of the requested size with ``codec`` through imageio-ffmpeg's bundled ffmpeg.

    Probing at the size the video will have catches sizes the encoder refuses (x264 refuses a side over
    16384 px, say) before any planning, instead of mid-run.

    Raises:
        RendererError: ffmpeg is missing or cannot encode frames of this size with ``codec``.
    """
    try:
        import imageio_ffmpeg

        imageio_ffmpeg.get_ffmpeg_exe()
    except (ImportError, RuntimeError) as exc:
        raise RendererError(f"video encoder: ffmpeg not found ({exc}); pip install imageio-ffmpeg") from exc
    with tempfile.TemporaryDirectory(prefix="bipedsim-enc-") as tmp:
        target = Path(tmp) / "probe.mp4"
        try:
            gen = imageio_ffmpeg.write_frames(str(target), (width, height), fps=1, codec=codec,
                                              macro_block_size=16, ffmpeg_log_level="error")
            gen.send(None)
            black = np.zeros((height, width, 3), np.uint8).tobytes()
            for _ in range(2):
                gen.send(black)
            gen.close()
        except (OSError, RuntimeError, BrokenPipeError) as exc:
            raise RendererError(f"video encoder: ffmpeg cannot encode {width}x{height} frames with codec {codec!r}: "
                                f"{_last_line(exc)}") from exc
        if not target.is_file() or target.stat().st_size == 0:
            raise RendererError(f"video encoder: ffmpeg wrote nothing for {width}x{height} frames with codec "
                                f"{codec!r}")


def _last_line(exc: BaseException) -> str:
    """The last non-empty line of an exception's message (ffmpeg's own complaint), or its type."""
    lines = [ln.strip() for ln in str(exc).splitlines() if ln.strip()]
    return lines[-1][:300] if lines else type(exc).__name__


class VideoRecorder:
    """Renders frames of a PyBullet client with overlays and streams them to an mp4 file.

    Args:
        client: the PyBullet client holding the building and the robot.
        config: video settings.
        path: the mp4 file to write (its folder is created).
        bounds_xy: the building's extent for the overhead view (default: every body's extent now).
        overlay_style: sizes and colours of the overlays.
        hud_style: look of the heads-up line.
        card_style: look of the title and end cards.
        renderer: a renderer opened on ``client`` before the building was loaded (needed for EGL, which does
            not see bodies created before it); None: :meth:`check` opens one (EGL then only when the client
            already has the plugin, else TinyRenderer in ``auto``).
        legend: the legend's (label, RGB in 0..1) entries (the world's terrain features:
            :func:`bipedsim.render.terrain_features.video_legend`).

    Attributes:
        frames_written: frames appended to the video so far.
        render_time_s: total time spent rendering and drawing [s].
        encode_time_s: total time spent handing frames to the encoder [s].
        renderer: the resolved renderer once :meth:`check` ran (None before).
        partial_path: the temporary file being written (renamed to ``path`` by :meth:`close`).
        error: what went wrong with the encoder, or None.
        complete: whether :meth:`close` moved a finished video to ``path``.
    """

    def __init__(self, client: int, config: VideoConfig, path: str | Path, bounds_xy: BoundsXY | None = None,
                 overlay_style: OverlayStyle | None = None, hud_style: HudStyle | None = None,
                 renderer: Renderer | None = None, card_style: CardStyle | None = None,
                 legend: tuple[tuple[str, tuple[float, float, float]], ...] = LEGEND) -> None:
        self.client = client
        self.legend = legend
        self.config = config
        self.path = Path(path)
        self.bounds_xy = bounds_xy if bounds_xy is not None else client_bounds_xy(client)
        self.overlay_style = overlay_style
        self.hud_style = hud_style
        self.card_style = card_style
        self.rig = CameraRig(config.camera, config.width, config.height, self.bounds_xy, follow=config.follow,
                             overhead_zoom_m=config.overhead_zoom_m, clearance=ray_clearance(client))
        self.frames_written = 0
        self.render_time_s = 0.0
        self.encode_time_s = 0.0
        self.renderer: Renderer | None = renderer
        self.overlays: Overlays | None = None
        self._writer: Any = None
        self._last_state = OverlayState()
        self._closed = False
        self.partial_path: Path | None = None
        self.error: str | None = None
        self.complete = False

    def check(self) -> None:
        """Verify that the encoder and the renderer work and open the output; call before planning starts.

        Raises:
            RendererError: the encoder or the renderer (as configured) is missing or failing, or the output
                file cannot be opened.
        """
        if self._writer is not None:
            return
        if self._closed:
            raise RendererError(f"video {self.path}: the recorder is closed")
        check_encoder(self.config.codec, self.config.width, self.config.height)
        renderer = self.renderer or Renderer.open(self.client, self.config.renderer, shadows=self.config.shadows)
        try:
            img = renderer.render(self.rig.viewports((0.0, 0.0), 0.0, 0.0)[0].view, 32, 32)
        except p.error as exc:
            renderer.close()
            raise RendererError(f"renderer {renderer.name}: rendering failed ({exc})") from exc
        if img.shape != (32, 32, 3):
            renderer.close()
            raise RendererError(f"renderer {renderer.name}: unexpected image shape {img.shape}")
        self.rig.follow.reset()
        self.renderer = renderer
        self.overlays = Overlays(self.client, self.overlay_style)
        try:
            import imageio

            self.path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(prefix=f".{self.path.stem}.", suffix=self.path.suffix, dir=self.path.parent)
            os.close(fd)
            self.partial_path = Path(tmp)
            self._writer = imageio.get_writer(
                str(self.partial_path), format="FFMPEG", mode="I", fps=self.config.fps, codec=self.config.codec,
                quality=self.config.quality, macro_block_size=16, pixelformat="yuv420p",
                ffmpeg_log_level="error",
                output_params=["-preset", self.config.preset] if self.config.codec == "libx264" else None)
        except (OSError, ValueError, RuntimeError) as exc:
            renderer.close()
            self.renderer = None
            self._remove_partial()
            raise RendererError(f"video {self.path}: cannot open for writing ({_last_line(exc)})") from exc
        log.info("video %s: %dx%d at %d fps, camera %s, renderer %s", self.path, self.config.width,
                 self.config.height, self.config.fps, self.config.camera, renderer.name)

    def compose(self, state: OverlayState) -> np.ndarray:
        """Pose the overlays for ``state`` and render one frame without writing it.

        Returns:
            (height, width, 3) uint8 RGB frame, heads-up line included.
        """
        if self._writer is None or self.overlays is None:
            self.check()
        assert self.renderer is not None and self.overlays is not None
        t0 = time.perf_counter()
        self.overlays.apply(state)
        c = self.config
        frame = np.zeros((c.height, c.width, 3), np.uint8)
        for vp in self.rig.viewports(state.robot_xy, state.robot_yaw_rad, 1.0 / c.fps, state.robot_z_m):
            img = self._render(vp.view, vp.width_px, vp.height_px)
            y, x = vp.y_px, vp.x_px
            if (x, y, vp.width_px, vp.height_px) != (0, 0, c.width, c.height):
                b = 2
                frame[max(0, y - b):y + vp.height_px + b, max(0, x - b):x + vp.width_px + b] = 255
            frame[y:y + vp.height_px, x:x + vp.width_px] = img
        frame = draw_hud(draw_legend(frame, self.legend), state.hud_text, self.hud_style)
        self.render_time_s += time.perf_counter() - t0
        return frame

    def _render(self, view: CameraView, width: int, height: int) -> np.ndarray:
        assert self.renderer is not None
        scale = self.config.render_scale
        if scale >= 1.0:
            return self.renderer.render(view, width, height)
        small = self.renderer.render(view, max(8, round(width * scale)), max(8, round(height * scale)))
        return np.asarray(Image.fromarray(small).resize((width, height), Image.Resampling.BILINEAR))

    def card(self, state: OverlayState, lines: list[str], seconds: float) -> np.ndarray:
        """Append a still card: the whole building from above showing ``state``, dimmed, with ``lines`` on it.

        The still is rendered once and repeated for ``round(seconds * fps)`` frames (none for 0); the follow
        camera's smoothing is left as it was.

        Returns:
            (height, width, 3) uint8 RGB card.
        """
        if self._writer is None or self.overlays is None:
            self.check()
        assert self.renderer is not None and self.overlays is not None
        if self._closed:
            raise RendererError(f"video {self.path}: the recorder is closed")
        t0 = time.perf_counter()
        self.overlays.apply(state)
        c = self.config
        still = self._render(overhead_view(self.bounds_xy, c.width / c.height), c.width, c.height)
        img = draw_card(still, lines, self.card_style)
        self.render_time_s += time.perf_counter() - t0
        t0 = time.perf_counter()
        for _ in range(round(seconds * c.fps)):
            self._append(img)
        self.encode_time_s += time.perf_counter() - t0
        return img

    def frame(self, state: OverlayState) -> np.ndarray:
        """Render one frame showing ``state`` (the robot already posed) and append it to the video.

        Returns:
            (height, width, 3) uint8 RGB frame as written (e.g. to save a still).
        """
        if self._closed:
            raise RendererError(f"video {self.path}: the recorder is closed")
        img = self.compose(state)
        t0 = time.perf_counter()
        self._append(img)
        self.encode_time_s += time.perf_counter() - t0
        self._last_state = state
        return img

    def _append(self, img: np.ndarray) -> None:
        """Hand one frame to the encoder; an encoder that died is a :class:`RendererError` (the video is then
        not kept)."""
        if self.error is not None:
            raise RendererError(self.error)
        try:
            self._writer.append_data(img)
        except (OSError, RuntimeError, ValueError) as exc:
            self.error = (f"video {self.path}: the encoder failed after {self.frames_written} frames "
                          f"({_last_line(exc)})")
            raise RendererError(self.error) from None
        self.frames_written += 1

    def _remove_partial(self) -> None:
        if self.partial_path is not None:
            self.partial_path.unlink(missing_ok=True)
            self.partial_path = None

    def discard(self) -> None:
        """Close without keeping anything: an earlier video at ``path`` stays as it was."""
        self.error = self.error or f"video {self.path}: discarded"
        self.close()

    def close(self) -> None:
        """Finish the mp4 so that it plays (with one frame of the scene if none was written) and move it into
        place; idempotent.

        The video is written under a temporary name beside ``path`` and renamed to ``path`` only here, once
        the encoder has finished it: an earlier video at ``path`` is never replaced by a broken one. After an
        encoder failure (``error`` set) nothing is kept and ``complete`` stays False.
        """
        if self._closed:
            return
        try:
            if (self._writer is not None and self.error is None and self.frames_written == 0
                    and p.isConnected(self.client)):
                self.frame(self._last_state)
        except Exception:  # noqa: BLE001 - closing must still finish the file
            log.exception("video %s: could not render a frame while closing", self.path)
        finally:
            self._closed = True
            if self._writer is not None:
                try:
                    self._writer.close()
                except Exception as exc:  # noqa: BLE001
                    why = _last_line(exc)
                    self.error = self.error or f"video {self.path}: the encoder failed while closing ({why})"
                self._writer = None
            if self.renderer is not None:
                self.renderer.close()
            self._finish_file()
        log.info("video %s: %d frames", self.path, self.frames_written)

    def _finish_file(self) -> None:
        tmp = self.partial_path
        if tmp is None:
            return
        if self.error is not None or not tmp.is_file() or tmp.stat().st_size == 0:
            self.error = self.error or f"video {self.path}: the encoder wrote nothing"
            self._remove_partial()
            return
        os.chmod(tmp, _default_file_mode())
        os.replace(tmp, self.path)
        self.partial_path = None
        self.complete = True

    def __enter__(self) -> VideoRecorder:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
