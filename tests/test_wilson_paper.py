"""The Wilson intervals use the paper's z = 1.9599 (Eq. 4), pinned independently of ``Z_PAPER``.

tests/test_experiment.py derives statsmodels' alpha from ``E.Z_PAPER`` itself, so a
wrong constant (1.96, the textbook value) moved both sides and passed; the table's
figures, rounded to four places, cannot tell the two apart either.
"""

from __future__ import annotations

import pytest
from scipy.stats import norm
from statsmodels.stats.proportion import proportion_confint

from olisipo_pgm.experiment import wilson_interval

PAPER_Z = 1.9599


@pytest.mark.parametrize("k,n", [(0, 10), (3, 7), (250, 2000), (459, 2000), (1999, 2000)])
def test_the_default_z_is_the_papers(k, n):
    alpha = 2 * (1 - norm.cdf(PAPER_Z))
    lo, hi = proportion_confint(k, n, alpha=alpha, method="wilson")
    assert wilson_interval(k, n) == pytest.approx((lo, hi), abs=1e-12)
    assert wilson_interval(k, n) != pytest.approx(wilson_interval(k, n, 1.96), abs=1e-9)
