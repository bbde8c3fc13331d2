"""How a user property-tests with olisipo_pgm: only the public API, as in the README.

Copy this file into your own suite and replace the bundled problem with yours,
or ``pgen`` with your own search function.
"""

import pytest
from hypothesis import given, settings

from olisipo_pgm.data import bundled
from olisipo_pgm.model import load_model
from olisipo_pgm.partial_order import build_plan_graph, relax
from olisipo_pgm.pddl import load_problem
from olisipo_pgm.planning import parse_plan_text
from olisipo_pgm.search import pgen
from olisipo_pgm.testing import (cases, check_fast_equals_exact, check_proposition_2, check_proposition_3,
                                 check_search_optimal, search_cases)


@settings(max_examples=30)
@given(cases(max_length=5))
def test_propositions_on_random_problems(case):
    check_proposition_2(case.problem, case.model, case.order, case.belief, case.executing)
    check_proposition_3(case.problem, case.model, case.order, case.belief, case.executing)
    check_fast_equals_exact(case.problem, case.model, case.order, tol=1e-9, belief=case.belief,
                            executing=case.executing)


@settings(max_examples=30)
@given(search_cases())
def test_my_search_is_optimal_on_random_problems(case):
    check_search_optimal(case.problem, case.model, case.graph, search=pgen, state=case.state,
                         executing=case.executing)


@pytest.fixture(scope="module")
def factory():
    b = bundled("af3/p1")
    problem = load_problem(*b.pddl_paths())
    plan = parse_plan_text("0.0: (maintain_machine m1) [1.0]\n1.01: (go_to_machine m1 m2) [1.0]\n"
                           "2.02: (maintain_machine m2) [1.0]\n3.03: (go_to_machine m2 m3) [1.0]\n"
                           "4.04: (maintain_machine m3) [1.0]\n", problem)
    return problem, load_model(b.model, problem), plan


def test_checks_on_a_bundled_problem(factory):
    problem, model, plan = factory
    order = plan.order(problem)
    check_proposition_2(problem, model, order)
    check_proposition_3(problem, model, order)
    check_fast_equals_exact(problem, model, order, tol=1e-9)
    result = check_search_optimal(problem, model, relax(build_plan_graph(problem, plan)))
    assert result.p_success > 0
