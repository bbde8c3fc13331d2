"""The bundled IPC temporal benchmarks (the quick part of verification/domains.py).

Every bundled IPC problem loads, plans with its default planner (and, where
that planner cannot, with another one, for the reason the domain's row of
verification/domains.py gives), the plan passes our validator and
unified-planning's alike, and the fast evaluator equals exact inference on the
plan's order.
"""

from __future__ import annotations

import re

import pytest

from olisipo_pgm.data import IPC_DOMAINS, bundled, bundled_names
from olisipo_pgm.evaluator import evaluate_order
from olisipo_pgm.exact import evaluate_exact
from olisipo_pgm.model import load_model
from olisipo_pgm.pddl import load_problem
from olisipo_pgm.planning import check_timed_happenings, installed_planners, make_planner, up_verdict
from olisipo_pgm.planning.up_engine import _engine_limit

IPC = [n for n in bundled_names() if n.startswith("ipc/")]


def test_every_ipc_domain_is_bundled_with_two_problems_and_their_models():
    assert len(IPC_DOMAINS) >= 5
    for dom in IPC_DOMAINS:
        for p in ("p01", "p02"):
            b = bundled(f"ipc/{dom}/{p}")
            assert b.domain.is_file() and b.problem.is_file() and b.model is not None and b.model.is_file()


@pytest.fixture(scope="module")
def loaded():
    return {}


@pytest.mark.parametrize("name", IPC)
def test_ipc_problem_loads_with_its_model(name, loaded):
    b = bundled(name)
    problem = load_problem(*b.pddl_paths())
    model = load_model(b.model, problem)
    assert problem.actions and problem.goal
    loaded[name] = (problem, model)


# floortile p01 (3.5 s, a 24-step plan) in the slow tier, the other p01 problems in the fast one
@pytest.mark.parametrize("name", [pytest.param(n, marks=pytest.mark.slow) if n == "ipc/floortile/p01" else n
                                  for n in IPC if n.endswith("/p01")])
def test_ipc_problem_plans_and_fast_equals_exact(name, loaded):
    b = bundled(name)
    if b.planner not in installed_planners():
        pytest.skip(f"{b.planner} is not installed")
    problem, model = loaded.get(name) or (lambda p: (p, load_model(b.model, p)))(load_problem(*b.pddl_paths()))
    plan = make_planner(b.planner, timeout=60).plan(problem)
    assert plan is not None and plan.steps
    # our validator and unified-planning's agree (validate_plan asked both already)
    assert check_timed_happenings(plan.happenings(problem), problem) is None
    assert up_verdict(plan, problem) is None
    order = plan.order(problem)
    assert problem.run(order).valid
    fast = evaluate_order(problem, model, order)
    exact = evaluate_exact(problem, model, order)
    assert fast.p_success == pytest.approx(exact.p_success, abs=1e-9)
    assert fast.p_actions == pytest.approx(exact.p_actions, abs=1e-9)
    assert 0 < fast.p_success <= fast.p_actions <= 1


def test_the_default_names_the_hierarchy_tamer_does_not_read_as_written(loaded):
    name = "ipc/driverlog/p01"
    problem = loaded.get(name, (None,))[0] or load_problem(*bundled(name).pddl_paths())
    assert re.search(r"does not support type hierarchies \(.* - .*\), a limit of tamer",
                     _engine_limit("tamer", problem.up_problem, problem))
