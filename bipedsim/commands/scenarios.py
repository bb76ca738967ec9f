"""``bipedsim scenarios``: walk the biped through the scenarios of a MovingAI benchmark file, one run each."""

from __future__ import annotations

import argparse
import logging
from pathlib import Path
from typing import Any

from bipedsim import interrupt
from bipedsim.commands.common import nonneg_float, positive_float, positive_int, run_folder_name
from bipedsim.commands.run import add_run_options, options_from_args
from bipedsim.render.progress import Progress

NAME = "scenarios"
HELP = ("Run the robot on the scenarios of a MovingAI .scen file (cell centres as start and goal); writes "
        "results.csv and summary.json; running again into the same folder keeps finished scenarios.")

log = logging.getLogger(__name__)



def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("scen", metavar="SCEN", help="MovingAI scenario file (version 1)")
    p.add_argument("--map", required=True, metavar="MAP", help="the MovingAI .map file the scenarios are for")
    p.add_argument("--cell-size", type=positive_float, default=1.0, metavar="M", help="metres per map cell")
    p.add_argument("--limit", type=positive_int, default=None, metavar="N", help="run only the first N selected")
    p.add_argument("--min-optimal", type=nonneg_float, default=0.0, metavar="M",
                   help="only scenarios whose optimal length (cells x cell size) is at least M metres")
    p.add_argument("--jobs", type=positive_int, default=None, metavar="J",
                   help="local worker processes (default 1); with --ray the CPUs of a local Ray")
    p.add_argument("--ray", nargs="?", const="", default=None, metavar="ADDRESS",
                   help="run the scenarios as Ray tasks: on the cluster at ADDRESS, or on a local Ray without one")
    p.add_argument("--out", default=None, metavar="DIR",
                   help="output folder (default runs/scenarios-<scen stem>)")
    add_run_options(p)


class ScenarioProgress(Progress):
    """``scenarios  20%|##        | 4/20 runs [00:31<02:04, ...], 4 reached`` (plain lines off a terminal)."""

    def __init__(self, total: int, **kwargs: Any) -> None:
        super().__init__(total=total, label="scenarios", unit="runs", **kwargs)
        self.reached = 0

    def __call__(self, row: dict[str, str], finished: int, total: int) -> None:
        self.reached += row["reached_goal"] == "true"
        self.update(done=finished, total=total, state=f"{self.reached} reached")


def main(args: argparse.Namespace) -> int:
    from bipedsim.experiments import scenario_results
    from bipedsim.experiments.scenarios import execute_scenario, run_scenarios, select_scenarios
    from bipedsim.experiments.sweep import Engine
    from bipedsim.experiments.sweep_engines import LocalEngine, RayEngine

    options = options_from_args(args)
    runs = select_scenarios(args.scen, args.map, args.cell_size, args.limit, args.min_optimal, options)
    scen = Path(args.scen)
    out = Path(args.out) if args.out else Path("runs") / run_folder_name(f"scenarios-{scen.stem}")
    info: dict[str, Any] = {"map": Path(args.map).name, "map_file": str(args.map), "scen_file": str(scen),
                            "cell_size_m": args.cell_size, "min_optimal_m": args.min_optimal, "limit": args.limit,
                            "seed": options.seed, "deterministic": options.deterministic,
                            "options": dict(runs[0].overrides)}
    progress = ScenarioProgress(len(runs))
    engine: Engine = (RayEngine(args.ray or None, args.jobs, runner=execute_scenario) if args.ray is not None
                      else LocalEngine(args.jobs or 1, runner=execute_scenario))
    try:
        result = run_scenarios(runs, out, engine, info, progress)
    except KeyboardInterrupt:
        progress.close()
        s = scenario_results.summary(scenario_results.read_rows(out / "results.csv"), len(runs), info)
        print(f"interrupted; kept {s['finished']} finished scenarios in {out}")
        print(scenario_results.summary_line(s))
        return interrupt.exit_status()  # 130 after Ctrl-C, 143 after SIGTERM
    progress.close()
    s = result.summary
    where = f"Ray tasks{' on ' + args.ray if args.ray else ''}" if args.ray is not None else f"{args.jobs or 1} jobs"
    print(f"{len(runs)} scenarios ({result.kept} already done, {result.ran} run with {where}) in "
          f"{result.wall_time_s:.1f} s; outputs: {out / 'results.csv'}, {out / 'summary.json'}")
    print(scenario_results.summary_line(s))
    return 0 if s["reached"] == s["scenarios"] else 1
