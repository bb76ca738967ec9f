"""Time each stage of loading a world with many obstacles: YAML, key lines, validation, scene, first steps.

Writes a world with ``--count`` small boxes (ids included) to a temporary folder, then prints the seconds of
each stage and the peak memory. Usage::

    python scripts/bench_world_load.py --count 100000 [--steps 3] [--repeat 3]
"""

from __future__ import annotations

import argparse
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def write_world(path: Path, count: int) -> None:
    """A 40 x 40 m floor whose obstacles are ``count`` 2 cm boxes on a regular lattice."""
    side = max(1, int(count ** 0.5))
    lines = ["version: 1\nname: many_obstacles\nsize: [40.0, 40.0]\n",
             "walls:\n- [[0.0, 0.0], [40.0, 0.0]]\n- [[40.0, 0.0], [40.0, 40.0]]\n",
             "- [[40.0, 40.0], [0.0, 40.0]]\n- [[0.0, 40.0], [0.0, 0.0]]\n", "obstacles:\n"]
    for i in range(count):
        x, y = 5.0 + (i % side) * 30.0 / side, 5.0 + (i // side) * 30.0 / side
        lines.append(f"- {{shape: box, id: o{i}, center: [{x:.3f}, {y:.3f}], size: [0.02, 0.02, 0.01]}}\n")
    lines.append("start:\n  position: [2.0, 2.0]\ngoal:\n  position: [3.5, 2.0]\n")
    path.write_text("".join(lines))


def stages(path: Path) -> dict[str, float]:
    from bipedsim.errors import WorldSpecError
    from bipedsim.specio import SpecReader
    from bipedsim.world.parse import load_world, parse_world

    t0 = time.perf_counter()
    reader = SpecReader.from_file(path, WorldSpecError)
    t1 = time.perf_counter()
    world = parse_world(reader)
    t2 = time.perf_counter()
    assert world.obstacles, "no obstacles parsed"
    del reader, world
    t3 = time.perf_counter()
    assert load_world(path).obstacles  # both, as every command loads a world
    t4 = time.perf_counter()
    return {"yaml_s": t1 - t0, "validate_s": t2 - t1, "load_world_s": t4 - t3}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=100_000)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--steps", type=int, default=3, help="steps of the whole-process `bipedsim run` (0: skip)")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "many.yaml"
        write_world(path, args.count)
        print(f"{args.count} obstacles, {path.stat().st_size / 1e6:.1f} MB of YAML")
        runs = [stages(path) for _ in range(args.repeat)]
        for key in runs[0]:
            values = [r[key] for r in runs]
            print(f"  {key:12s} median {statistics.median(values):7.2f}  (runs: "
                  + ", ".join(f"{v:.2f}" for v in values) + ")")
        print(f"  peak RSS of the loads: {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB")
        if args.steps:
            cmd = [sys.executable, "-m", "bipedsim", "run", str(path), "--max-steps", str(args.steps),
                   "--budget-expansions", "2000", "--out", str(Path(tmp) / "run")]
            t0 = time.perf_counter()
            done = subprocess.run(cmd, capture_output=True, text=True)
            wall = time.perf_counter() - t0
            peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
            print(f"  `bipedsim run --max-steps {args.steps}`: {wall:.1f} s whole process, peak RSS {peak:.0f} MB, "
                  f"exit {done.returncode}")
            if done.returncode not in (0, 1):
                print(done.stderr[-2000:])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
