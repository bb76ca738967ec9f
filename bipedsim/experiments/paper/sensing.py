"""Raycast sensing (no figure in the paper): range, angular resolution and range noise, one at a time.

Run on the setup of Fig. 7 (:data:`N_SETUPS`); every other setting stays at its default.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from bipedsim.experiments.paper import fig7_office, fig9_cluttered  # noqa: E402
from bipedsim.experiments.paper.drawing import save  # noqa: E402
from bipedsim.experiments.paper.runs import NOISE_STD_M, PaperRuns, Reports  # noqa: E402
from bipedsim.experiments.paper.stats import compare  # noqa: E402
from bipedsim.experiments.paper.tables import (  # noqa: E402
    Section,
    outcomes,
    per_seed,
    planning_ms,
    ratios,
    reached,
    spread_text,
    table,
)
from bipedsim.experiments.paper.truth import optimum_m, yardstick_record  # noqa: E402
from bipedsim.planning.full_knowledge import FullKnowledgePlan  # noqa: E402

#: The setups: world label -> the run key of its default settings.
SETUPS = {fig7_office.WORLD: fig7_office.VERTEX_RUN, fig9_cluttered.WORLD: fig9_cluttered.VERTEX_RUN}
#: Sensor variants: label, option, the paper runs' value, the degraded value tried (one setting changed at a
#: time: range 4 m, 1 degree, the seeds' noise). Resolutions are in degrees here, radians in the option.
SENSOR_VARIANTS: list[tuple[str, str, float, list[float]]] = [
    ("range [m]", "sensor.range_m", 4.0, [2.0]),
    ("resolution [deg]", "sensor.resolution_rad", 1.0, [4.0]),
    ("noise std [m]", "sensor.noise_std_m", NOISE_STD_M, [0.03]),
]
#: Length ratios within this of each other are "the same".
RATIO_TOLERANCE = 0.05


def sensor_variants(quick: bool) -> list[tuple[str, str, float, list[float]]]:
    """The variants of the experiment (the same in the quick version)."""
    return list(SENSOR_VARIANTS)


def _base(world: str) -> str:
    return f"sensing/{world}/base"


def _variant(world: str, key: str, value: float) -> str:
    return f"sensing/{world}/{key}={value:g}"


#: How many of :data:`SETUPS` the experiment runs: the dense corner only (its office walk senses walls, doors
#: and a low box; the cluttered walk would add 30 runs of about 30 s of processor time each to the
#: reproduction, about 7 of the 30 minutes on 2 cores that the reproduction may take).
N_SETUPS = 1


def setups(quick: bool) -> dict[str, str]:
    """The setups of the experiment: the first :data:`N_SETUPS` of :data:`SETUPS` (the same in the quick
    version)."""
    return dict(list(SETUPS.items())[:N_SETUPS])


def add_runs(runs: PaperRuns) -> None:
    """A run per setup and changed setting; the defaults are the runs of Figs. 7 and 9 (added before)."""
    for world, base_key in setups(runs.quick).items():
        for _, key, _, values in sensor_variants(runs.quick):
            for v in values:
                value = math.radians(v) if key == "sensor.resolution_rad" else v
                runs.run(_variant(world, key, v), world, {key: value})
        runs.alias(_base(world), base_key)


def section(out: Path, runs: PaperRuns, reps: Reports, fks: dict[str, FullKnowledgePlan]) -> Section:
    """Section 9 of the write-up and ``fig_sensing.png``; ``fks``: world label -> its yardstick (optimal plan)."""
    rows: list[list[Any]] = []
    verdicts = []
    variants = sensor_variants(runs.quick)
    data: dict[str, Any] = {}
    n_runs = n_reached = 0
    fig, axes = plt.subplots(1, len(variants), figsize=(3.6 * len(variants), 3.2), squeeze=False)
    for world in setups(runs.quick):
        yard = optimum_m(fks[world])
        base = reps[_base(world)]
        q0 = ratios(base, yard)
        for j, (label, key, v0, values) in enumerate(variants):
            pts: list[tuple[float, list[float | None]]] = [(v0, q0)]
            for v, rs in [(v0, base)] + [(v, reps[_variant(world, key, v)]) for v in values]:
                q = ratios(rs, yard)
                if v != v0:
                    pts.append((v, q))
                    n_runs += len(rs)
                    n_reached += reached(rs)
                    c = compare(f"Sensing {world}: {label} = {v:g} vs {v0:g}", "length ratio", q, q0, RATIO_TOLERANCE)
                    verdicts.append(c)
                    data[f"{world}/{key}={v:g}"] = {"ratio": q, "base_ratio": q0, "reached": reached(rs)}
                rows.append([world, label, f"{v:g}" + (" (paper runs)" if v == v0 else ""), outcomes(rs),
                             spread_text(q, 3), spread_text(per_seed(rs, lambda r: float(r["replans"])), 0),
                             spread_text(per_seed(rs, planning_ms), 1),
                             spread_text(per_seed(rs, lambda r: float(r["timing_ms"]["sense"]["median"])), 1),
                             "-" if v == v0 else verdicts[-1].verdict])
            ax = axes[0, j]
            pos = [p[0] for p in pts]
            ax.boxplot([[x for x in p[1] if x is not None] or [math.nan] for p in pts],
                       positions=[k + (0.2 if world == fig9_cluttered.WORLD else -0.2) for k in range(len(pts))],
                       widths=0.3)
            ax.set_xticks(range(len(pts)), [f"{x:g}" for x in pos])
            ax.set_xlabel(label)
            ax.set_ylabel("length ratio" + (" (left office, right cluttered)" if len(setups(runs.quick)) > 1 else
                                            ", office"), fontsize=7)
    fig.suptitle("Sensing: one setting degraded at a time, length ratio to the optimal plan over seeds", fontsize=9)
    save(fig, out / "fig_sensing.png", dpi=85)
    lines = ["Raycast sensing (no figure in the paper): one sensor setting degraded at a time from the paper runs' "
             f"(4 m range, 1 degree between rays, range noise std {NOISE_STD_M:g} m); setups of "
             f"{' and '.join('section 2' if w == fig7_office.WORLD else 'section 4' for w in setups(runs.quick))}, "
             f"{len(runs.seeds)} seeds; the verdict compares each degraded setting with the paper runs, seed by seed.",
             ""]
    lines += table(["world", "setting", "value", "outcome", "length ratio", "replans", "planning [ms/cycle]",
                    "sensing [ms/cycle]", "verdict vs paper runs"], rows)
    lines += [f"{n_reached} of {n_runs} runs with a degraded setting reached the goal.", "",
              "![sensing](fig_sensing.png)", ""]
    worst = max(verdicts, key=lambda c: abs(c.median_diff) if math.isfinite(c.median_diff) else -1.0)
    head = ["Sensing (range, resolution, noise)", "(no figure)",
            f"{n_reached} of {n_runs} degraded runs reached the goal; largest median ratio change "
            f"{worst.median_diff:+.3f} ({worst.name.split(': ', 1)[1]})",
            "; ".join(sorted({c.verdict for c in verdicts}))]
    data.update(reached=n_reached, runs=n_runs, yardsticks={w: yardstick_record(fks[w]) for w in setups(runs.quick)})
    return Section("9. Sensing", lines, head, verdicts, data)
