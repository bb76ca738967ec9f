"""The whole MovingAI benchmark set: ``bipedsim scenarios`` on every map of a folder, one table.

Usage: ``.venv/bin/python scripts/run_scenario_set.py [--data DIR] [--maps NAME ...] [--limit 20]
[--min-optimal 20] [--budget-expansions 20000] [--jobs 1] [--out results/scenarios.md] [--runs runs/scenario-set]
[--memory-limit-gb 6] [--timeout-s S]``

For every ``*.map`` of ``--data`` (default ``../shared/data/movingai``) with a scenario file beside it
(``<stem>*.scen`` or ``<name>.scen``), smallest map first, runs ``bipedsim scenarios`` in a fresh process
(first ``--limit`` scenarios with an optimal length of at least ``--min-optimal`` m, 1 m cells, seed 0, the
deterministic expansion budget) into ``RUNS/<stem>`` and writes ``--out`` (generated; rewritten after every map):
per map the success, the median and worst ratio to the benchmark's optimal length, the median steps, the medians of
the per-cycle footstep, cost-to-go and cycle times, wall time and peak RSS (the largest of the runner and its
workers, from ``wait4``), and every failure with its scenario line and cause. A map whose runner dies (memory
limit, timeout) is listed with that cause. Running again keeps each map's finished scenarios (the runner is
resumable), so an interrupted set loses nothing it finished.
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import platform
import resource
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bipedsim.atomic import write_text_atomic  # noqa: E402


def _data_dir(given: str | None) -> Path:
    if given:
        return Path(given)
    here = ROOT.parent / "shared" / "data" / "movingai"
    return here if here.is_dir() else Path("/work/shared/data/movingai")


def _scen_for(map_path: Path) -> Path | None:
    for cand in [map_path.with_name(map_path.name + ".scen"), *sorted(map_path.parent.glob(map_path.stem + "-*.scen"))]:
        if cand.is_file():
            return cand
    return None


def _map_cells(map_path: Path) -> int:
    head = dict(line.split(None, 1) for line in map_path.read_text().splitlines()[:3] if " " in line)
    return int(head.get("height", 0)) * int(head.get("width", 0))


def _limit_memory(gb: float) -> Any:
    def apply() -> None:
        limit = int(gb * 2**30)
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    return apply if gb > 0 else None


def run_map(map_path: Path, scen: Path, args: argparse.Namespace) -> dict[str, Any]:
    """One ``bipedsim scenarios`` process for one map; its summary, rows, wall time and peak RSS."""
    out = Path(args.runs) / map_path.stem
    cmd = [sys.executable, "-m", "bipedsim", "scenarios", str(scen), "--map", str(map_path), "--cell-size", "1",
           "--limit", str(args.limit), "--min-optimal", str(args.min_optimal), "--jobs", str(args.jobs),
           "--seed", "0", "--budget-expansions", str(args.budget_expansions), "--out", str(out)]
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    t0 = time.monotonic()
    log = (out.parent / f"{map_path.stem}.log")
    log.parent.mkdir(parents=True, exist_ok=True)
    with log.open("w") as f:
        proc = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, env=env,
                                preexec_fn=_limit_memory(args.memory_limit_gb))
        cause = None
        deadline = None if args.timeout_s is None else t0 + args.timeout_s
        while True:
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                break
            if deadline is not None and time.monotonic() > deadline:
                proc.kill()
                pid, status, usage = os.wait4(proc.pid, 0)
                cause = f"runner stopped after the {args.timeout_s:g} s time limit"
                break
            time.sleep(1.0)
    wall_s = time.monotonic() - t0
    code = os.waitstatus_to_exitcode(status)
    if cause is None and code not in (0, 1):
        tail = log.read_text(errors="replace").strip().splitlines()[-1:] or [""]
        cause = f"runner exit {code}: {tail[0][:200]}"
    summary_path, table = out / "summary.json", out / "results.csv"
    summary = json.loads(summary_path.read_text()) if summary_path.is_file() else {}
    rows = list(csv.DictReader(table.open())) if table.is_file() else []
    return {"map": map_path.name, "summary": summary, "rows": rows, "wall_s": wall_s,
            "peak_rss_mb": usage.ru_maxrss / 1024.0, "cause": cause, "exit": code}


def _commit() -> str:
    try:
        out = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True,
                             text=True, timeout=10, check=False)
    except (OSError, subprocess.TimeoutExpired):
        return "unknown"
    return out.stdout.strip() or "unknown"


def _fmt(v: Any, spec: str = ".3f") -> str:
    return "-" if v is None or v == "" else format(float(v), spec)


def table(results: list[dict[str, Any]], pending: list[str], args: argparse.Namespace, started: str) -> str:
    """The Markdown page."""
    lines = [
        "# The MovingAI benchmark set", "",
        "Generated by `scripts/run_scenario_set.py`; do not edit. "
        f"First {args.limit} scenarios with optimal length >= {args.min_optimal:g} m per map, 1 m cells, seed 0, "
        f"`--budget-expansions {args.budget_expansions}` (deterministic), `--jobs {args.jobs}`, "
        f"memory limit {args.memory_limit_gb:g} GB per map, code of commit {_commit()}. "
        f"Started {started} on {platform.node()} "
        f"({os.cpu_count()} cores; load average at the end {os.getloadavg()[0]:.1f}).", "",
        "Ratio = executed path (feet midpoints) / the benchmark's optimal length, over reached scenarios. "
        "Timings: per-scenario medians over its cycles, then the median over scenarios. Peak RSS: the largest "
        "of the runner and its worker processes.", "",
        "| map | reached | median ratio | worst ratio | median steps | footstep [ms] | cost-to-go [ms] | "
        "cycle [ms] | wall [s] | peak RSS [MB] |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    failures: list[str] = []
    for r in results:
        s = r["summary"]
        finished, reached = s.get("finished", 0), s.get("reached", 0)
        rate = f"{reached}/{finished}" + (f" ({reached / finished:.0%})" if finished else "")
        if finished < s.get("scenarios", args.limit):
            rate += f" of {s.get('scenarios', args.limit)}"
        lines.append(f"| {r['map']} | {rate} | {_fmt(s.get('median_ratio'))} | {_fmt(s.get('max_ratio'))} | "
                     f"{_fmt(s.get('median_steps'), '.0f')} | {_fmt(s.get('median_footstep_ms'), '.1f')} | "
                     f"{_fmt(s.get('median_costtogo_ms'), '.1f')} | {_fmt(s.get('median_cycle_ms'), '.1f')} | "
                     f"{r['wall_s']:.0f} | {r['peak_rss_mb']:.0f} |")
        if r["cause"]:
            failures.append(f"- {r['map']}: {r['cause']}")
        for row in r["rows"]:
            if row.get("reached_goal") != "true":
                why = row.get("failure") or row.get("error") or "not reached"
                failures.append(f"- {r['map']} line {row['line']} (optimal {float(row['optimal_m']):.1f} m): {why}"
                                + (f" after {row['steps']} steps" if row.get("steps") else ""))
    for name in pending:
        lines.append(f"| {name} | not run | - | - | - | - | - | - | - | - |")
    lines += ["", "## Failures", ""] + (failures or ["None."]) + [""]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--data", default=None, help="folder of MovingAI .map and .scen files")
    p.add_argument("--maps", nargs="*", default=None, help="only these map stems (default: every map)")
    p.add_argument("--limit", type=int, default=20)
    p.add_argument("--min-optimal", type=float, default=20.0)
    p.add_argument("--budget-expansions", type=int, default=20000)
    p.add_argument("--jobs", type=int, default=1)
    p.add_argument("--memory-limit-gb", type=float, default=6.0, help="address-space limit per map (0: none)")
    p.add_argument("--timeout-s", type=float, default=None, help="stop a map's runner after this long")
    p.add_argument("--out", default=str(ROOT / "results" / "scenarios.md"))
    p.add_argument("--runs", default=str(ROOT / "runs" / "scenario-set"))
    args = p.parse_args(argv)
    data = _data_dir(args.data)
    maps = sorted((m for m in data.glob("*.map") if _scen_for(m)), key=lambda m: (_map_cells(m), m.name))
    if args.maps:
        maps = [m for m in maps if m.stem in args.maps]
    if not maps:
        print(f"no MovingAI map with a scenario file in {data}", file=sys.stderr)
        return 2
    started = time.strftime("%Y-%m-%d %H:%M %Z")
    results: list[dict[str, Any]] = []
    for i, m in enumerate(maps):
        print(f"[{i + 1}/{len(maps)}] {m.name} ...", flush=True)
        r = run_map(m, _scen_for(m), args)  # type: ignore[arg-type]
        results.append(r)
        s = r["summary"]
        print(f"    {s.get('reached', 0)}/{s.get('finished', 0)} reached, median ratio {s.get('median_ratio')}, "
              f"worst {s.get('max_ratio')}, {r['wall_s']:.0f} s, {r['peak_rss_mb']:.0f} MB"
              + (f"; {r['cause']}" if r["cause"] else ""), flush=True)
        write_text_atomic(Path(args.out), table(results, [x.name for x in maps[i + 1:]], args, started))
    return 0


if __name__ == "__main__":
    sys.exit(main())
