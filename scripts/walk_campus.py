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
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from walk_willow import print_table, walk_each  # noqa: E402  (the script folder first)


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
    rows = walk_each(["office", args.world], overrides)
    print_table(rows, args.budget_expansions, args.seed)
    office, long = rows
    print("per-cycle medians relative to office: " + ", ".join(
        f"{k.removesuffix('_ms')} {long[k] / office[k]:.2f}x" for k in ("sense_ms", "costtogo_ms", "footstep_ms",
                                                                         "cycle_ms") if office[k] > 0))


if __name__ == "__main__":
    main()
