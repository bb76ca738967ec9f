"""``footholds.csv``: the footholds of a run as a labelled table, one row per foot placement.

Columns: ``index`` (0-based row), ``step`` (0 for the two start feet, then the step that placed the foot),
``sim_time_s`` (simulated time at the end of that step [s]), ``side`` (``left`` or ``right``), ``x_m``,
``y_m``, ``z_m`` (the sole centre in the world frame [m]), ``yaw_rad`` (about +z from +x [rad]) and
``route_index`` (which of the report's routes the robot followed; empty for the start feet). The rows of
``report.json``'s ``footholds`` are the rows with ``step > 0``, in order.
"""

from __future__ import annotations

import csv
import io
from pathlib import Path
from typing import Any

from bipedsim.atomic import write_text_atomic
from bipedsim.errors import ReportError
from bipedsim.execution.report import RunReport, foothold_of

#: The columns of ``footholds.csv``, in order.
COLUMNS = ("index", "step", "sim_time_s", "side", "x_m", "y_m", "z_m", "yaw_rad", "route_index")


def foothold_rows(report: RunReport) -> list[dict[str, Any]]:
    """The table's rows (dicts keyed by :data:`COLUMNS`): the start feet, then every foothold stepped to."""
    rows: list[dict[str, Any]] = []
    for f in (foothold_of(r) for r in report.start_footholds):
        rows.append({"step": 0, "sim_time_s": 0.0, "foothold": f, "route_index": ""})
    stepped = [c for c in report.cycles if c.executed is not None]
    for i, row in enumerate(report.footholds):
        cycle = stepped[i] if i < len(stepped) else None
        rows.append({"step": i + 1, "sim_time_s": cycle.sim_time_s if cycle else "", "foothold": foothold_of(row),
                     "route_index": cycle.route_index if cycle else ""})
    out = []
    for index, r in enumerate(rows):
        f = r.pop("foothold")
        out.append({"index": index, "step": r["step"], "sim_time_s": r["sim_time_s"], "side": f.side,
                    "x_m": round(f.x_m, 6), "y_m": round(f.y_m, 6), "z_m": round(f.z_m, 6),
                    "yaw_rad": round(f.yaw_rad, 6), "route_index": r["route_index"]})
    return out


def write_footholds_csv(report: RunReport, path: str | Path) -> None:
    """Write ``footholds.csv`` (see the module docstring for the columns), atomically."""
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=COLUMNS, lineterminator="\n")
    writer.writeheader()
    writer.writerows(foothold_rows(report))
    write_text_atomic(path, buf.getvalue())


def read_footholds_csv(path: str | Path) -> list[dict[str, Any]]:
    """Read ``footholds.csv`` back: one dict per row, numbers as int/float (empty cells as None).

    Raises:
        ReportError: the file is missing or its header is not :data:`COLUMNS`.
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ReportError(str(p), "", "file not found") from None
    reader = csv.DictReader(io.StringIO(text))
    if tuple(reader.fieldnames or ()) != COLUMNS:
        raise ReportError(str(p), "", f"expected the columns {', '.join(COLUMNS)}")
    out = []
    for line, row in enumerate(reader, start=2):
        try:
            out.append({k: (row[k] if k == "side" else None if row[k] == "" else
                            int(row[k]) if k in ("index", "step", "route_index") else float(row[k]))
                        for k in COLUMNS})
        except ValueError:
            raise ReportError(str(p), "", f"row {line}: not a number where one is expected", line) from None
    return out
