"""``bipedsim bench``: time whole runs (no video) and print per-cycle medians; ``--json`` for machines.

After the named worlds the bench also runs the first of them repeated twice along x
(:func:`bipedsim.world.tiling.repeat_along_x`), a building twice as long: its per-cycle figures should match
the short building's, since every cycle plans only around the robot. The real-time factor is given against
wall-clock time and against the process's CPU time.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from datetime import UTC, datetime
from typing import Any

from bipedsim.commands.run import add_run_options, options_from_args

NAME = "bench"
HELP = "Time headless runs: per-cycle sense, cost-to-go, footstep and whole-cycle medians, real-time factor."


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("worlds", nargs="*", default=["office", "blocked_hallway"],
                   help="worlds to run (default: office blocked_hallway)")
    add_run_options(p)
    p.add_argument("--no-long", action="store_true",
                   help="skip the run on the first world repeated twice along x (a building twice as long)")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def _row(world: Any, options: Any) -> dict[str, Any]:
    from bipedsim.execution.executive import Executive

    cpu0 = time.process_time()
    ex = Executive(world, options)
    try:
        r = ex.run()
    finally:
        ex.close()
    cpu_s = time.process_time() - cpu0
    t = r.timing_ms
    return {"world": world.name, "reached_goal": r.reached_goal, "failure": r.failure, "steps": r.steps,
            "route_length_m": r.route_lengths_m[0] if r.route_lengths_m else None,
            "path_length_m": r.path_length_m, "sense_ms": t["sense"]["median"],
            "costtogo_ms": t["costtogo"]["median"], "footstep_ms": t["footstep"]["median"],
            "footstep_p95_ms": t["footstep"]["p95"], "cycle_ms": t["cycle"]["median"],
            "wall_s": r.wall_time_s, "cpu_s": round(cpu_s, 3), "sim_s": r.sim_time_s,
            "real_time_factor": round(r.sim_time_s / max(r.wall_time_s, 1e-9), 2),
            "cpu_real_time_factor": round(r.sim_time_s / max(cpu_s, 1e-9), 2)}


def _load_average() -> float | None:
    """The 1-minute load average, or ``None`` where the platform has none."""
    try:
        return round(os.getloadavg()[0], 2)
    except (AttributeError, OSError):
        return None


def main(args: argparse.Namespace) -> int:
    from bipedsim.world import load_world
    from bipedsim.world.tiling import repeat_along_x

    options = options_from_args(args)
    load_before = _load_average()
    worlds = [load_world(name) for name in args.worlds]
    if worlds and not args.no_long:
        worlds.append(repeat_along_x(worlds[0], 2))
    rows = [_row(world, options) for world in worlds]
    load_after = _load_average()
    out = {"platform": platform.platform(), "cpus": os.cpu_count(),
           "date_utc": datetime.now(UTC).strftime("%Y-%m-%d %H:%M"), "load_average": [load_before, load_after],
           "runs": rows}
    if args.json:
        print(json.dumps(out, indent=1))
        return 0
    print(f"machine: {out['platform']}, {out['cpus']} CPUs, load average {load_before} -> {load_after} "
          "(medians per cycle, ms)")
    print(f"{'world':<18}{'ok':<5}{'route':>7}{'steps':>6}{'sense':>8}{'ctg':>8}{'foot':>8}{'foot95':>8}"
          f"{'cycle':>8}{'x real':>8}{'x cpu':>8}")
    for row in rows:
        route = f"{row['route_length_m']:.0f}m" if row["route_length_m"] is not None else "-"
        print(f"{row['world']:<18}{'yes' if row['reached_goal'] else 'no':<5}{route:>7}{row['steps']:>6}"
              f"{row['sense_ms']:>8.1f}{row['costtogo_ms']:>8.1f}{row['footstep_ms']:>8.1f}"
              f"{row['footstep_p95_ms']:>8.1f}{row['cycle_ms']:>8.1f}{row['real_time_factor']:>8.1f}"
              f"{row['cpu_real_time_factor']:>8.1f}")
    print("x real: simulated / wall-clock time; x cpu: simulated / this process's CPU time (what a machine shared "
          "with other work still gives)")
    return 0
