"""PGen under a budget: ``p_bound`` is an upper bound on the optimum, never the best value found so far.

A search that reported its incumbent as ``p_bound`` (0.1214 on sf3/p1 with
``max_nodes=1``, against an optimum of 0.1575) passed the rest of the suite:
these tests compare every budgeted bound with the value of an unbounded search.
"""

from __future__ import annotations

import pytest

from olisipo_pgm.data import bundled
from olisipo_pgm.model import load_model
from olisipo_pgm.partial_order import build_plan_graph, relax
from olisipo_pgm.planning import make_planner
from olisipo_pgm.search import PGen

NAMES = ("sf3/p1", "sf3/p6", "sf3/p9", "af3/p1", "af3/p5")
BUDGETS = (1, 2, 5, 10)


@pytest.fixture(scope="module")
def searchers(load_bundled):
    """``name -> (PGen, optimum of the unbounded search)``."""
    planner = make_planner("tamer")
    out = {}
    for name in NAMES:
        problem = load_bundled(name)
        model = load_model(bundled(name).model, problem)
        graph = relax(build_plan_graph(problem, planner.plan(problem)))
        pgen = PGen(problem, model, graph)
        full = pgen.search()
        assert full.optimal and full.found
        out[name] = (pgen, full)
    return out


def test_the_case_that_exposed_the_gap(searchers):
    pgen, full = searchers["sf3/p1"]
    assert full.p_success == pytest.approx(0.1575, abs=5e-5)
    # (the greedy incumbent now finds the optimum within one node: the plan's order alone is short)
    r = pgen.search(max_nodes=1, incumbent=False)
    assert not r.optimal
    assert r.p_success < full.p_success - 0.01          # the budget really stopped it short ...
    assert r.p_bound >= full.p_success - 1e-12           # ... and the bound still covers the optimum


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("max_nodes", BUDGETS)
@pytest.mark.parametrize("hints", ["plan", "none"])
def test_a_budgeted_bound_covers_the_optimum(searchers, name, max_nodes, hints):
    pgen, full = searchers[name]
    r = pgen.search(max_nodes=max_nodes, **({} if hints == "plan" else {"hints": ()}))
    assert r.p_bound is not None
    assert r.p_bound >= full.p_success - 1e-12
    assert r.p_success <= full.p_success + 1e-12
    assert r.p_bound >= r.p_success - 1e-12
    if r.optimal:
        assert r.p_success == pytest.approx(full.p_success, abs=1e-12)
        assert r.p_bound == pytest.approx(r.p_success, abs=1e-12)


@pytest.mark.parametrize("name", NAMES)
def test_a_zero_time_budget_still_bounds_the_optimum(searchers, name):
    pgen, full = searchers[name]
    r = pgen.search(budget=0.0)
    assert r.p_bound >= full.p_success - 1e-12
