"""``bipedsim bench``: time whole runs (no video) and print per-cycle medians; ``--json`` for machines."""

from __future__ import annotations

import argparse
import json
import os
import platform

from bipedsim.commands.run import add_run_options, options_from_args

NAME = "bench"
HELP = "Time headless runs: per-cycle sense, cost-to-go, footstep and whole-cycle medians, real-time factor."


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("worlds", nargs="*", default=["office", "blocked_hallway"],
                   help="worlds to run (default: office blocked_hallway)")
    add_run_options(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")


def main(args: argparse.Namespace) -> int:
    from bipedsim.execution.executive import Executive
    from bipedsim.world.spec import load_world

    options = options_from_args(args)
    rows = []
    for name in args.worlds:
        world = load_world(name)
        ex = Executive(world, options)
        try:
            r = ex.run()
        finally:
            ex.close()
        t = r.timing_ms
        rows.append({"world": world.name, "reached_goal": r.reached_goal, "failure": r.failure, "steps": r.steps,
                     "path_length_m": r.path_length_m, "sense_ms": t["sense"]["median"],
                     "costtogo_ms": t["costtogo"]["median"], "footstep_ms": t["footstep"]["median"],
                     "footstep_p95_ms": t["footstep"]["p95"], "cycle_ms": t["cycle"]["median"],
                     "wall_s": r.wall_time_s, "sim_s": r.sim_time_s,
                     "real_time_factor": round(r.sim_time_s / max(r.wall_time_s, 1e-9), 2)})
    out = {"platform": platform.platform(), "cpus": os.cpu_count(), "runs": rows}
    if args.json:
        print(json.dumps(out, indent=1))
        return 0
    print(f"machine: {out['platform']}, {out['cpus']} CPUs (medians per cycle, ms)")
    print(f"{'world':<18}{'ok':<5}{'steps':>6}{'sense':>8}{'ctg':>8}{'foot':>8}{'foot95':>8}{'cycle':>8}{'x real':>8}")
    for row in rows:
        print(f"{row['world']:<18}{'yes' if row['reached_goal'] else 'no':<5}{row['steps']:>6}{row['sense_ms']:>8.1f}"
              f"{row['costtogo_ms']:>8.1f}{row['footstep_ms']:>8.1f}{row['footstep_p95_ms']:>8.1f}"
              f"{row['cycle_ms']:>8.1f}{row['real_time_factor']:>8.1f}")
    return 0
