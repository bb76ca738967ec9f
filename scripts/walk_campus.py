"""The long walk across the bundled campus, against office: steps, per-cycle planning time and peak memory.

Usage: ``.venv/bin/python scripts/walk_campus.py [--world campus] [--budget-expansions N] [--seed N]
[--max-steps N]``.

Each world runs in a fresh process, one after the other (so peak resident memory is that run's own and the
two share the machine's load alike): ``office`` (40 x 24 m) and ``campus`` (320 x 320 m, a route of about
618 m from Willow's lab into the library; ``--world`` names another, e.g. a ``make_campus.py --scale 0.5``
file). Prints for each the same columns as ``scripts/walk_willow.py``: reached, steps, first route and path
length, setup time, the medians of sensing, cost-to-go, footstep search and the whole cycle, the cycle median
over the first and the last quarter of the walk, sensed height-map cells and peak RSS; then the campus's
per-cycle medians relative to office's.
"""

from __future__ import annotations

import argparse
import concurrent.futures as cf
import multiprocessing as mp
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from walk_willow import walk  # noqa: E402  (the script folder first)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--world", default="campus", help="the long world (default: the bundled campus)")
    ap.add_argument("--budget-expansions", type=int, default=20000, help="footstep expansions per cycle")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--max-steps", type=int, default=None, help="step cap (default: scaled to the route)")
    args = ap.parse_args()
    overrides: dict[str, object] = {"seed": args.seed, "footsteps.budget_expansions": args.budget_expansions}
    if args.max_steps is not None:
        overrides["max_steps"] = args.max_steps
    rows = []
    for ref in ("office", args.world):  # one fresh process per world, one after the other
        with cf.ProcessPoolExecutor(1, mp_context=mp.get_context("spawn")) as pool:
            rows.append(pool.submit(walk, ref, overrides).result())
    print(f"footstep budget {args.budget_expansions} expansions per cycle, seed {args.seed}")
    print(f"{'world':8s} {'size m':>11s} {'walls':>5s} {'reached':>7s} {'steps':>5s} {'route m':>7s} {'path m':>6s} "
          f"{'setup s':>7s} {'sense':>6s} {'c-t-go':>6s} {'footstp':>7s} {'cycle':>6s} {'1st 1/4':>7s} "
          f"{'last 1/4':>8s} {'cells':>11s} {'RSS MB':>7s}")
    for r in rows:
        print(f"{r['world']:8s} {r['size_m'][0]:5.1f}x{r['size_m'][1]:<5.1f} {r['walls']:5d} {str(r['reached']):>7s} "
              f"{r['steps']:5d} {r['route_m']:7.1f} {r['path_m']:6.1f} {r['setup_s']:7.2f} {r['sense_ms']:6.1f} "
              f"{r['costtogo_ms']:6.1f} {r['footstep_ms']:7.1f} {r['cycle_ms']:6.1f} {r['first_quarter_ms']:7.1f} "
              f"{r['last_quarter_ms']:8.1f} {r['map_allocated']:11d} {r['peak_rss_mb']:7.0f}")
        if not r["reached"]:
            print(f"  {r['world']}: did not reach the goal ({r['failure']})")
    office, long = rows
    print("per-cycle medians relative to office: " + ", ".join(
        f"{k.removesuffix('_ms')} {long[k] / office[k]:.2f}x" for k in ("sense_ms", "costtogo_ms", "footstep_ms",
                                                                         "cycle_ms") if office[k] > 0))
    print("timings in ms (medians per cycle; 1st/last 1/4: cycle-to-cycle wall time over the first and the last "
          "quarter of the walk); cells: height map cells allocated (a tiled map: only where sensed)")


if __name__ == "__main__":
    main()
