"""Spread over seeds and verdicts computed from the data: the statistics every section of the write-up quotes.

A measure over seeds is quoted as ``median [q1-q3] (min-max, n)`` (:class:`Spread`). Two settings run on the
same seeds are compared by their paired differences (:func:`compare`): the median difference, a bootstrap 95 %
interval of it and a two-sided sign test. The verdict follows from the interval and a stated tolerance alone
(:func:`decide`), so a reader (or a test) can recompute it from the numbers printed beside it:

- ``same within X``: the whole interval lies within ``[-X, X]``;
- ``better`` / ``worse``: the whole interval lies beyond the tolerance on one side (which side is better is
  part of the comparison: lower lengths and times are better);
- ``inconclusive``: anything else (the interval straddles a tolerance bound).

A single measure against a paper's value (:func:`against`) uses the same rule on the interval of the median.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy import stats as sps

#: Bootstrap resamples and the seed of their generator (the intervals are deterministic given the data).
BOOTSTRAP_RESAMPLES = 2000
BOOTSTRAP_SEED = 0
#: Confidence level of every interval.
CONFIDENCE = 0.95


@dataclass(frozen=True)
class Spread:
    """A measure over seeds: median, quartiles, extremes, how many finite values.

    Attributes:
        n: finite values.
        median, q1, q3, lo, hi: median, first and third quartile, minimum and maximum (NaN when ``n == 0``).
    """

    n: int
    median: float
    q1: float
    q3: float
    lo: float
    hi: float

    def text(self, digits: int = 2) -> str:
        """``median [q1-q3] (min-max, n=N)``; ``-`` without values."""
        if self.n == 0:
            return "-"
        f = f"{{:.{digits}f}}"
        return (f"{f.format(self.median)} [{f.format(self.q1)}-{f.format(self.q3)}] "
                f"({f.format(self.lo)}-{f.format(self.hi)}, n={self.n})")


def finite(values: Sequence[float | None]) -> np.ndarray:
    """The finite values of ``values`` (None and NaN dropped), (n,) float64."""
    a = np.array([math.nan if v is None else float(v) for v in values], dtype=np.float64)
    return a[np.isfinite(a)]


def spread(values: Sequence[float | None]) -> Spread:
    """The :class:`Spread` of the finite values."""
    a = finite(values)
    if not len(a):
        return Spread(0, math.nan, math.nan, math.nan, math.nan, math.nan)
    q1, med, q3 = np.percentile(a, [25, 50, 75])
    return Spread(len(a), float(med), float(q1), float(q3), float(a.min()), float(a.max()))


def median_interval(values: Sequence[float]) -> tuple[float, float]:
    """Bootstrap (percentile) :data:`CONFIDENCE` interval of the median of ``values``; the value itself for one."""
    a = finite(values)
    if len(a) == 0:
        return math.nan, math.nan
    if len(a) == 1 or np.all(a == a[0]):
        return float(a[0]), float(a[0])
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    meds = np.median(a[rng.integers(0, len(a), size=(BOOTSTRAP_RESAMPLES, len(a)))], axis=1)
    alpha = (1 - CONFIDENCE) / 2
    lo, hi = np.quantile(meds, [alpha, 1 - alpha])
    return float(lo), float(hi)


def decide(lo: float, hi: float, tolerance: float, lower_is_better: bool = True) -> str:
    """The verdict of a difference whose interval is ``[lo, hi]`` (module docstring); ``no data`` for NaN."""
    if math.isnan(lo) or math.isnan(hi):
        return "no data"
    if -tolerance <= lo and hi <= tolerance:
        return f"same within {tolerance:g}"
    if hi < -tolerance:
        return "better" if lower_is_better else "worse"
    if lo > tolerance:
        return "worse" if lower_is_better else "better"
    return "inconclusive"


def sign_test_p(diffs: Sequence[float]) -> float:
    """Two-sided sign test of paired differences (zeros dropped); 1.0 when all are zero or none are given."""
    a = finite(diffs)
    pos, neg = int((a > 0).sum()), int((a < 0).sum())
    if pos + neg == 0:
        return 1.0
    return float(sps.binomtest(pos, pos + neg, 0.5).pvalue)


@dataclass(frozen=True)
class Comparison:
    """A paired comparison of a candidate setting with a reference over the same seeds.

    Attributes:
        name: what is compared (a table cell).
        measure: the measure and its unit (a table cell).
        n: seeds with a finite value in both settings.
        median_diff: median of candidate - reference.
        lo, hi: the bootstrap interval of that median.
        tolerance: differences within this are "the same" (the measure's unit).
        lower_is_better: whether a negative difference is better.
        p_sign: two-sided sign-test p-value.
        verdict: :func:`decide` of ``lo``, ``hi``, ``tolerance``.
    """

    name: str
    measure: str
    n: int
    median_diff: float
    lo: float
    hi: float
    tolerance: float
    lower_is_better: bool
    p_sign: float
    verdict: str

    def row(self) -> list[object]:
        """The comparison's row of the verdicts table (see :data:`VERDICT_HEADER`)."""
        return [self.name, self.measure, self.n, f"{self.median_diff:+.4f}", f"{self.lo:+.4f}", f"{self.hi:+.4f}",
                f"{self.tolerance:g}", "lower" if self.lower_is_better else "higher", f"{self.p_sign:.3f}",
                self.verdict]


#: The header of the verdicts table.
VERDICT_HEADER = ["comparison", "measure", "n", "median difference", "95% CI low", "95% CI high", "tolerance",
                  "better is", "sign test p", "verdict"]


def compare(name: str, measure: str, candidate: Sequence[float | None], reference: Sequence[float | None],
            tolerance: float, lower_is_better: bool = True) -> Comparison:
    """Compare two settings run on the same seeds (``candidate[i]`` and ``reference[i]`` share seed ``i``)."""
    if len(candidate) != len(reference):
        raise ValueError("paired values need the same seeds on both sides")
    c = np.array([math.nan if v is None else float(v) for v in candidate])
    r = np.array([math.nan if v is None else float(v) for v in reference])
    d = (c - r)[np.isfinite(c) & np.isfinite(r)]
    lo, hi = median_interval(list(d))
    med = float(np.median(d)) if len(d) else math.nan
    return Comparison(name, measure, len(d), med, lo, hi, tolerance, lower_is_better, sign_test_p(list(d)),
                      decide(lo, hi, tolerance, lower_is_better))


def against(name: str, measure: str, values: Sequence[float | None], target: float, tolerance: float,
            lower_is_better: bool = True) -> Comparison:
    """Compare a measure over seeds with a fixed target (a paper's value, or 1.0 for a ratio to the optimum)."""
    return compare(name, measure, list(values), [target] * len(values), tolerance, lower_is_better)
