"""``bipedsim render``: re-render the video of a finished run from its report, without planning again."""

from __future__ import annotations

import argparse
import logging
from pathlib import Path

from bipedsim.commands.common import add_video_arguments, parse_frame_size, positive_int, refuse_overwriting_inputs
from bipedsim.errors import RendererError

NAME = "render"
HELP = "Re-render the video of a finished run from its report.json (another camera or size; no replanning)."

log = logging.getLogger(__name__)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("run_dir", metavar="RUN_DIR", help="folder of a bipedsim run (holding report.json), or the file")
    p.add_argument("--out", default=None, metavar="FILE", help="video to write (default RUN_DIR/render.mp4)")
    add_video_arguments(p)
    p.add_argument("--frames-per-step", type=positive_int, default=4, help="video frames per footstep")


def main(args: argparse.Namespace) -> int:
    from bipedsim.pbclient import connect
    from bipedsim.render.progress import Progress
    from bipedsim.render.renderer import Renderer, disconnect
    from bipedsim.render.replay import RecordedRun, RunReplay
    from bipedsim.render.terrain_features import video_legend
    from bipedsim.render.video import VideoConfig, VideoRecorder, write_video_info

    width, height = parse_frame_size(args.size)
    config = VideoConfig(width=width, height=height, fps=args.fps, camera=args.camera, renderer=args.renderer,
                         frames_per_step=args.frames_per_step, render_scale=args.render_scale)
    run = RecordedRun.load(args.run_dir)
    out = Path(args.out) if args.out else run.path.parent / "render.mp4"
    refuse_overwriting_inputs(out, [run.path, *([Path(run.report.world_path)] if run.report.world_path else [])],
                              "--out")
    client = connect()
    recorder = None
    try:
        renderer = Renderer.open(client, config.renderer)  # before any body: EGL sees only later ones
        bounds = ((0.0, 0.0), (run.world.size_xy[0], run.world.size_xy[1]))
        recorder = VideoRecorder(client, config, out, bounds_xy=bounds, renderer=renderer,
                                 legend=video_legend(run.world))
        recorder.check()
        replay = RunReplay(run.world, run.report, client, str(run.path))
        with Progress(total=len(run.cycles), label=f"render {run.world.name}", unit="cycles") as progress:
            replay.play(run, recorder, on_cycle=lambda done, frames: progress.update(
                done=done, state=f"{frames} frames"))
    except KeyboardInterrupt:
        if recorder is not None:
            recorder.discard()  # an earlier video at OUT stays as it was
            log.warning("render stopped: %s was left as it was", out)
        raise
    finally:
        if recorder is not None:
            recorder.close()
        disconnect(client)
    assert recorder is not None
    if not recorder.complete:
        raise RendererError(recorder.error or f"video {out}: not written")
    write_video_info(out, config, recorder.frames_written, renderer.name, recorder.render_time_s,
                     recorder.encode_time_s)
    print(f"{run.world.name}: {len(run.cycles)} cycles, {recorder.frames_written} frames "
          f"({recorder.frames_written / config.fps:.1f} s at {config.fps} fps), renderer {renderer.name}"
          f" -> {out}")
    return 0
