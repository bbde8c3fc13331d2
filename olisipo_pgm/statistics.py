"""The statistics of an experiment: Wilson intervals, Table 1's improvement interval, M1-M3 of outcomes.

* M1, the success rate with its Wilson score interval (paper Eq. 4, z = 1.9599);
* M2, replans on successful trials (mean and distribution);
* M3, happenings dispatched on successful and on failed trials (mean and distribution);
* the improvement interval of Table 1, ``[lo_O - hi_E, hi_O - lo_E]`` (the
  difference of the two Wilson intervals, the paper's own formula, which
  reproduces ``data/results/table1_derived.csv``).

Pure functions of counts: :mod:`olisipo_pgm.experiment`, :mod:`olisipo_pgm.fit`
and :mod:`olisipo_pgm.report` import them.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any


__all__ = ["Z_PAPER", "wilson_interval", "improvement_interval", "mcnemar_p", "DispatcherSummary", "summarise_outcomes"]


#: z of the paper's Wilson intervals (Eq. 4).
Z_PAPER = 1.9599




def wilson_interval(successes: int, trials: int, z: float = Z_PAPER) -> tuple[float, float]:
    """Return the Wilson score interval of a binomial proportion (paper Eq. 4).

    Parameters
    ----------
    successes, trials : int
    z : float
        Normal quantile; the paper uses 1.9599.

    Returns
    -------
    (float, float)
        ``center ± halfwidth`` with ``center = (p + z²/2n) / (1 + z²/n)`` and
        ``halfwidth = z / (1 + z²/n) * sqrt(p(1-p)/n + z²/4n²)``; ``(nan, nan)`` for no trials.

    Examples
    --------
    >>> lo, hi = wilson_interval(250, 2000)       # SF3 p1, Esterel, in the paper
    >>> round((lo + hi) / 2, 4), round((hi - lo) / 2, 4)
    (0.1257, 0.0145)
    """
    if trials <= 0:
        return (math.nan, math.nan)
    n = trials
    p = successes / n
    z2 = z * z
    denom = 1.0 + z2 / n
    center = (p + z2 / (2 * n)) / denom
    half = z / denom * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n))
    # At k = 0 and k = n the bounds are exactly 0 and 1 (centre and half-width cancel); say so
    # rather than leave the round-off (1e-19, 0.9999999999999998), which a coverage check would miss.
    lo = 0.0 if successes == 0 else max(0.0, center - half)
    hi = 1.0 if successes == trials else min(1.0, center + half)
    return (lo, hi)


def improvement_interval(olisipo: tuple[float, float], baseline: tuple[float, float]) -> tuple[float, float]:
    """Return Table 1's improvement interval: the difference of two Wilson intervals.

    ``[lo_O - hi_E, hi_O - lo_E]``, as the paper computes it.

    >>> lo, hi = improvement_interval(wilson_interval(459, 2000), wilson_interval(250, 2000))
    >>> round(lo, 4), round(hi, 4)                  # SF3 p1 in Table 1
    (0.0714, 0.1372)
    """
    return (olisipo[0] - baseline[1], olisipo[1] - baseline[0])




def mcnemar_p(b: int, c: int) -> float:
    """The exact two-sided McNemar p-value of ``b`` and ``c`` discordant pairs (binomial, p = 1/2).

    For two dispatchers run on the same trial streams (common random numbers): ``b``
    trials only the first wins, ``c`` only the second.

    >>> mcnemar_p(0, 0), round(mcnemar_p(10, 2), 4)
    (1.0, 0.0386)
    """
    n = b + c
    if n == 0:
        return 1.0
    k = min(b, c)
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2.0 ** n
    return min(1.0, 2.0 * tail)


def _mean(xs: Sequence[int]) -> float | None:
    return float(sum(xs) / len(xs)) if xs else None


@dataclass(frozen=True, slots=True)
class DispatcherSummary:
    """M1-M3 of one dispatcher on one problem."""

    trials: int
    successes: int
    wilson: tuple[float, float]
    mean_replans_success: float | None
    mean_happenings_success: float | None
    mean_happenings_failure: float | None
    replans_success: Mapping[int, int] = field(default_factory=dict)      # value -> count
    happenings_success: Mapping[int, int] = field(default_factory=dict)
    happenings_failure: Mapping[int, int] = field(default_factory=dict)

    @property
    def rate(self) -> float:
        return self.successes / self.trials if self.trials else math.nan

    def to_json(self) -> dict[str, Any]:
        return {"trials": self.trials, "successes": self.successes, "wilson": list(self.wilson),
                "mean_replans_success": self.mean_replans_success,
                "mean_happenings_success": self.mean_happenings_success,
                "mean_happenings_failure": self.mean_happenings_failure,
                "replans_success": {str(k): v for k, v in sorted(self.replans_success.items())},
                "happenings_success": {str(k): v for k, v in sorted(self.happenings_success.items())},
                "happenings_failure": {str(k): v for k, v in sorted(self.happenings_failure.items())}}


def summarise_outcomes(rows: Iterable[tuple[bool, int, int]], z: float = Z_PAPER) -> DispatcherSummary:
    """Summarise ``(success, replans, happenings)`` triples (ours or the paper's raw trials)."""
    rows = list(rows)
    succ = [r for r in rows if r[0]]
    fail = [r for r in rows if not r[0]]
    return DispatcherSummary(
        trials=len(rows), successes=len(succ), wilson=wilson_interval(len(succ), len(rows), z),
        mean_replans_success=_mean([r[1] for r in succ]),
        mean_happenings_success=_mean([r[2] for r in succ]),
        mean_happenings_failure=_mean([r[2] for r in fail]),
        replans_success=dict(Counter(r[1] for r in succ)),
        happenings_success=dict(Counter(r[2] for r in succ)),
        happenings_failure=dict(Counter(r[2] for r in fail)))
