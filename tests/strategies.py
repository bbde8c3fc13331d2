"""The Hypothesis strategies of the test suite: a thin re-export of the public :mod:`olisipo_pgm.testing`."""

from olisipo_pgm.testing import (Case, SearchCase, beliefs, cases, models, orders, plan_graphs,  # noqa: F401
                                 probabilities, problems, search_cases)

__all__ = ["Case", "SearchCase", "problems", "models", "beliefs", "orders", "plan_graphs", "cases",
           "search_cases", "probabilities"]
