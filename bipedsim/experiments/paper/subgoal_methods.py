"""Section 3.2 of the paper: subgoal rules ``vertex`` vs ``carrot`` on the setups of Figs. 7 and 9 (no figure)."""

from __future__ import annotations

from typing import Any

from bipedsim.experiments.paper import fig7_office, fig9_cluttered
from bipedsim.experiments.paper.runs import PaperRuns, Reports
from bipedsim.experiments.paper.stats import compare
from bipedsim.experiments.paper.tables import Section, outcomes, per_seed, planning_ms, ratios, spread_text, table
from bipedsim.experiments.paper.truth import optimum_m, yardstick_record
from bipedsim.planning.full_knowledge import FullKnowledgePlan

METHODS = ("vertex", "carrot")
#: Length ratios within this of each other are "the same".
RATIO_TOLERANCE = 0.02
#: Planning times within this of each other are "the same" [ms/cycle].
PLANNING_TOLERANCE_MS = 1.0


def section(runs: PaperRuns, reps: Reports, fk_dense: FullKnowledgePlan, fk_cluttered: FullKnowledgePlan) -> Section:
    """Section 7 of the write-up, from the runs of Figs. 7 and 9 and their yardsticks (the optimal plans)."""
    setups = [("office dense", fig7_office.VERTEX_RUN, fig7_office.CARROT_RUN, fk_dense),
              ("cluttered", fig9_cluttered.VERTEX_RUN, fig9_cluttered.CARROT_RUN, fk_cluttered)]
    rows: list[list[Any]] = []
    pooled: dict[str, dict[str, list[float | None]]] = {m: {"ratio": [], "ms": []} for m in METHODS}
    for label, kv, kc, fk in setups:
        for method, key in (("vertex", kv), ("carrot", kc)):
            rs = reps[key]
            q = ratios(rs, optimum_m(fk))
            ms = per_seed(rs, planning_ms)
            pooled[method]["ratio"] += q
            pooled[method]["ms"] += ms
            rows.append([label, method, outcomes(rs), spread_text(per_seed(rs, lambda r: float(r["steps"])), 0),
                         spread_text(q, 3), spread_text(ms, 1),
                         spread_text(per_seed(rs, lambda r: float(r["timing_ms"]["footstep"]["p95"])), 1)])
    v_ratio = compare("Subgoals: carrot vs vertex, same setup and seed", "length ratio", pooled["carrot"]["ratio"],
                      pooled["vertex"]["ratio"], RATIO_TOLERANCE)
    v_ms = compare("Subgoals: carrot vs vertex, same setup and seed", "planning [ms/cycle]", pooled["carrot"]["ms"],
                   pooled["vertex"]["ms"], PLANNING_TOLERANCE_MS)
    lines = ["Section 3.2 of the paper offers both subgoal rules without comparing them. Setups of sections 2 and 4 "
             f"(floor-path linking, the default), {len(runs.seeds)} seeds each; ratio = executed / optimal length.",
             ""]
    lines += table(["setup", "subgoal", "outcome", "steps", "length ratio", "planning median [ms/cycle]",
                    "footstep p95 [ms]"], rows)
    lines += [f"Carrot minus vertex over the same setup and seed: length ratio {v_ratio.median_diff:+.4f} "
              f"(95% CI {v_ratio.lo:+.4f} to {v_ratio.hi:+.4f}, sign test p {v_ratio.p_sign:.3f}): "
              f"{v_ratio.verdict}; planning {v_ms.median_diff:+.2f} ms/cycle: {v_ms.verdict}.", ""]
    head = ["Subgoals vertex vs carrot", "(no figure)",
            f"ratio vertex {spread_text(pooled['vertex']['ratio'], 3)}, carrot "
            f"{spread_text(pooled['carrot']['ratio'], 3)}",
            f"carrot vs vertex length: {v_ratio.verdict}"]
    data: dict[str, Any] = {m: pooled[m] for m in METHODS}
    data["yardsticks"] = {label: yardstick_record(fk) for label, _, _, fk in setups}
    return Section("7. Subgoal methods: vertex vs carrot (section 3.2)", lines, head, [v_ratio, v_ms], data)
