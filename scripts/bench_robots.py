"""Side-by-side run of the bundled robots on one world: IK time per step, wall time, real-time factor.

Usage::

    PYTHONPATH=$PWD python scripts/bench_robots.py [WORLD] [--robots g1 biped] [--budget-expansions N]

Each robot walks the world in deterministic mode (an expansion budget per cycle); the leg IK time of every
step (both legs, every pose of the step) is read from the biped's IK timer, with the number of leg solves per
step and the median time of one solve. Prints one row per robot.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("world", nargs="?", default="office")
    ap.add_argument("--robots", nargs="+", default=["g1", "biped"])
    ap.add_argument("--budget-expansions", type=int, default=20000)
    args = ap.parse_args(argv)
    from bipedsim.execution.executive import Executive
    from bipedsim.execution.options import RunOptions
    from bipedsim.world import load_world

    world = load_world(args.world)
    print(f"{'robot':<8}{'ok':<5}{'steps':>6}{'ik/step ms':>12}{'solves/step':>12}{'us/solve':>10}{'step ms':>9}"
          f"{'wall s':>8}{'x real':>8}")
    for name in args.robots:
        options = RunOptions().with_overrides({"robot": name, "seed": 1,
                                               "footsteps.budget_expansions": args.budget_expansions})
        ex = Executive(world, options)
        ik_ms: list[float] = []
        solves: list[int] = []
        step_ms: list[float] = []
        stage = ex.stages.step
        original = stage.__call__

        def timed(*a, _orig=original, _ex=ex, _ik=ik_ms, _step=step_ms, _n=solves):  # type: ignore[no-untyped-def]
            ik0, n0, t0 = _ex.biped.ik_time_s, _ex.biped.ik_solves, time.perf_counter()
            out = _orig(*a)
            dt = time.perf_counter() - t0
            if out.executed is not None:
                _step.append(1e3 * dt)
                ik = _ex.biped.ik_time_s - ik0
                _ik.append(1e3 * ik)
                _n.append(_ex.biped.ik_solves - n0)
            return out

        ex.stages = type(ex.stages)(**{**ex.stages.__dict__, "step": timed})
        try:
            t0 = time.perf_counter()
            r = ex.run()
            wall = time.perf_counter() - t0
        finally:
            ex.close()
        per_solve_us = statistics.median(1e3 * t / n for t, n in zip(ik_ms, solves, strict=True) if n)
        print(f"{name:<8}{'yes' if r.reached_goal else 'no':<5}{r.steps:>6}{statistics.median(ik_ms):>12.2f}"
              f"{statistics.median(solves):>12.0f}{per_solve_us:>10.1f}{statistics.median(step_ms):>9.2f}"
              f"{wall:>8.1f}{r.sim_time_s / wall:>8.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
