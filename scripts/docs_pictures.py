"""The pictures of the README and the manual (``docs/images/``), made again with the current code.

Runs the commands that draw them, then shrinks each to the width the pages show and to a 256-colour palette
(a few tens of KB each):

- ``graph_office.png``: ``bipedsim graph office``;
- ``plan_terrain.png``: ``bipedsim plan terrain``;
- ``sensed_office.png``: ``bipedsim sense office --at 7.1,4,1.571`` (the start, facing the hall);
- ``topdown_blocked_hallway.png``: ``topdown.png`` of ``bipedsim run blocked_hallway --video --camera both``
  (the follow camera with an overhead inset of the whole building);
- ``blocked_hallway_before.png``, ``_at.png``, ``_after.png``: stills of that run's video around its first
  replanning, 20 cycles before and 16 after (``scripts/video_stills.py``; the ``at`` still shows the replanning
  in the status line).

The run takes several minutes (the video renders alongside it). ``--skip-run`` keeps the run in ``--work``
from an earlier call and only redraws the rest.

Usage: python scripts/docs_pictures.py [--out docs/images] [--work runs/docs_pictures] [--seed 0] [--skip-run]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

from PIL import Image

ROOT = Path(__file__).resolve().parents[1]


def bipedsim(*args: str) -> None:
    cmd = [sys.executable, "-m", "bipedsim", *args]
    print("$ bipedsim " + " ".join(args), flush=True)
    subprocess.run(cmd, check=True, cwd=ROOT)


def shrink(src: Path, dst: Path, width: int) -> None:
    """``src`` resized to ``width`` pixels wide (never enlarged), as a palette PNG at ``dst``."""
    img = Image.open(src).convert("RGB")
    if img.width > width:
        img = img.resize((width, round(img.height * width / img.width)), Image.Resampling.LANCZOS)
    img.quantize(colors=256, method=Image.Quantize.MEDIANCUT).save(dst, optimize=True)
    print(f"{dst}: {img.width} x {img.height}, {dst.stat().st_size // 1024} KB", flush=True)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", type=Path, default=ROOT / "docs" / "images")
    ap.add_argument("--work", type=Path, default=ROOT / "runs" / "docs_pictures")
    ap.add_argument("--seed", default="0")
    ap.add_argument("--skip-run", action="store_true", help="reuse the blocked_hallway run in --work")
    args = ap.parse_args()
    work, out = args.work.resolve(), args.out.resolve()
    out.mkdir(parents=True, exist_ok=True)
    bipedsim("graph", "office", "--out", str(work / "graph"))
    shrink(work / "graph" / "graph.png", out / "graph_office.png", 760)
    bipedsim("plan", "terrain", "--figure", "--out", str(work / "plan"))
    shrink(work / "plan" / "plan.png", out / "plan_terrain.png", 1000)
    bipedsim("sense", "office", "--at", "7.1,4,1.571", "--out", str(work / "sense"))
    shrink(work / "sense" / "sensed.png", out / "sensed_office.png", 640)
    run = work / "blocked_hallway"
    if not args.skip_run:
        bipedsim("run", "blocked_hallway", "--seed", args.seed, "--video", "--camera", "both", "--size", "960x544",
                 "--frames-per-step", "4", "--out", str(run))
    shrink(run / "topdown.png", out / "topdown_blocked_hallway.png", 1000)
    stills = work / "stills"
    subprocess.run([sys.executable, str(ROOT / "scripts" / "video_stills.py"), str(run), "--out", str(stills),
                    "--prefix", "blocked_hallway", "--width", "640", "--before", "20", "--after", "16"],
                   check=True, cwd=ROOT)
    for name in ("before", "at", "after"):
        shrink(stills / f"blocked_hallway_{name}.png", out / f"blocked_hallway_{name}.png", 640)


if __name__ == "__main__":
    main()
