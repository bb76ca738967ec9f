"""Wall-time cost of ``--video``: the same run with and without video, side by side in one script run.

Each configuration is a fresh ``bipedsim run`` process (``python -m bipedsim -v run WORLD --out TMP ...``),
timed from start to exit; runs alternate (no video, video, no video, ...) so that load from other work on the
machine affects both alike. The render process's totals (frames, render and encode seconds) are read from the
run's log. Prints one line per run, then medians and the ratio video / no video.

Usage: python scripts/bench_video_run.py [--world blocked_hallway] [--repeats 1] [--max-steps N]
                                         [--run-args "--budget-expansions 20000"] [--video-args "--size 640x480"]

With the default wall-clock footstep budget the two runs may take different paths when the machine is loaded;
``--run-args "--budget-expansions N"`` makes them the same run.
"""

from __future__ import annotations

import argparse
import re
import shlex
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

LOG_RE = re.compile(r"video .*: (\d+) frames, render ([\d.]+) s, encode ([\d.]+) s")


def one_run(world: str, extra: list[str], out: Path) -> tuple[float, str]:
    cmd = [sys.executable, "-m", "bipedsim", "-v", "run", world, "--out", str(out), *extra]
    t0 = time.perf_counter()
    res = subprocess.run(cmd, capture_output=True, text=True, check=False)
    wall = time.perf_counter() - t0
    if res.returncode not in (0, 1):
        raise SystemExit(f"{' '.join(cmd)} failed ({res.returncode}):\n{res.stderr[-2000:]}")
    m = LOG_RE.search(res.stderr)
    detail = (f"{m.group(1)} frames, render {float(m.group(2)):.1f} s, encode {float(m.group(3)):.1f} s"
              if m else "")
    summary = res.stdout.strip().splitlines()[0] if res.stdout.strip() else ""
    return wall, f"{summary}  {detail}".strip()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--world", default="blocked_hallway")
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--max-steps", type=int, default=None, help="cap the runs (a quick estimate)")
    ap.add_argument("--run-args", default="", help="options of both runs, e.g. '--budget-expansions 20000'")
    ap.add_argument("--video-args", default="", help="extra options of the video run, e.g. '--size 640x480'")
    args = ap.parse_args()
    base = (["--max-steps", str(args.max_steps)] if args.max_steps else []) + shlex.split(args.run_args)
    configs = {"no video": base, "video": [*base, "--video", *shlex.split(args.video_args)]}
    walls: dict[str, list[float]] = {k: [] for k in configs}
    with tempfile.TemporaryDirectory(prefix="bench-video-") as tmp:
        for i in range(args.repeats):
            for name, extra in configs.items():
                wall, detail = one_run(args.world, extra, Path(tmp) / f"{name.replace(' ', '_')}-{i}")
                walls[name].append(wall)
                print(f"{name:9s} run {i + 1}: {wall:7.1f} s wall  {detail}", flush=True)
    med = {k: statistics.median(v) for k, v in walls.items()}
    print(f"median wall: no video {med['no video']:.1f} s, video {med['video']:.1f} s "
          f"({' '.join(configs['video'][len(base):])}); ratio {med['video'] / med['no video']:.2f}x")


if __name__ == "__main__":
    main()
