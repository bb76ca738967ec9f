"""Reproduction of the paper's results (Figs. 6-11, subgoal methods, scale, sensing), one module per experiment.

- :mod:`~bipedsim.experiments.paper.fig6_heuristic`: Fig. 6 (and Fig. 4), heuristic vs none on ``trap``.
- :mod:`~bipedsim.experiments.paper.fig7_office`: Fig. 7, the dense-graph corner of ``office``.
- :mod:`~bipedsim.experiments.paper.fig8_linking`: Fig. 8, the sparse-graph corner, three linking rules.
- :mod:`~bipedsim.experiments.paper.fig9_cluttered`: Fig. 9, obstacles on the graph route.
- :mod:`~bipedsim.experiments.paper.fig10_blocked`: Fig. 10, replanning after a blocked hall.
- :mod:`~bipedsim.experiments.paper.fig11_backtracking`: Fig. 11, backtracking after two blocked halls.
- :mod:`~bipedsim.experiments.paper.subgoal_methods`: vertex vs carrot subgoals (no figure).
- :mod:`~bipedsim.experiments.paper.scale`: generated halls of 10-80 m (section 5).
- :mod:`~bipedsim.experiments.paper.sensing`: sensor range, resolution and noise (no figure).

Shared: :mod:`.runs` (worlds, run specs, the sweep), :mod:`.truth` (ground truth and full-knowledge plans),
:mod:`.tables` (sections, Markdown tables, measures), :mod:`.stats` (spread over seeds, verdicts),
:mod:`.drawing` (figure pieces over :mod:`bipedsim.render`), :mod:`.blockage` (Figs. 10 and 11), :mod:`.readme`
(the write-up) and :mod:`.reproduce` (all of it in order). Figs. 1 and 4: :mod:`.fig1_terrain`,
:mod:`.fig4_heuristic`.
"""

from bipedsim.experiments.paper.fig6_heuristic import report_lines as fig6_report_lines
from bipedsim.experiments.paper.fig6_heuristic import run_fig6
from bipedsim.experiments.paper.readme import MachineInfo, write_readme
from bipedsim.experiments.paper.reproduce import plan_runs, reproduce
from bipedsim.experiments.paper.runs import BUDGET_EXPANSIONS, SEEDS, PaperRuns, run_executed, seeds
from bipedsim.experiments.paper.tables import Section

__all__ = [
    "BUDGET_EXPANSIONS", "SEEDS", "MachineInfo", "PaperRuns", "Section", "fig6_report_lines", "plan_runs",
    "reproduce", "run_executed", "run_fig6", "seeds", "write_readme",
]
