"""Run robustness to the raycast sensor's range noise and ray spacing: one run per world and setting.

Usage: python scripts/bench_sensor_noise.py [--worlds cluttered office office_dense] [--seed 1] [--json]

Every run is deterministic (``footsteps.budget_expansions``) and changes one sensor setting from the defaults
(exact ranges, 1 degree between rays). ``office_dense`` is the office corner of the paper reproduction
(``bipedsim.experiments.paper.fig7_office``, south-west office 1 to north-west office 3). Prints, per run:
reached, failure, path length, replans, and the median per-cycle sensing and planning (cost-to-go + footstep
search) times.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

import bipedsim  # noqa: F401
from bipedsim.experiments import world_variants as wv

#: The office corner of the paper reproduction (``DENSE_PAIR`` in bipedsim/experiments/paper/fig7_office.py).
OFFICE_DENSE = ((7.1, 4.0), (16.6, 17.0), math.pi / 2)
#: (label, option overrides) of each setting.
SETTINGS: list[tuple[str, dict[str, float]]] = [
    ("exact, 1 deg", {}),
    ("noise 0.01 m", {"sensor.noise_std_m": 0.01}),
    ("noise 0.03 m", {"sensor.noise_std_m": 0.03}),
    ("2 deg", {"sensor.resolution_rad": math.radians(2.0)}),
    ("4 deg", {"sensor.resolution_rad": math.radians(4.0)}),
]
BUDGET_EXPANSIONS = 10_000


def world_path(name: str, work: Path) -> str:
    if name != "office_dense":
        return name
    start, goal, yaw = OFFICE_DENSE
    doc = wv.with_start_goal(wv.world_document("office"), name, start, goal, yaw)
    path = work / f"{name}.yaml"
    wv.write_world(doc, path)
    return str(path)


def run_one(world: str, overrides: dict[str, float], seed: int, out: Path) -> dict[str, Any]:
    cmd = [sys.executable, "-m", "bipedsim", "run", world, "--seed", str(seed), "--budget-expansions",
           str(BUDGET_EXPANSIONS), "--out", str(out), "--json"]
    for key, value in overrides.items():
        cmd += ["--set", f"{key}={value!r}"]
    proc = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if proc.returncode != 0 and not proc.stdout.strip():
        return {"error": proc.stderr.strip().splitlines()[-1:]}
    rep = json.loads(proc.stdout)
    t = rep["timing_ms"]
    return {"reached": rep["reached_goal"], "failure": rep.get("failure"), "steps": rep["steps"],
            "path_length_m": rep["path_length_m"], "replans": rep["replans"],
            "sense_ms": t["sense"]["median"], "plan_ms": round(t["costtogo"]["median"] + t["footstep"]["median"], 3),
            "wall_s": rep["wall_time_s"]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--worlds", nargs="+", default=["cluttered", "office", "office_dense"])
    ap.add_argument("--settings", nargs="+", default=None, help="labels of SETTINGS to run (default: all)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    args = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        for name in args.worlds:
            path = world_path(name, work)
            for label, overrides in SETTINGS:
                if args.settings and label not in args.settings:
                    continue
                row = {"world": name, "setting": label, **run_one(path, overrides, args.seed, work / "runs")}
                rows.append(row)
                if not args.json:
                    print(" | ".join(str(v) for v in row.values()), flush=True)
    if args.json:
        print(json.dumps({"platform": platform.platform(), "cpus": os.cpu_count(), "seed": args.seed,
                          "rows": rows}, indent=1))


if __name__ == "__main__":
    main()
