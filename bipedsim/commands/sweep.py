"""``bipedsim sweep``: many runs (worlds x seeds x settings) on local processes or Ray, into one table."""

from __future__ import annotations

import argparse
import logging
from pathlib import Path
from typing import Any

from bipedsim.commands.common import positive_int, run_folder_name
from bipedsim.render.progress import Progress

NAME = "sweep"
HELP = ("Run an experiment sweep (SWEEP.yaml: worlds x seeds x settings) on local processes or Ray; writes "
        "results.csv, summary.md and one plot per varied setting; resumable.")

log = logging.getLogger(__name__)


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("sweep", metavar="SWEEP.yaml", help="the sweep file (see docs/manual/sweeps.md)")
    p.add_argument("--out", default=None, metavar="DIR",
                   help="sweep folder; running again into it skips finished runs (default runs/sweep-<name>)")
    p.add_argument("--jobs", type=positive_int, default=None, metavar="N",
                   help="local worker processes (default 1); with --ray the CPUs of a local Ray")
    p.add_argument("--max-runs", type=positive_int, default=None, metavar="N",
                   help="refuse sweeps of more than N runs (default 10000, or BIPEDSIM_MAX_RUNS)")
    p.add_argument("--ray", nargs="?", const="", default=None, metavar="ADDRESS",
                   help="run the runs as Ray tasks: on the cluster at ADDRESS, or on a local Ray without one")


class SweepProgress(Progress):
    """``sweep  40%|####      | 4/10 runs [01:02<01:33, ...], 1 errors`` (plain lines off a terminal)."""

    def __init__(self, total: int, **kwargs: Any) -> None:
        super().__init__(total=total, label="sweep", unit="runs", **kwargs)
        self.errors = 0

    def __call__(self, record: dict[str, Any], finished: int, total: int) -> None:
        self.errors += record["status"] == "error"
        self.update(done=finished, total=total, state=f"{self.errors} errors" if self.errors else None)


def main(args: argparse.Namespace) -> int:
    from bipedsim.experiments.sweep import run_sweep
    from bipedsim.experiments.sweep_engines import LocalEngine, RayEngine
    from bipedsim.experiments.sweep_spec import load_sweep

    spec = load_sweep(args.sweep, args.max_runs)
    out = args.out or str(Path("runs") / run_folder_name(f"sweep-{spec.name}"))
    engine = RayEngine(args.ray or None, args.jobs) if args.ray is not None else LocalEngine(args.jobs or 1)
    progress = SweepProgress(len(spec.runs))
    try:
        result = run_sweep(spec, out, engine, progress)
    finally:
        progress.close()
    ran = result.total - result.skipped
    print(f"sweep {spec.name}: {result.done}/{result.total} runs done, {result.errors} errors "
          f"({result.skipped} already done, {ran} run on {engine.name} with {result.attempts} attempts) in "
          f"{result.wall_time_s:.1f} s")
    print(f"outputs: {', '.join(str(p) for p in result.outputs)}")
    return 0 if result.errors == 0 else 1
