"""What every section of the write-up shares: the section record, Markdown tables and the measures they quote."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from bipedsim.experiments.paper.runs import Report
from bipedsim.experiments.paper.stats import Comparison, spread


@dataclass(frozen=True)
class Section:
    """One section of the README.

    Attributes:
        title: the section heading (without ``## ``).
        lines: its Markdown lines.
        headline: its row of the headline table (experiment, paper, ours, verdict), or None for none.
        verdicts: the comparisons its verdicts come from (the verdicts table).
        data: the per-seed values its tables and verdicts come from (``measures.json``), JSON-ready.
    """

    title: str
    lines: list[str]
    headline: list[Any] | None = None
    verdicts: list[Comparison] = field(default_factory=list)
    data: dict[str, Any] = field(default_factory=dict)


def length_if_reached(rep: Report | None) -> float | None:
    """The walked length of a run that reached its goal [m], else None."""
    return float(rep["path_length_m"]) if rep is not None and rep["reached_goal"] else None


def per_seed(reps: Sequence[Report | None], f: Callable[[Report], float | None]) -> list[float | None]:
    """``f`` of every seed's report (None where the run ended in an error)."""
    return [None if r is None else f(r) for r in reps]


def ratios(reps: Sequence[Report | None], yardstick_m: float | None) -> list[float | None]:
    """Walked length / ``yardstick_m`` per seed, None where the run did not reach its goal or there is no
    yardstick (``yardstick_m`` None: an admissible search that hit its cap gives no optimum)."""
    if yardstick_m is None:
        return [None] * len(reps)
    return [None if (q := length_if_reached(r)) is None else q / yardstick_m for r in reps]


def reached(reps: Sequence[Report | None]) -> int:
    """How many of the seeds' runs reached the goal."""
    return sum(1 for r in reps if r is not None and r["reached_goal"])


def outcomes(reps: Sequence[Report | None]) -> str:
    """``reached k/n``, with the failures counted by kind: ``reached 8/10; no_route 2``."""
    kinds: dict[str, int] = {}
    for r in reps:
        if r is None or not r["reached_goal"]:
            k = "error" if r is None else str(r["failure"])
            kinds[k] = kinds.get(k, 0) + 1
    return f"reached {reached(reps)}/{len(reps)}" + "".join(f"; {k} {n}" for k, n in sorted(kinds.items()))


def spread_text(values: Sequence[float | None], digits: int = 2) -> str:
    """:meth:`Spread.text` of ``values``."""
    return spread(values).text(digits)


def ratio(a: float | None, b: float | None) -> float:
    """``a / b``, NaN where either is missing or ``b`` is zero."""
    return a / b if a is not None and b else math.nan


def planning_ms(rep: Report) -> float:
    """Median cost-to-go + median footstep time per cycle [ms]."""
    t = rep["timing_ms"]
    return float(t["costtogo"]["median"] + t["footstep"]["median"])


def fmt(v: Any, digits: int = 2) -> str:
    """A table cell: ``-`` for None and NaN, yes/no for booleans, ``digits`` decimals for floats."""
    if v is None:
        return "-"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        return "-" if math.isnan(v) else f"{v:.{digits}f}"
    return str(v)


def xy_text(xy: Sequence[float]) -> str:
    """A position as ``(x, y)`` with one decimal [m]."""
    return f"({float(xy[0]):.1f}, {float(xy[1]):.1f})"


def table(header: list[str], rows: list[list[Any]]) -> list[str]:
    """A Markdown table (cells through :func:`fmt`) and a blank line."""
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(fmt(c) for c in r) + " |" for r in rows]
    return [*out, ""]


def outcome(rep: Report | None) -> str:
    """``reached``, ``failed (<failure>)`` or ``error`` (no report)."""
    if rep is None:
        return "error"
    return "reached" if rep["reached_goal"] else f"failed ({rep['failure']})"


def edges_text(edges: list[list[str]]) -> str:
    """Graph edges as ``u-v, u-v``."""
    return ", ".join("-".join(e) for e in edges)
