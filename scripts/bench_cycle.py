"""Benchmark of the step cycle: p50/p95/max of every stage for every bundled world, path ratio, real-time factor.

Usage: ``python scripts/bench_cycle.py [WORLD ...] [--linking los] [--budget 1.0] [--no-ratio] [--json FILE]``

For each world (default: every bundled world but the campus, plus ``office`` repeated twice along x, ``office_x2``) one
headless run with the run options given (the ``bipedsim run`` flags ``--linking``, ``--budget``, ``--set``...)
and, unless ``--no-ratio``, the full-knowledge plan (the cost-to-go heuristic at weight 1 on the ground-truth
map, :mod:`bipedsim.planning.full_knowledge`) whose length the executed path is compared to. Printed per world:
the stages of the report's ``timing_ms`` (sense, costtogo, footstep, step, monitor, cycle) as p50/p95/max in
milliseconds, the cycles that ended with a partial plan, the largest expansion count of a cycle, the path
length and its ratio to the full-knowledge plan, and the real-time factor (simulated / wall-clock time). The
machine's load average is printed with the figures: the timings are only comparable side by side.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
import time
from pathlib import Path
from typing import Any

from bipedsim.commands.run import add_run_options, options_from_args
from bipedsim.execution.executive import Executive
from bipedsim.planning.full_knowledge import plan_with_full_knowledge
from bipedsim.resources import bundled_worlds
from bipedsim.sensing.ground_truth import ground_truth_heightmap
from bipedsim.world import World, load_world
from bipedsim.world.scene import BuildingScene
from bipedsim.world.tiling import repeat_along_x

STAGES = ("sense", "costtogo", "footstep", "step", "monitor", "cycle")
#: Every bundled world but the campus (a 3,000-step walk; ``scripts/walk_campus.py`` measures it).
BUNDLED = tuple(w for w in bundled_worlds() if w != "campus")


def _world(name: str) -> World:
    if name == "office_x2":
        return repeat_along_x(load_world("office"), 2)
    return load_world(name)


def full_knowledge_length_m(world: World) -> float | None:
    """Length of the full-knowledge plan from the world's start to its goal (None: no complete plan)."""
    with BuildingScene.create(world) as scene:
        hm = ground_truth_heightmap(scene)
    fk = plan_with_full_knowledge(world, hm, heuristic_weight=1.0, budget_s=60.0)
    return fk.plan.path_length_m if fk.plan.reached_goal else None


def bench_world(world: World, options: Any, ratio: bool) -> dict[str, Any]:
    ex = Executive(world, options)
    try:
        r = ex.run()
    finally:
        ex.close()
    row: dict[str, Any] = {"world": world.name, "reached_goal": r.reached_goal, "steps": r.steps,
                           "path_length_m": r.path_length_m, "sim_s": r.sim_time_s, "wall_s": r.wall_time_s,
                           "real_time_factor": round(r.sim_time_s / max(r.wall_time_s, 1e-9), 2)}
    for stage in STAGES:
        t = r.timing_ms.get(stage, {})
        row[stage] = {"p50": t.get("median"), "p95": t.get("p95"), "max": t.get("max")}
    row["partial_cycles"] = sum(1 for c in r.cycles if c.partial)
    row["max_expansions"] = max((c.expansions for c in r.cycles), default=0)
    eps = [getattr(c, "epsilon", None) for c in r.cycles]
    eps_f = [e for e in eps if e is not None]
    row["epsilon_max"] = max(eps_f) if eps_f else None
    row["full_knowledge_m"] = full_knowledge_length_m(world) if ratio else None
    fk = row["full_knowledge_m"]
    row["path_ratio"] = round(r.path_length_m / fk, 4) if fk else None
    return row


def _fmt(v: Any, spec: str = ".1f") -> str:
    return "-" if v is None else format(v, spec)


def print_table(rows: list[dict[str, Any]]) -> None:
    head = f"{'world':<19}{'ok':<4}{'steps':>6}"
    for s in STAGES:
        head += f"{s + ' p50/p95/max':>26}"
    head += f"{'part':>6}{'max exp':>9}{'path m':>8}{'ratio':>7}{'x real':>8}"
    print(head)
    for r in rows:
        line = f"{r['world']:<19}{'yes' if r['reached_goal'] else 'no':<4}{r['steps']:>6}"
        for s in STAGES:
            t = r[s]
            line += f"{_fmt(t['p50']) + '/' + _fmt(t['p95']) + '/' + _fmt(t['max']):>26}"
        line += (f"{r['partial_cycles']:>6}{r['max_expansions']:>9}{r['path_length_m']:>8.2f}"
                 f"{_fmt(r['path_ratio'], '.3f'):>7}{r['real_time_factor']:>8.1f}")
        print(line)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("worlds", nargs="*", default=[*BUNDLED, "office_x2"], help="worlds (default: all + office_x2)")
    add_run_options(p)
    p.add_argument("--no-ratio", action="store_true", help="skip the full-knowledge plans (no path ratio)")
    p.add_argument("--no-warmup", action="store_true", help="time the first run's kernel compilation too")
    p.add_argument("--json", default=None, metavar="FILE", help="also write the figures as JSON")
    args = p.parse_args(argv)
    logging.basicConfig(level=logging.WARNING)
    options = options_from_args(args)
    if not args.no_warmup:  # compile and load the kernels before timing (the first cycle would hold it)
        warm = options.with_overrides({"max_steps": 3})
        bench_world(load_world("blocked_hallway"), warm, False)
    rows = []
    load0 = os.getloadavg()
    for name in args.worlds:
        t0 = time.perf_counter()
        rows.append(bench_world(_world(name), options, not args.no_ratio))
        print(f"  {name}: {time.perf_counter() - t0:.1f} s", file=sys.stderr, flush=True)
    load1 = os.getloadavg()
    print(f"load average {load0[0]:.2f} before, {load1[0]:.2f} after, {os.cpu_count()} CPUs; stage times in ms")
    print_table(rows)
    if args.json:
        Path(args.json).write_text(json.dumps({"load": [load0[0], load1[0]], "runs": rows}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
