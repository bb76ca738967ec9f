"""Scenario-runner outputs: one ``results.csv`` row per scenario and the ``summary.json`` over them.

``results.csv`` is rewritten atomically after every finished scenario, so an interrupted or killed runner
leaves a complete table of the scenarios finished so far, which the next run into the same folder keeps.
"""

from __future__ import annotations

import csv
import io
import logging
import math
import statistics
from collections import Counter
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from bipedsim.atomic import write_json_atomic, write_text_atomic
from bipedsim.execution.report import ReportSummary

log = logging.getLogger(__name__)

COLUMNS = ("run_id", "line", "bucket", "start_cell", "goal_cell", "optimal_m", "status", "reached_goal",
           "failure", "path_length_m", "ratio", "steps", "replans", "costtogo_ms_median", "footstep_ms_median",
           "footstep_ms_p95", "cycle_ms_median", "wall_time_s", "error")


def result_row(scenario: dict[str, Any], report: dict[str, Any] | None, error: str | None) -> dict[str, str]:
    """The table row of one scenario.

    Args:
        scenario: ``run_id``, ``line``, ``bucket``, ``start_cell`` and ``goal_cell`` (column, row) and
            ``optimal_m`` (the benchmark's optimal length x cell size).
        report: the run report dict, None when the run failed with ``error``.
        error: what went wrong when there is no report.
    """
    out: dict[str, Any] = {k: scenario[k] for k in ("run_id", "line", "bucket", "optimal_m")}
    out["start_cell"] = "{} {}".format(*scenario["start_cell"])
    out["goal_cell"] = "{} {}".format(*scenario["goal_cell"])
    out["status"] = "done" if error is None else "error"
    out["error"] = error
    rep = ReportSummary.from_dict(report)
    for k in ("reached_goal", "failure", "path_length_m", "steps", "replans", "wall_time_s"):
        out[k] = rep.value(k)
    if rep.path_length_m is not None and scenario["optimal_m"] > 0:
        out["ratio"] = round(rep.path_length_m / scenario["optimal_m"], 4)
    out["costtogo_ms_median"] = rep.timing_stat_ms("costtogo")
    out["footstep_ms_median"] = rep.timing_stat_ms("footstep")
    out["footstep_ms_p95"] = rep.timing_stat_ms("footstep", "p95")
    out["cycle_ms_median"] = rep.timing_stat_ms("cycle")
    return {k: _cell(out.get(k)) for k in COLUMNS}


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    return str(value)


def write_rows(path: Path, rows: Sequence[dict[str, str]]) -> None:
    """Write ``results.csv`` atomically (header and every row)."""
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(COLUMNS), lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
    write_text_atomic(path, buf.getvalue())


def read_rows(path: Path) -> list[dict[str, str]]:
    """The rows of an existing ``results.csv``; none when it is missing or has other columns."""
    if not path.is_file():
        return []
    try:
        with path.open(encoding="utf-8", newline="") as f:
            reader = csv.DictReader(f)
            if tuple(reader.fieldnames or ()) != COLUMNS:
                log.warning("%s has other columns; starting a new table", path)
                return []
            return list(reader)
    except (OSError, csv.Error, UnicodeDecodeError):
        log.warning("cannot read %s; starting a new table", path)
        return []


def _floats(rows: Sequence[dict[str, str]], key: str) -> list[float]:
    return [float(r[key]) for r in rows if r.get(key)]


def _median(values: list[float]) -> float | None:
    return round(statistics.median(values), 4) if values else None


def summary(rows: Sequence[dict[str, str]], total: int, info: dict[str, Any]) -> dict[str, Any]:
    """Success rate, median ratio to optimal and median costs over the finished rows.

    Args:
        rows: the table rows so far.
        total: scenarios selected for this table.
        info: fields copied to the top of the summary (map, scenario file, cell size, options).
    """
    done = [r for r in rows if r["status"] == "done"]
    reached = [r for r in done if r["reached_goal"] == "true"]
    out = dict(info)
    out.update({
        "scenarios": total, "finished": len(rows), "errors": len(rows) - len(done), "reached": len(reached),
        "success_rate": round(len(reached) / len(rows), 4) if rows else None,
        "median_ratio": _median(_floats(reached, "ratio")),
        "max_ratio": max(_floats(reached, "ratio"), default=None),
        "median_steps": _median(_floats(reached, "steps")),
        "median_replans": _median(_floats(done, "replans")),
        "median_footstep_ms": _median(_floats(done, "footstep_ms_median")),
        "median_costtogo_ms": _median(_floats(done, "costtogo_ms_median")),
        "median_cycle_ms": _median(_floats(done, "cycle_ms_median")),
        "failures": dict(Counter(r["failure"] or "error" for r in rows if r["reached_goal"] != "true")),
    })
    return out


def summary_line(s: dict[str, Any]) -> str:
    """One line: finished, success rate and median ratio to optimal."""
    rate = s["success_rate"]
    ratio = s["median_ratio"]
    text = (f"{s['map']}: {s['reached']}/{s['finished']} reached "
            f"({'-' if rate is None else f'{rate:.0%}'}), median ratio to optimal "
            f"{'-' if ratio is None else f'{ratio:.3f}'}")
    if s["finished"] < s["scenarios"]:
        text += f" ({s['scenarios'] - s['finished']} of {s['scenarios']} not run)"
    if s["failures"]:
        text += "; failures: " + ", ".join(f"{k} {v}" for k, v in sorted(s["failures"].items()))
    return text


def write_summary(path: Path, s: dict[str, Any]) -> None:
    """Write ``summary.json`` atomically (NaN-free: missing medians are null)."""
    clean = {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in s.items()}
    write_json_atomic(path, clean)
