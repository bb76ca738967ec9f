"""Sweep throughput: runs per minute with --jobs 1 and --jobs 2 on local workers, and the overhead of Ray.

Usage: ``python scripts/bench_sweep.py [--seeds N] [--max-steps N] [--expansions N]``. The sweep is the two
worlds terrain and trap x N seeds x two heuristics, deterministic (an expansion budget), each engine into a
fresh folder. Ray is timed twice: including its start-up (as ``bipedsim sweep --ray`` pays it) and on a Ray
already started.
"""

from __future__ import annotations

import argparse
import logging
import tempfile
import time
from pathlib import Path

from bipedsim.experiments.sweep import run_sweep
from bipedsim.experiments.sweep_engines import LocalEngine, RayEngine
from bipedsim.experiments.sweep_spec import load_sweep


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=4, help="seeds per world and heuristic")
    ap.add_argument("--max-steps", type=int, default=5)
    ap.add_argument("--expansions", type=int, default=3000, help="footstep expansion budget per cycle")
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "bench.yaml"
        path.write_text(f"name: bench\nworlds: [terrain, trap]\nseeds: {a.seeds}\n"
                        f"base_options: {{max_steps: {a.max_steps}, footsteps.budget_expansions: {a.expansions}}}\n"
                        "options: {footsteps.heuristic: [euclidean, costtogo]}\n")
        spec = load_sweep(path)
        n = len(spec.runs)
        print(f"{n} runs ({a.max_steps} steps, {a.expansions} expansions per cycle)")
        walls: dict[str, float] = {}

        def timed(label: str, engine: LocalEngine | RayEngine) -> None:
            t0 = time.perf_counter()
            result = run_sweep(spec, Path(tmp) / label.replace(" ", "_"), engine)
            walls[label] = wall = time.perf_counter() - t0
            print(f"{label:28s} {wall:6.1f} s  {60 * n / wall:6.1f} runs/min  ({result.done} done, "
                  f"{result.errors} errors)")

        timed("local --jobs 1", LocalEngine(1))
        timed("local --jobs 2", LocalEngine(2))
        try:
            import ray
        except ImportError:
            print("ray not installed: no Ray figures")
            return
        timed("ray (2 CPUs, with start-up)", RayEngine(jobs=2))
        t0 = time.perf_counter()
        ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, logging_level=logging.WARNING)
        start_s = time.perf_counter() - t0
        try:
            timed("ray (2 CPUs, started)", RayEngine(jobs=2))
        finally:
            ray.shutdown()
        base = walls["local --jobs 2"]
        print(f"ray start-up {start_s:.1f} s; overhead against local --jobs 2: "
              f"{walls['ray (2 CPUs, with start-up)'] - base:+.1f} s with start-up, "
              f"{walls['ray (2 CPUs, started)'] - base:+.1f} s on a started Ray "
              f"({(walls['ray (2 CPUs, started)'] - base) / n * 1e3:+.0f} ms per run)")


if __name__ == "__main__":
    main()
