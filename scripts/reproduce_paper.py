"""Reproduce the paper's results (Figs. 6-11, subgoal methods, scale, sensing) and write them up.

Usage: python scripts/reproduce_paper.py [--out results/] [--quick] [--jobs N] [--work DIR]

Experiments (issue 8), every number from a run this script makes, one module each in
``bipedsim.experiments.paper``:

1. Fig. 6: heuristic vs none on ``trap`` (``fig6_heuristic``, also ``scripts/reproduce_fig6.py``), full knowledge.
2. Fig. 7: ``office``, two offices in the dense-graph corner: full-knowledge plan vs the executed run
   (``fig7_office``).
3. Fig. 8: the sparse-graph corner of ``office``: room pairs, nearest-vertex vs line-of-sight vs floor-path linking
   (``fig8_linking``).
4. Fig. 9: ``cluttered`` corner to corner: steps onto and over obstacles the graph route runs into
   (``fig9_cluttered``).
5. Fig. 10: ``blocked_hallway``: replans, blocked edge, extra distance vs a run that knew the blockage
   (``fig10_blocked``).
6. Fig. 11: ``double_blocked``: backtracking count and distance (``fig11_backtracking``).
7. Subgoal methods ``vertex`` vs ``carrot`` on the setups of 2-4 (``subgoal_methods``).
8. Scale: generated straight halls of 10-80 m, per-cycle planning time vs the full-knowledge planner (``scale``).
9. Sensing: range, angular resolution and range noise on the setups of 2 and 4 (``sensing``).

Executed runs go through the sweep engine (``bipedsim.experiments``) on ``--jobs`` local workers, with the
deterministic expansion budget, so their paths do not depend on the machine; their timings do. Worlds made
for the experiments and the sweep records go to ``--work`` (default ``runs/paper``, resumable: records of
finished runs are reused). ``--out`` gets ``README.md`` and the PNG figures. ``--quick`` is a small version
(few steps, fewer runs) for tests.
"""

from __future__ import annotations

import argparse
import logging
import sys
from pathlib import Path

from bipedsim.experiments.paper import reproduce


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=None, help="output folder (default: results, or results/quick with --quick)")
    ap.add_argument("--quick", action="store_true", help="a small version: few steps, fewer runs")
    ap.add_argument("--jobs", type=int, default=2, help="local worker processes for the executed runs")
    ap.add_argument("--work", default=None, help="worlds and sweep records (default: runs/paper[-quick])")
    args = ap.parse_args()
    if args.jobs < 1:
        ap.error("--jobs must be at least 1")
    # Problems go to stderr; the experiments' progress (their INFO records) to stdout, as plain lines.
    problems = logging.StreamHandler()
    problems.setLevel(logging.WARNING)
    logging.basicConfig(level=logging.WARNING, format="%(levelname)s %(name)s: %(message)s", handlers=[problems])
    progress = logging.StreamHandler(sys.stdout)
    progress.setFormatter(logging.Formatter("%(message)s"))
    progress.addFilter(lambda record: record.levelno < logging.WARNING)
    paper_log = logging.getLogger("bipedsim.experiments.paper")
    paper_log.setLevel(logging.INFO)
    paper_log.addHandler(progress)
    out = Path(args.out or ("results/quick" if args.quick else "results"))
    work = Path(args.work or ("runs/paper-quick" if args.quick else "runs/paper"))
    reproduce(out, work, quick=args.quick, jobs=args.jobs)
    return 0


if __name__ == "__main__":
    sys.exit(main())
