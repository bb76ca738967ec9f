"""Raycast sensing (no figure in the paper): range, angular resolution and range noise, one at a time.

Run on the setups of Figs. 7 and 9; every other setting stays at its default.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from bipedsim.experiments.paper import fig7_office, fig9_cluttered  # noqa: E402
from bipedsim.experiments.paper.drawing import save  # noqa: E402
from bipedsim.experiments.paper.runs import PaperRuns, Report, Reports  # noqa: E402
from bipedsim.experiments.paper.tables import Section, outcome, planning_ms, ratio, table  # noqa: E402
from bipedsim.planning.full_knowledge import FullKnowledgePlan  # noqa: E402

#: The setups: world label -> the run key of its default settings.
SETUPS = {fig7_office.WORLD: fig7_office.VERTEX_RUN, fig9_cluttered.WORLD: fig9_cluttered.VERTEX_RUN}
#: Sensor variants: label, option, default value, the values tried (one setting changed from the defaults:
#: range 4 m, 1 degree, no noise). Resolutions are in degrees here, radians in the option.
SENSOR_VARIANTS: list[tuple[str, str, float, list[float]]] = [
    ("range [m]", "sensor.range_m", 4.0, [2.0, 8.0]),
    ("resolution [deg]", "sensor.resolution_rad", 1.0, [2.0, 4.0]),
    ("noise std [m]", "sensor.noise_std_m", 0.0, [0.01, 0.03]),
]


def sensor_variants(quick: bool) -> list[tuple[str, str, float, list[float]]]:
    """The variants of the experiment: one value each beside the default in the quick version."""
    return [(label, key, base, values[:1] if quick else values) for label, key, base, values in SENSOR_VARIANTS]


def _base(world: str) -> str:
    return f"sensing/{world}/base"


def _variant(world: str, key: str, value: float) -> str:
    return f"sensing/{world}/{key}={value:g}"


def add_runs(runs: PaperRuns) -> None:
    """A run per setup and changed setting; the defaults are the runs of Figs. 7 and 9 (added before)."""
    for world, base_key in SETUPS.items():
        for _, key, _, values in sensor_variants(runs.quick):
            for v in values:
                value = math.radians(v) if key == "sensor.resolution_rad" else v
                runs.run(_variant(world, key, v), world, {key: value})
        runs.alias(_base(world), base_key)


def section(out: Path, runs: PaperRuns, reps: Reports, fks: dict[str, FullKnowledgePlan]) -> Section:
    """Section 9 of the write-up and ``fig_sensing.png``; ``fks``: world label -> its weight-1 plan."""
    rows: list[list[Any]] = []
    series: dict[tuple[str, str], list[tuple[float, Report | None]]] = {}
    variants = sensor_variants(runs.quick)
    for world in SETUPS:
        fk = fks[world]
        for label, key, base, values in variants:
            pts = [(base, reps[_base(world)])] + [(v, reps[_variant(world, key, v)]) for v in values]
            series[(world, label)] = pts
            for v, r in pts:
                q = ratio(r["path_length_m"] if r and r["reached_goal"] else None, fk.plan.path_length_m)
                rows.append([world, label, f"{v:g}" + (" (default)" if v == base else ""), outcome(r), q,
                             r["replans"] if r else None, planning_ms(r) if r else None,
                             r["timing_ms"]["sense"]["median"] if r else None])
    lines = ["Raycast sensing (no figure in the paper): one sensor setting changed at a time from the defaults "
             "(4 m range, 1 degree between rays, exact ranges); setups of sections 2 and 4.", ""]
    lines += table(["world", "setting", "value", "outcome", "length ratio", "replans", "planning [ms/cycle]",
                    "sensing [ms/cycle]"], rows)
    metrics: list[tuple[str, Callable[[Report | None], float] | None]] = [
        ("success", lambda r: 1.0 if r and r["reached_goal"] else 0.0),
        ("length ratio", None),
        ("replans", lambda r: float(r["replans"]) if r else math.nan),
        ("planning [ms/cycle]", lambda r: planning_ms(r) if r else math.nan)]
    fig, axes = plt.subplots(len(metrics), len(variants), figsize=(3.6 * len(variants), 2.3 * len(metrics)),
                             squeeze=False, sharex="col")
    for j, (label, _, _, _) in enumerate(variants):
        for world, marker in zip(SETUPS, ("o-", "s-"), strict=True):
            pts = sorted(series[(world, label)], key=lambda p: p[0])
            xv = [p[0] for p in pts]
            for i, (mname, f) in enumerate(metrics):
                if f is None:
                    yv = [ratio(r["path_length_m"] if r and r["reached_goal"] else None,
                                fks[world].plan.path_length_m) for _, r in pts]
                else:
                    yv = [f(r) for _, r in pts]
                axes[i, j].plot(xv, yv, marker, label=world)
                axes[i, j].set_ylabel(mname, fontsize=8)
        axes[-1, j].set_xlabel(label)
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("Sensing: one setting varied at a time", fontsize=10)
    save(fig, out / "fig_sensing.png", dpi=85)
    fails = [r for r in rows if r[3] != "reached"]
    lines += [f"{len(fails)} of {len(rows)} runs did not reach the goal" + (
        ": " + "; ".join(f"{r[0]} {r[1]} = {r[2]} ({r[3]})" for r in fails) if fails else "") + ".", "",
        "![sensing](fig_sensing.png)", ""]
    head = ["Sensing (range, resolution, noise)", "(no figure)", f"{len(rows) - len(fails)} of {len(rows)} runs "
            "reached the goal", "robust" if not fails else "worse where settings degrade: see section 9"]
    return Section("9. Sensing", lines, head)
