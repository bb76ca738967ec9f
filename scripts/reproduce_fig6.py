"""Reproduce the paper's local-minimum experiment (Fig. 6) on ``worlds/trap``, with full knowledge.

Usage: python scripts/reproduce_fig6.py [--out DIR] [--quick] [--cap-s 300] [--budget-s 0.4]

1. Euclidean heuristic, unlimited time (capped at ``--cap-s``): time and expansions to the complete plan.
2. Cost-to-go heuristic, unlimited time: the same figures, the cost-to-go computation included.
3. Both under a ``--budget-s`` total budget: where each partial plan ends, and its true cost-to-go there
   (walking distance to the goal on the ground-truth map, no body inflation).

Prints a table beside the paper's figures (117 s, 560 ms, 400 ms), writes ``DIR/fig6.png`` (two partial
plans and the complete path), ``DIR/fig4_costtogo.png`` (the cost-to-go grid) and ``DIR/fig6.json``.
``--quick`` caps the Euclidean search at 3 s so that a test or CI can run it in seconds. The experiment is
``bipedsim.experiments.paper.fig6_heuristic``, also experiment 1 of ``scripts/reproduce_paper.py``.
"""

from __future__ import annotations

import argparse
import json
import logging
from pathlib import Path

from bipedsim.atomic import atomic_path
from bipedsim.experiments.paper import fig6_report_lines, run_fig6


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="results/fig6")
    ap.add_argument("--quick", action="store_true", help="cap the Euclidean search at 3 s")
    ap.add_argument("--cap-s", type=float, default=300.0)
    ap.add_argument("--budget-s", type=float, default=0.4)
    args = ap.parse_args()
    logging.basicConfig(level=logging.WARNING)
    out = Path(args.out)
    report = run_fig6(out, min(args.cap_s, 3.0) if args.quick else args.cap_s, args.budget_s)
    print("\n".join(fig6_report_lines(report)))
    with atomic_path(out / "fig6.json") as tmp:
        Path(tmp).write_text(json.dumps(report, indent=2, default=lambda v: None if v != v else v))


if __name__ == "__main__":
    main()
