"""Recorded deterministic runs of every bundled world: the redesign must reproduce them exactly.

``python tests/golden_runs.py record`` rewrites ``tests/golden/runs.json`` from the current code (run it only
when a change of behaviour is intended, and say why in the commit).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

GOLDEN_PATH = Path(__file__).parent / "golden" / "runs.json"

#: The recorded runs are the whole-run fixture's: ``world_runs.DETERMINISTIC`` (expansion budget, seed 1).
GOLDEN_OVERRIDES: dict[str, Any] = {}


def summary(report: dict[str, Any]) -> dict[str, Any]:
    """What must not change: footholds, routes, replans, blocked edges and the outcome."""
    return {
        "footholds": report["footholds"],
        "routes": report["routes"],
        "replans": report["replans"],
        "blocked_edges": report["blocked_edges"],
        "failure": report["failure"],
        "reached_goal": report["reached_goal"],
        "steps": report["steps"],
    }


def load_golden() -> dict[str, dict[str, Any]]:
    data: dict[str, dict[str, Any]] = json.loads(GOLDEN_PATH.read_text())
    return data


def _record() -> None:
    sys.path.insert(0, str(Path(__file__).parent))
    from concurrent.futures import ProcessPoolExecutor
    from multiprocessing import get_context

    from world_runs import run_checked

    from bipedsim.resources import bundled_worlds

    names = [n for n in bundled_worlds() if n != "campus"]  # campus is not walked in the tests
    with ProcessPoolExecutor(max_workers=2, mp_context=get_context("spawn")) as pool:
        futures = {n: pool.submit(run_checked, n, GOLDEN_OVERRIDES) for n in names}
        out = {n: summary(f.result()["report"]) for n, f in futures.items()}
    GOLDEN_PATH.parent.mkdir(exist_ok=True)
    GOLDEN_PATH.write_text(json.dumps(out, indent=None, separators=(",", ":")) + "\n")
    for n, s in out.items():
        print(n, s["steps"], s["reached_goal"], s["failure"], s["replans"])


if __name__ == "__main__":
    if sys.argv[1:] == ["record"]:
        _record()
    else:
        sys.exit("usage: python tests/golden_runs.py record")
