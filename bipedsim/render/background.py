"""Recording a run's video in a second process, so rendering overlaps planning instead of adding to it.

:class:`BackgroundVideo` is an executive observer like :class:`bipedsim.render.run_video.RunVideo`, but it
only sends each cycle's record (plus the routes and escalations that are new) to a render process. That
process re-enacts the run exactly as ``bipedsim render`` does (:class:`bipedsim.render.replay.RunReplay`: its
own scene, biped and overlays, the recorded swing lifts) and streams the frames to the encoder; the frames
equal those of the in-process recorder. PyBullet holds the GIL, so threads would not overlap: a process does.

The render process ignores Ctrl-C (the terminal sends it to both processes): the executive stops, writes its
report and the end card, and :meth:`BackgroundVideo.close` lets the process finish the frames it was sent,
so an interrupted run still leaves a playable video. A second Ctrl-C while it catches up terminates it; on
SIGTERM it stops after the current frame and still closes the mp4. Failures to start (encoder, renderer) are raised by
:meth:`BackgroundVideo.start` before any planning. A render process that fails or dies later (killed, its encoder
refusing a frame) is noticed at the next cycle: the run goes on without video, the partial file is removed and
:meth:`BackgroundVideo.outcome` says what happened (``report.json``'s ``video``).
"""

from __future__ import annotations

import dataclasses
import logging
import multiprocessing as mp
import os
import queue
import signal
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import Any

from bipedsim.errors import RendererError
from bipedsim.execution.report import CycleRecord, RunReport
from bipedsim.render.run_video import scan_rays
from bipedsim.render.video import BoundsXY, VideoConfig, write_video_info
from bipedsim.robot.biped import BipedPose
from bipedsim.world import World

log = logging.getLogger(__name__)

#: Seconds to wait for the render process to open its renderer and encoder.
START_TIMEOUT_S = 120.0
#: Seconds the render process waits for a message before checking that the run's process still lives.
POLL_S = 1.0
#: Seconds between looks at the render process's news while the run waits for it to finish.
WAIT_POLL_S = 0.2


def _exit_on_term(signum: int, frame: Any) -> None:
    raise SystemExit(0)


def _render_process(world: World, header: RunReport, config: VideoConfig, path: str, bounds_xy: BoundsXY,
                    inbox: Any, outbox: Any) -> None:
    """The render process: open renderer and recorder, report ready, then draw what the inbox says."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _exit_on_term)  # stop at once, but still finish the mp4 (``finally`` below)
    import bipedsim  # noqa: F401  (imports pybullet quietly)
    from bipedsim.pbclient import connect
    from bipedsim.render.renderer import Renderer, disconnect
    from bipedsim.render.replay import RunReplay
    from bipedsim.render.terrain_features import video_legend
    from bipedsim.render.video import VideoRecorder

    parent = os.getppid()
    client = connect()
    recorder = None
    try:
        try:
            renderer = Renderer.open(client, config.renderer)
            recorder = VideoRecorder(client, config, path, bounds_xy=bounds_xy, renderer=renderer,
                                     legend=video_legend(world))
            recorder.check()
        except RendererError as exc:
            outbox.put(("error", str(exc)))
            return
        replay = RunReplay(world, header, client, "the run")
        outbox.put(("ready", renderer.name, str(recorder.partial_path)))
        while True:
            try:
                msg = inbox.get(timeout=POLL_S)
            except queue.Empty:
                if os.getppid() != parent:  # the run's process is gone
                    break
                continue
            kind = msg[0]
            if kind == "close":
                break
            routes, waypoints, escalations = msg[1]
            replay.extend(routes, waypoints, escalations)
            if kind == "title":
                replay.title(recorder)
            elif kind == "cycle":
                replay.cycle(recorder, msg[2], msg[3])
            elif kind == "end":
                replay.end(recorder, msg[2])
            outbox.put(("progress", recorder.frames_written))
    except Exception as exc:  # noqa: BLE001 - reported to the run's process, which records it
        log.debug("render process failed:\n%s", traceback.format_exc())
        reason = str(exc) if isinstance(exc, RendererError) else f"{type(exc).__name__}: {exc}"
        if recorder is not None and recorder.error is None:
            recorder.error = reason  # nothing half made is kept
        outbox.put(("failed", reason))
    finally:
        if recorder is not None:
            recorder.close()
            outbox.put(("done", recorder.frames_written, recorder.render_time_s, recorder.encode_time_s,
                        recorder.error if not recorder.complete else None))
        disconnect(client)


def _how_it_ended(exitcode: int | None) -> str:
    if exitcode is None:
        return "still running"
    if exitcode < 0:
        try:
            return f"killed by {signal.Signals(-exitcode).name}"
        except ValueError:
            return f"killed by signal {-exitcode}"
    return f"exit status {exitcode}"


class BackgroundVideo:
    """Executive observer handing each cycle to a render process that writes the video.

    Args:
        world: the world of the run.
        config: the video settings.
        path: the mp4 to write.
        bounds_xy: the building's extent for the overhead view.

    Attributes:
        renderer_name: ``"egl"`` or ``"tiny"`` once started.
        frames_sent: frames asked of the render process so far.
        frames_written, render_time_s, encode_time_s: the render process's totals, once closed.
        error: why the video failed (the render process died or its encoder failed), None while it works.
    """

    def __init__(self, world: World, config: VideoConfig, path: str | Path, bounds_xy: BoundsXY) -> None:
        self.world = world
        self.config = config
        self.path = Path(path)
        self.bounds_xy = bounds_xy
        self.renderer_name = ""
        self.frames_written = 0
        self.render_time_s = 0.0
        self.encode_time_s = 0.0
        ctx = mp.get_context("spawn")  # a fresh interpreter: no PyBullet state shared with this one
        self._ctx = ctx
        self._inbox: Any = ctx.Queue()
        self._outbox: Any = ctx.Queue()
        self._proc: Any = None
        self._sent = (0, 0)  # routes and escalations sent so far
        self.frames_sent = 0
        self.error: str | None = None
        self._finished = False
        self._partial: Path | None = None

    def start(self, ex: Any) -> None:
        """Start the render process for the executive ``ex`` and wait until it can render and encode.

        Raises:
            RendererError: the encoder or the renderer is missing or failing (before any planning).
        """
        r = ex.report
        header = RunReport(world=r.world, seed=r.seed, graph=r.graph, options=r.options,
                           start_footholds=r.start_footholds, goal_xy=r.goal_xy)
        self._proc = self._ctx.Process(
            target=_render_process, name="bipedsim-video",
            args=(self.world, header, self.config, str(self.path), self.bounds_xy, self._inbox, self._outbox),
            daemon=True)
        self._proc.start()
        try:
            msg = self._outbox.get(timeout=START_TIMEOUT_S)
        except queue.Empty:
            self._stop()
            raise RendererError(f"video {self.path}: the render process did not start") from None
        if msg[0] != "ready":
            self._stop()
            raise RendererError(msg[1].splitlines()[0] if msg[0] == "failed" else msg[1])
        self.renderer_name = msg[1]
        self._partial = Path(msg[2])

    def _news(self, ex: Any) -> tuple[list[Any], list[Any], list[Any]]:
        r = ex.report
        n_routes, n_esc = self._sent
        news = (r.routes[n_routes:], r.route_waypoints_xy[n_routes:], r.escalations[n_esc:])
        self._sent = (len(r.routes), len(r.escalations))
        return news

    def _send(self, *msg: Any) -> None:
        if self.error is not None:
            return  # the render process is gone: the run goes on without video
        self._drain()
        if self.error is None:
            self._inbox.put(msg)

    def _drain(self) -> None:
        """Read the render process's news; a failure or a dead process sets ``error`` and warns once."""
        if self._proc is None:
            raise RendererError(f"video {self.path}: the render process was not started")
        while True:
            try:
                msg = self._outbox.get_nowait()
            except queue.Empty:
                break
            self._handle(msg)
        if self.error is None and not self._proc.is_alive():
            self._failed(f"the render process died ({_how_it_ended(self._proc.exitcode)}) after "
                         f"{self.frames_written} of {self.frames_sent} frames")

    def _handle(self, msg: tuple[Any, ...]) -> None:
        """One message of the render process: its frame count, a failure, or its totals once closed."""
        if msg[0] == "progress":
            self.frames_written = msg[1]
        elif msg[0] == "failed":
            self._failed(msg[1])
        elif msg[0] == "done":
            self._done(msg)

    def _failed(self, reason: str) -> None:
        if self.error is None:
            self.error = reason if reason.startswith("video ") else f"video {self.path}: {reason}"
            log.warning("%s; the run goes on without video", self.error)

    def _done(self, msg: tuple[Any, ...]) -> None:
        _, self.frames_written, self.render_time_s, self.encode_time_s, error = msg
        self._finished = True
        if error is not None:
            self._failed(error)

    def title(self, ex: Any) -> None:
        """The title card (plans the first route if needed)."""
        if ex.route is None:
            ex.start()
        self._send("title", self._news(ex))
        self.frames_sent += self.config.title_frames

    def __call__(self, ex: Any, record: CycleRecord, poses: list[BipedPose]) -> None:
        self._send("cycle", self._news(ex), record, scan_rays(ex.stages.perception.last_scan))
        self.frames_sent += self.config.frames_per_step

    def end(self, ex: Any, report: RunReport) -> None:
        """The end card of the finished ``report``."""
        self._send("end", self._news(ex), dataclasses.replace(report, cycles=[]))
        self.frames_sent += self.config.end_frames

    @property
    def frames_done(self) -> int:
        """Frames the render process has reported written so far."""
        return self.frames_written

    def close(self, on_wait: Callable[[int, int], None] | None = None) -> None:
        """Let the render process finish every frame it was sent and close the video; idempotent.

        A render process that failed or died leaves no video at ``path`` (``error`` says why; its partial file
        is removed); :meth:`outcome` sums it up for the report.

        Args:
            on_wait: called about five times a second while waiting, with (frames written, frames sent),
                e.g. for a progress bar.
        """
        if self._proc is None:
            return
        proc, self._proc = self._proc, None
        try:
            if proc.is_alive():
                self._inbox.put(("close",))
            while not self._finished:
                if on_wait is not None:
                    on_wait(self.frames_done, self.frames_sent)
                try:
                    msg = self._outbox.get(timeout=WAIT_POLL_S)
                except queue.Empty:
                    if not proc.is_alive():
                        break
                    continue
                self._handle(msg)
        except KeyboardInterrupt:  # a second Ctrl-C: stop now; the process closes the mp4 where it is
            log.warning("video %s: stopped before the render process finished", self.path)
            proc.terminate()
        proc.join(timeout=30)
        if not self._finished and self.error is None:
            self._failed(f"the render process died ({_how_it_ended(proc.exitcode)}) after {self.frames_written} "
                         f"of {self.frames_sent} frames")
        if not self._finished and self._partial is not None:
            self._partial.unlink(missing_ok=True)  # a killed process cannot remove its own temporary file
        if self._finished and self.error is None:
            write_video_info(self.path, self.config, self.frames_written, self.renderer_name, self.render_time_s,
                             self.encode_time_s)
        log.info("video %s: %d frames, render %.1f s, encode %.1f s (render process)", self.path,
                 self.frames_written, self.render_time_s, self.encode_time_s)

    def outcome(self, interrupted: bool = False) -> dict[str, Any]:
        """The video's entry in ``report.json``: ``{status, frames, expected_frames, error}``.

        ``status`` is ``ok`` (every frame sent was written), ``interrupted`` (a playable video of fewer frames,
        the run or the render process having been stopped by a signal) or ``failed`` (no video).
        """
        if self.error is not None:
            status = "failed"
        elif self.frames_written < self.frames_sent:
            status = "interrupted" if interrupted else "failed"
        else:
            status = "ok"
        error = self.error
        if status != "ok" and error is None:
            error = f"video {self.path}: {self.frames_written} of {self.frames_sent} frames written"
        return {"status": status, "frames": self.frames_written, "expected_frames": self.frames_sent,
                "error": error}

    def _stop(self) -> None:
        if self._proc is not None:
            self._proc.terminate()
            self._proc.join(timeout=10)
            self._proc = None
