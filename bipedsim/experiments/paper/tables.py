"""What every section of the write-up shares: the section record, Markdown tables and the measures they quote."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from bipedsim.experiments.paper.runs import Report


@dataclass(frozen=True)
class Section:
    """One section of the README.

    Attributes:
        title: the section heading (without ``## ``).
        lines: its Markdown lines.
        headline: its row of the headline table (experiment, paper, ours, verdict), or None for none.
    """

    title: str
    lines: list[str]
    headline: list[Any] | None = None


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
