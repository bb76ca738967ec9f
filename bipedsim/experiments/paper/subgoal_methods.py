"""Section 3.2 of the paper: subgoal rules ``vertex`` vs ``carrot`` on the setups of Figs. 7-9 (no figure)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from bipedsim.experiments.paper import fig7_office, fig8_linking, fig9_cluttered
from bipedsim.experiments.paper.runs import PaperRuns, Reports
from bipedsim.experiments.paper.tables import Section, fmt, outcome, planning_ms, ratio, table
from bipedsim.planning.full_knowledge import FullKnowledgePlan

METHODS = ("vertex", "carrot")


def section(runs: PaperRuns, reps: Reports, fk_dense: FullKnowledgePlan, fk_sparse: dict[int, FullKnowledgePlan],
            fk_cluttered: FullKnowledgePlan) -> Section:
    """Section 7 of the write-up, from the runs of Figs. 7-9 and their weight-1 full-knowledge plans."""
    setups: list[tuple[str, str, str, FullKnowledgePlan]] = [
        ("office dense", fig7_office.VERTEX_RUN, fig7_office.CARROT_RUN, fk_dense)]
    for i, (label, _, _) in enumerate(fig8_linking.sparse_pairs(runs.quick)):
        setups.append((f"office sparse {label}", fig8_linking.run_key(i, "geodesic"),
                       fig8_linking.run_key(i, "carrot"), fk_sparse[i]))
    setups.append(("cluttered", fig9_cluttered.VERTEX_RUN, fig9_cluttered.CARROT_RUN, fk_cluttered))
    rows: list[list[Any]] = []
    agg: dict[str, dict[str, list[float]]] = {m: {"ratio": [], "ms": [], "fail": []} for m in METHODS}
    for label, kv, kc, fk in setups:
        for method, key in (("vertex", kv), ("carrot", kc)):
            r = reps[key]
            q = ratio(r["path_length_m"] if r and r["reached_goal"] else None, fk.plan.path_length_m)
            rows.append([label, method, outcome(r), r["steps"] if r else None, q,
                         r["timing_ms"]["costtogo"]["median"] if r else None,
                         r["timing_ms"]["footstep"]["median"] if r else None,
                         r["timing_ms"]["footstep"]["p95"] if r else None])
            agg[method]["ratio"].append(q)
            agg[method]["ms"].append(planning_ms(r) if r else math.nan)
            agg[method]["fail"].append(0.0 if r and r["reached_goal"] else 1.0)
    summary = {m: (float(np.nanmedian(a["ratio"])) if not all(math.isnan(x) for x in a["ratio"]) else math.nan,
                   float(np.nanmedian(a["ms"])), int(sum(a["fail"]))) for m, a in agg.items()}
    lines = ["Section 3.2 of the paper offers both subgoal rules without comparing them. Same setups as sections "
             "2-4 (floor-path linking, the default); ratio = executed / full-knowledge (weight 1) length.", ""]
    lines += table(["setup", "subgoal", "outcome", "steps", "length ratio", "cost-to-go median [ms]",
                    "footstep median [ms]", "footstep p95 [ms]"], rows)
    lines += table(["subgoal", "median length ratio", "median planning [ms/cycle]", "failures"],
                   [[m, v[0], v[1], f"{v[2]} of {len(setups)}"] for m, v in summary.items()])
    better = min(summary, key=lambda m: (summary[m][2], math.inf if math.isnan(summary[m][0]) else summary[m][0]))
    head = ["Subgoals vertex vs carrot", "(no figure)",
            f"median ratio {fmt(summary['vertex'][0], 3)} vs {fmt(summary['carrot'][0], 3)}, failures "
            f"{summary['vertex'][2]} vs {summary['carrot'][2]}", f"{better} better here"]
    return Section("7. Subgoal methods: vertex vs carrot (section 3.2)", lines, head)
