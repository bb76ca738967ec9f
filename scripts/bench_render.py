"""Rendering throughput of the offscreen video machinery on the office world.

For each renderer that loads here (TinyRenderer always, EGL when its probe succeeds) and each frame size
(1280x720, 640x480, and 1280x720 rendered at half size) it times bare renders of the follow camera walking
down the office, and the whole
recorder pipeline (overlays, render, heads-up line, H.264 encode) at the same sizes. Prints medians of the
per-frame times and the frames per second they mean.

Usage: python scripts/bench_render.py [--frames N] [--world office]
"""

from __future__ import annotations

import argparse
import logging
import math
import statistics
import tempfile
import time
from pathlib import Path

import pybullet as p

import bipedsim  # noqa: F401  (imports pybullet quietly)
from bipedsim.pbclient import connect
from bipedsim.render.hud import hud_text
from bipedsim.render.overlays import OverlayState
from bipedsim.render.renderer import Renderer, egl_available
from bipedsim.render.video import VideoConfig, VideoRecorder
from bipedsim.world import World, load_world
from bipedsim.world.scene import BuildingScene

#: (width, height, render scale): the last renders at half size and scales up.
SIZES = ((1280, 720, 1.0), (640, 480, 1.0), (1280, 720, 0.5))


def state_at(world: World, i: int) -> OverlayState:
    x0, y0 = world.start.position_xy
    yaw = world.start.yaw_rad
    c, s = math.cos(yaw), math.sin(yaw)
    d = 0.05 * i
    x, y = x0 + c * d, y0 + s * d
    feet = tuple((x + c * 0.25 * k - s * (0.1 if k % 2 else -0.1), y + s * 0.25 * k + c * (0.1 if k % 2 else -0.1),
                  0.0, yaw, "left" if k % 2 else "right") for k in range(1, 13))
    return OverlayState(plan_footholds=feet, plan_partial=i % 16 > 8, graph_vertices=dict(world.graph.vertices),
                        graph_edges=world.graph.edges, route=tuple(list(world.graph.vertices)[:4]),
                        subgoal_xy=(x + 3 * c, y + 3 * s), robot_xy=(x, y), robot_yaw_rad=yaw,
                        hud_text=hud_text(i // 8, i / 30, "walking"))


def bench(name: str, world: World, frames: int) -> list[str]:
    client = connect()
    renderer = Renderer.open(client, name)
    scene = BuildingScene.create(world, client=client)
    lines = []
    try:
        for width, height, scale in SIZES:
            cfg = VideoConfig(width=width, height=height, renderer=name, render_scale=scale)
            with tempfile.TemporaryDirectory() as tmp:
                rec = VideoRecorder(client, cfg, Path(tmp) / "bench.mp4", renderer=renderer)
                rec.check()
                bare, full = [], []
                for i in range(frames + 2):
                    st = state_at(world, i)
                    view = rec.rig.viewports(st.robot_xy, st.robot_yaw_rad, 1 / 30)[0].view
                    t0 = time.perf_counter()
                    renderer.render(view, round(width * scale), round(height * scale))
                    t1 = time.perf_counter()
                    rec.frame(st)
                    t2 = time.perf_counter()
                    if i >= 2:
                        bare.append(t1 - t0)
                        full.append(t2 - t1)
                rec.close()
            mb, mf = statistics.median(bare), statistics.median(full)
            lines.append(f"{renderer.name:5s} {width}x{height} scale {scale}: "
                         f"render {mb * 1e3:6.1f} ms ({1 / mb:5.1f} fps), "
                         f"recorder frame {mf * 1e3:6.1f} ms ({1 / mf:5.1f} fps)  [median of {frames}]")
    finally:
        scene.close()
        if p.isConnected(client):
            p.disconnect(client)
    return lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=15)
    ap.add_argument("--world", default="office")
    args = ap.parse_args()
    logging.basicConfig(level=logging.WARNING)
    world = load_world(args.world)
    names = ["tiny"]
    ok, reason = egl_available()
    if ok:
        names.append("egl")
    else:
        print(f"egl: not available ({reason})")
    for name in names:
        for line in bench(name, world, args.frames):
            print(line, flush=True)


if __name__ == "__main__":
    main()
