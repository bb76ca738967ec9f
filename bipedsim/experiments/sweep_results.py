"""Sweep outputs from the per-run records: the results table, the summary and one plot per varied setting.

A record (``DIR/runs/<id>.json``) holds ``run_id``, ``world``, ``seed``, ``varied`` (setting -> value),
``status`` (``done`` or ``error``), ``error``, ``attempts``, ``engine`` and ``report`` (the run report dict,
None for an error).
"""

from __future__ import annotations

import csv
import io
import json
import logging
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from bipedsim.atomic import atomic_path, write_text_atomic
from bipedsim.execution.report import ReportSummary

log = logging.getLogger(__name__)

TIMING_PARTS = ("sense", "costtogo", "footstep", "cycle")
RESULT_COLUMNS = ("status", "reached_goal", "failure", "steps", "path_length_m", "replans", "expansions",
                  *(f"{p}_ms_median" for p in TIMING_PARTS), "wall_time_s", "attempts", "error")


def columns(varied: Sequence[str]) -> list[str]:
    """The results table's columns for a sweep varying ``varied``."""
    return ["run_id", "world", "seed", *varied, *RESULT_COLUMNS]


def cell(value: Any) -> str:
    """A value as written in the table: strings as they are, everything else as JSON."""
    if value is None:
        return ""
    return value if isinstance(value, str) else json.dumps(value)


def row(record: dict[str, Any], varied: Sequence[str]) -> dict[str, str]:
    """The table row of one record."""
    rep = ReportSummary.from_dict(record.get("report"))
    out: dict[str, Any] = {"run_id": record["run_id"], "world": record["world"], "seed": record["seed"]}
    out.update({k: record["varied"].get(k) for k in varied})
    out.update({"status": record["status"], "attempts": record["attempts"], "error": record.get("error")})
    for k in ("reached_goal", "failure", "steps", "path_length_m", "replans", "expansions", "wall_time_s"):
        out[k] = rep.value(k)
    for p in TIMING_PARTS:
        out[f"{p}_ms_median"] = rep.timing_stat_ms(p)
    return {k: cell(v) for k, v in out.items()}


def csv_text(rows: Sequence[dict[str, str]], cols: Sequence[str], header: bool = True) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(cols), lineterminator="\n")
    if header:
        w.writeheader()
    w.writerows(rows)
    return buf.getvalue()


def write_table(path: Path, records: Sequence[dict[str, Any]], varied: Sequence[str]) -> list[Path]:
    """Write ``results.csv`` atomically (and ``results.parquet`` when pyarrow is installed)."""
    cols = columns(varied)
    rows = [row(r, varied) for r in records]
    write_text_atomic(path, csv_text(rows, cols))
    written = [path]
    try:
        import pyarrow as pa  # type: ignore[import-not-found]
        import pyarrow.parquet as pq  # type: ignore[import-not-found]
    except ImportError:
        return written
    target = path.with_suffix(".parquet")
    with atomic_path(target) as tmp:
        pq.write_table(pa.table({c: [r[c] for r in rows] for c in cols}), tmp)
    written.append(target)
    return written


def append_row(path: Path, record: dict[str, Any], varied: Sequence[str]) -> None:
    """Append one record's row to ``results.csv`` (the header first when the file is new)."""
    cols = columns(varied)
    new = not path.exists() or path.stat().st_size == 0
    with path.open("a", encoding="utf-8") as f:
        f.write(csv_text([row(record, varied)], cols, header=new))
        f.flush()


def _stats(records: Sequence[dict[str, Any]]) -> dict[str, float | int]:
    done = [ReportSummary.from_dict(r["report"]) for r in records if r["status"] == "done"]

    def mean(values: list[float | None]) -> float:
        known = [v for v in values if v is not None]
        return sum(known) / len(known) if known else float("nan")

    return {"runs": len(records), "errors": len(records) - len(done),
            "success": mean([1.0 if d.reached_goal else 0.0 for d in done]),
            "steps": mean([d.steps for d in done]), "path_m": mean([d.path_length_m for d in done]),
            "replans": mean([d.replans for d in done]),
            "footstep_ms": mean([d.timing_stat_ms("footstep") for d in done]),
            "cycle_ms": mean([d.timing_stat_ms("cycle") for d in done])}


def _groups(records: Sequence[dict[str, Any]], label: Any) -> dict[str, list[dict[str, Any]]]:
    out: dict[str, list[dict[str, Any]]] = {}
    for r in records:
        out.setdefault(cell(label(r)), []).append(r)
    return out


def _table(title: str, groups: dict[str, list[dict[str, Any]]]) -> list[str]:
    lines = [f"### {title}", "",
             "| value | runs | errors | success rate | mean steps | mean path [m] | mean replans | "
             "mean footstep median [ms] | mean cycle median [ms] |", "|---|---|---|---|---|---|---|---|---|"]
    for value, rs in groups.items():
        s = _stats(rs)
        lines.append(f"| {value} | {s['runs']} | {s['errors']} | {s['success']:.0%} | {s['steps']:.1f} | "
                     f"{s['path_m']:.2f} | {s['replans']:.2f} | {s['footstep_ms']:.1f} | {s['cycle_ms']:.1f} |")
    return [*lines, ""]


def summary_markdown(name: str, records: Sequence[dict[str, Any]], varied: Sequence[str]) -> str:
    """Grouped means and success rates: overall, per world and per varied setting."""
    s = _stats(records)
    lines = [f"# Sweep {name}", "",
             f"{s['runs']} runs, {s['errors']} errors, success rate {s['success']:.0%} "
             f"(means over finished runs; timing is wall-clock).", ""]
    lines += _table("world", _groups(records, lambda r: r["world"]))
    for key in varied:
        lines += _table(key, _groups(records, lambda r, k=key: r["varied"].get(k)))
    return "\n".join(lines)


def write_plots(directory: Path, records: Sequence[dict[str, Any]], varied: Sequence[str]) -> list[Path]:
    """One PNG per varied setting: success rate, mean path length and mean cycle time per value and world."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = []
    worlds = list(_groups(records, lambda r: r["world"]))
    panels = (("success", "success rate"), ("path_m", "mean path length [m]"),
              ("cycle_ms", "mean cycle median [ms]"))
    for key in varied:
        values = list(_groups(records, lambda r, k=key: r["varied"].get(k)))
        fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.4), constrained_layout=True)
        width = 0.8 / max(len(worlds), 1)
        for j, world in enumerate(worlds):
            by_value = _groups([r for r in records if r["world"] == world], lambda r, k=key: r["varied"].get(k))
            stats = [_stats(by_value[v]) if v in by_value else None for v in values]
            for ax, (stat, _) in zip(axes, panels, strict=True):
                ys = [s[stat] if s is not None else float("nan") for s in stats]
                ax.bar([i + (j - (len(worlds) - 1) / 2) * width for i in range(len(values))], ys, width,
                       label=world)
        for ax, (_, ylabel) in zip(axes, panels, strict=True):
            ax.set_xticks(range(len(values)), values)
            ax.set_xlabel(key)
            ax.set_ylabel(ylabel)
        axes[0].set_ylim(0, 1.05)
        axes[0].legend(fontsize=8)
        target = directory / f"plot_{key.replace('.', '_')}.png"
        with atomic_path(target) as tmp:
            fig.savefig(tmp, dpi=100, format="png")
        plt.close(fig)
        out.append(target)
    return out
