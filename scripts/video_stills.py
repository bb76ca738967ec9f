"""Stills of a run video around its first replanning: before, at and after it, as small PNGs.

Reads ``RUN_DIR/report.json`` and the video with its ``.json`` frame layout (written by ``bipedsim run --video``
and ``bipedsim render``), finds the first cycle whose state is ``replanning: ...``, and saves the last frame of
the cycle ``--before`` cycles earlier, of the replanning cycle itself and of the cycle ``--after`` cycles
later. Prints the second of the video at which each still appears.

Usage: python scripts/video_stills.py RUN_DIR [--video run.mp4] [--out docs] [--prefix blocked_hallway]
                                      [--width 640] [--before 8] [--after 14]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import imageio
import numpy as np
from PIL import Image


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", type=Path)
    ap.add_argument("--video", default="run.mp4", help="video file in RUN_DIR")
    ap.add_argument("--out", type=Path, default=Path("docs"))
    ap.add_argument("--prefix", default=None, help="file name prefix (default: the world's name)")
    ap.add_argument("--width", type=int, default=640)
    ap.add_argument("--before", type=int, default=8, help="cycles before the replanning")
    ap.add_argument("--after", type=int, default=14, help="cycles after the replanning")
    args = ap.parse_args()
    report = json.loads((args.run_dir / "report.json").read_text())
    video = args.run_dir / args.video
    info = json.loads(video.with_suffix(".json").read_text())
    fps, per_step, title = info["config"]["fps"], info["config"]["frames_per_step"], info["title_frames"]
    cycles = report["cycles"]
    replan = next((i for i, c in enumerate(cycles) if c["state"].startswith("replanning")), None)
    if replan is None:
        raise SystemExit(f"{args.run_dir}: no replanning in this run")
    picks = {"before": max(0, replan - args.before), "at": replan, "after": min(len(cycles) - 1, replan + args.after)}
    wanted = {name: title + i * per_step + per_step - 1 for name, i in picks.items()}
    reader = imageio.get_reader(video)
    frames: dict[int, np.ndarray] = {}
    for k, frame in enumerate(reader):
        if k in wanted.values():
            frames[k] = np.asarray(frame)
        if k >= max(wanted.values()):
            break
    reader.close()
    args.out.mkdir(parents=True, exist_ok=True)
    prefix = args.prefix or report["world"]
    for name, k in wanted.items():
        img = Image.fromarray(frames[k])
        img = img.resize((args.width, round(img.height * args.width / img.width)), Image.Resampling.LANCZOS)
        path = args.out / f"{prefix}_{name}.png"
        img.save(path, optimize=True)
        c = cycles[picks[name]]
        print(f"{path}: video {k / fps:.1f} s (frame {k}), step {c['step']}, t = {c['sim_time_s']:g} s, "
              f"{c['state']}")


if __name__ == "__main__":
    main()
