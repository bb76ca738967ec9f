"""``bipedsim run``: the three-tier planner walks the biped through a world, one footstep per step cycle."""

from __future__ import annotations

import argparse
import dataclasses
import json
import logging
import math
import time
from typing import Any

from bipedsim import interrupt
from bipedsim.commands.common import add_video_arguments, out_dir, parse_frame_size, positive_float
from bipedsim.errors import OptionsError, SpecError
from bipedsim.process_clock import PROCESS_START_S

NAME = "run"
HELP = ("Walk the biped through a world with the three-tier planner; writes report.json, footholds.csv, "
        "sensed.npz and topdown.png.")
#: Ctrl-C and SIGTERM set a flag that the step loop checks: the run ends after its cycle, with every output.
INTERRUPT = "flag"

#: Exit status of a run whose video failed (the render process or the encoder died); see ``report.json``.
EXIT_VIDEO_FAILED = 3

log = logging.getLogger(__name__)


def add_run_options(p: argparse.ArgumentParser) -> None:
    """Options shared by ``run`` and ``bench``: the settings of one run."""
    p.add_argument("--seed", type=int, default=None, help="seed for sensor noise and every random choice")
    p.add_argument("--robot", default=None, metavar="NAME|FILE",
                   help="robot description YAML or bundled name (biped, g1; default biped)")
    p.add_argument("--config", default=None, metavar="FILE", help="YAML file of run options (see README)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override one option, e.g. --set sensor.range_m=2 (repeatable; VALUE is YAML)")
    p.add_argument("--subgoal", choices=("vertex", "carrot"), default=None, help="subgoal method")
    p.add_argument("--heuristic", choices=("costtogo", "euclidean"), default=None, help="footstep heuristic")
    p.add_argument("--linking", choices=("geodesic", "los", "nearest"), default=None,
                   help="start/goal linking into the route graph")
    p.add_argument("--budget", type=positive_float, default=None, metavar="SECONDS",
                   help="wall-clock footstep planning budget per cycle (default 1.0)")
    p.add_argument("--budget-expansions", type=int, default=None, metavar="N",
                   help="deterministic mode: an expansion budget per cycle replaces the time budget")
    p.add_argument("--max-steps", type=int, default=None, metavar="N",
                   help="step cap (default: scaled to the first route's length)")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("world", nargs="?", default="office", help="world YAML file or bundled world name")
    p.add_argument("--out", default=None, help="output folder (default runs/<world>-<timestamp>)")
    add_run_options(p)
    p.add_argument("--video", action="store_true", help="also write run.mp4 (offscreen rendering)")
    add_video_arguments(p)
    p.add_argument("--frames-per-step", type=int, default=None,
                   help="frames per footstep (default: 4 in the video, 12 in the live window)")
    p.add_argument("--gui", action="store_true",
                   help="show the run live in PyBullet's window (needs a display; space pauses, q quits)")
    p.add_argument("--speed", type=positive_float, default=1.0, metavar="X",
                   help="live window: play X times faster than real time")
    p.add_argument("--rerun", default=None, metavar="FILE.rrd",
                   help="also log the run on a timeline for the Rerun viewer (needs pip install 'bipedsim[rerun]')")
    p.add_argument("--json", action="store_true", help="print the report summary as JSON on stdout")


def options_from_args(args: argparse.Namespace) -> Any:
    from bipedsim.execution.options import RunOptions, load_options
    from bipedsim.specio import parse_value

    options = load_options(args.config) if args.config else RunOptions()
    overrides: dict[str, Any] = {}
    for item in args.set:
        if "=" not in item:
            raise OptionsError(f"--set {item!r}: expected KEY=VALUE")
        key, value = item.split("=", 1)
        try:
            overrides[key.strip()] = parse_value(value, "--set", SpecError)
        except SpecError as exc:
            raise OptionsError(f"--set {key.strip()}: VALUE {exc.reason}") from None
    flags = {"seed": args.seed, "robot": args.robot, "subgoal.method": args.subgoal,
             "footsteps.heuristic": args.heuristic,
             "route.linking": args.linking, "footsteps.budget_s": args.budget,
             "footsteps.budget_expansions": args.budget_expansions, "max_steps": args.max_steps}
    overrides.update({k: v for k, v in flags.items() if v is not None})
    return options.with_overrides(overrides) if overrides else options


def summary(report: Any) -> dict[str, Any]:
    keys = ("world", "seed", "reached_goal", "failure", "steps", "path_length_m", "replans", "blocked_edges",
            "expansions", "timing_ms", "sim_time_s", "wall_time_s")
    d = report.to_dict()
    return {k: d[k] for k in keys}


def run_state(ex: Any, state: str) -> str:
    """The progress bar's state: the cycle's state and the distance left along the route (or straight) [m]."""
    route = ex.route
    left_m = route.cost_to_go_m(ex.midpoint_xy) if route is not None else math.dist(ex.midpoint_xy, ex.goal_xy)
    return f"step {ex.step}, {left_m:.1f} m to goal, {state}"


def wall_time_line(total_s: float, run_s: float, video: Any, finish_video_s: float) -> str:
    """``"112.4 s wall in all: the run 61.7 s, finishing the video 48.0 s (rendering 98.2 s, 87%)"``.

    Args:
        total_s: the process's wall time from its start [s].
        run_s: the run's own wall time (planning and walking) [s].
        video: the background video (None without one); its render and encode times are of the render process,
            which works alongside the run.
        finish_video_s: time the process waited for the video after the run [s].
    """
    text = f"{total_s:.1f} s wall in all: the run {run_s:.1f} s"
    if video is not None:
        render_s = video.render_time_s + video.encode_time_s
        text += (f", finishing the video {finish_video_s:.1f} s after it (rendering and encoding {render_s:.1f} s "
                 f"in a second process, {100 * render_s / max(total_s, 1e-9):.0f}% of the wall time)")
    other_s = total_s - run_s - finish_video_s
    return text + f", start-up and output {other_s:.1f} s"


def main(args: argparse.Namespace) -> int:
    from bipedsim.execution.executive import Executive
    from bipedsim.execution.footholds_csv import write_footholds_csv
    from bipedsim.heap import return_freed_memory
    from bipedsim.render.progress import Progress
    from bipedsim.render.renderer import disconnect
    from bipedsim.render.topdown import save_topdown_png
    from bipedsim.world import load_world

    world = load_world(args.world)
    options = options_from_args(args)
    directory = out_dir(args.out, f"runs/{world.name}-{time.strftime('%Y%m%d-%H%M%S')}")
    video: Any = None
    live = None
    gui_client = None
    observers: list[Any] = []
    frames = 1
    if args.gui and args.video:
        raise OptionsError("--gui and --video cannot be combined: record the video later with bipedsim render")
    rerun_log = None
    if args.rerun is not None:
        from bipedsim.render.rerun_log import RerunLog

        rerun_log = RerunLog(args.rerun)  # OptionsError (exit 2) at once without rerun-sdk
        observers.append(rerun_log)
    if args.gui:
        from bipedsim.render.gui import LiveWindow, open_gui_client
        from bipedsim.robot.spec import load_robot

        gui_client = open_gui_client()  # fails at once without a display
        frames = args.frames_per_step or 12
        live = LiveWindow(gui_client, world, load_robot(options.robot), options.step_duration_s, frames, args.speed)
        observers.append(live)
    if args.video:
        from bipedsim.render.background import BackgroundVideo
        from bipedsim.render.video import VideoConfig

        width, height = parse_frame_size(args.size)
        config = VideoConfig(width=width, height=height, fps=args.fps, camera=args.camera,
                             renderer=args.renderer)
        if args.frames_per_step is not None:
            config = dataclasses.replace(config, frames_per_step=args.frames_per_step)
        config = dataclasses.replace(config, render_scale=args.render_scale)
        bounds = ((0.0, 0.0), (world.size_xy[0], world.size_xy[1]))
        video = BackgroundVideo(world, config, directory / "run.mp4", bounds)  # renders in a second process
    ex = Executive(world, options, frames_per_step=frames, observers=observers)
    progress = Progress(label=f"run {world.name}", unit="cycles")
    ex.observers.append(lambda ex_, record, _poses: progress.update(
        done=ex_.recorder.cycles_recorded, total=ex_.max_steps, state=run_state(ex_, record.state)))
    finish_video_s = 0.0
    try:
        if video is not None:
            video.start(ex)  # RendererError (exit 2) here, before any planning, if encoder or renderer fail
            ex.observers.append(video)
            video.title(ex)
        report = ex.run(stop=lambda: interrupt.stop_requested() or (live is not None and live.quit))
        if interrupt.stop_requested() and not report.reached_goal:
            report.failure = report.failure or "interrupted"
        elif live is not None and live.quit and not report.reached_goal:
            report.failure = report.failure or "quit"
        progress.close()
        if video is not None:
            video.end(ex, report)
            t0 = time.perf_counter()
            with Progress(label="video", unit="frames") as rendering:
                video.close(on_wait=lambda done, sent: rendering.update(done=done, total=sent, state="rendering"))
            finish_video_s = time.perf_counter() - t0
            report.video = video.outcome(interrupted=interrupt.stop_requested())
        report.write(directory / "report.json")
        write_footholds_csv(report, directory / "footholds.csv")
        ex.map.save_npz(directory / "sensed.npz")
        overview = ex.map.overview()
        if rerun_log is not None:
            rerun_log.close()
        ex.release()  # the picture needs only the report and the overview: free the walk's memory before it
        return_freed_memory()
        save_topdown_png(report, world, overview, directory / "topdown.png", ex.robot.foot_length_m,
                         ex.robot.foot_width_m)
    finally:
        progress.close()
        if rerun_log is not None:
            rerun_log.discard()  # after an error: no half recording (a no-op once closed)
        if video is not None:
            video.close()
        ex.close()
        if gui_client is not None:
            disconnect(gui_client)
    total_s = time.monotonic() - PROCESS_START_S
    if args.json:
        out = summary(report)
        out["process_wall_time_s"] = round(total_s, 2)
        if video is not None:
            out["video_finish_s"] = round(finish_video_s, 2)
            out["video_render_s"] = round(video.render_time_s + video.encode_time_s, 2)
        print(json.dumps(out, indent=1))
    else:
        outcome = "reached the goal" if report.reached_goal else f"did not reach the goal ({report.failure})"
        t = report.timing_ms
        print(f"{world.name}: {outcome} in {report.steps} steps, {report.path_length_m:.2f} m, "
              f"{report.replans} replans; footstep planning median {t['footstep']['median']:.1f} ms, "
              f"cycle median {t['cycle']['median']:.1f} ms; {report.sim_time_s:.0f} s simulated")
        print(wall_time_line(total_s, report.wall_time_s, video, finish_video_s))
        outputs = [directory / name for name in ("report.json", "footholds.csv", "sensed.npz", "topdown.png")]
        if report.video is not None and report.video["status"] != "failed":
            outputs.append(directory / "run.mp4")
        if rerun_log is not None:
            outputs.append(rerun_log.path)
        print("outputs: " + ", ".join(str(o) for o in outputs if o.exists()))
    if report.video is not None and report.video["status"] != "ok" and not interrupt.stop_requested():
        log.error("%s", report.video["error"])
        return EXIT_VIDEO_FAILED
    return report.exit_status
