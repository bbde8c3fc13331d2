"""The public checks fail where they should: each on a deliberately wrong evaluator or search."""

from __future__ import annotations

import dataclasses

import pytest

from olisipo_pgm.data import bundled
from olisipo_pgm.model import load_model
from olisipo_pgm.partial_order import build_plan_graph, relax
from olisipo_pgm.planning import parse_plan_text
from olisipo_pgm.search import exhaustive_search
from olisipo_pgm import testing

SF3_PLAN = ("0.0: (go_maintain_machine m1) [1.0]\n0.0: (go_maintain_machine m2) [1.0]\n"
            "0.0: (go_maintain_machine m3) [1.0]\n")


@pytest.fixture(scope="module")
def sf3case(load_bundled):
    problem = load_bundled("sf3")
    model = load_model(bundled("sf3/p1").model, problem)
    plan = parse_plan_text(SF3_PLAN, problem)
    return problem, model, plan.order(problem), relax(build_plan_graph(problem, plan))


def test_checks_pass_on_sf3(sf3case):
    problem, model, order, graph = sf3case
    testing.check_proposition_2(problem, model, order)
    testing.check_proposition_3(problem, model, order)
    testing.check_fast_equals_exact(problem, model, order, methods=["ve", "einsum"])
    assert testing.check_search_optimal(problem, model, graph).optimal


def test_a_suboptimal_search_is_caught(sf3case):
    problem, model, _, graph = sf3case
    from olisipo_pgm.search import enumerate_orders

    def worst_search(problem, model, graph, state, executing):
        # a valid order, but the worst one: a search that ranks backwards
        from olisipo_pgm.evaluator import evaluate_order

        scored = []
        for nodes in enumerate_orders(problem, graph, state, executing):
            hs = tuple(graph.happening(n) for n in nodes)
            e = evaluate_order(problem, model, hs)
            scored.append((e.p_success, e.p_actions, nodes, hs))
        p, pa, nodes, hs = min(scored)
        return dataclasses.replace(exhaustive_search(problem, model, graph), order=hs, nodes=nodes,
                                   p_success=p, p_actions=pa)

    with pytest.raises(AssertionError, match="worst_search is not optimal"):
        testing.check_search_optimal(problem, model, graph, search=worst_search)


def test_wrong_claims_and_invalid_orders_are_caught(sf3case):
    problem, model, order, graph = sf3case

    def lying(problem, model, graph, state, executing):
        r = exhaustive_search(problem, model, graph, state, executing)
        return dataclasses.replace(r, p_actions=r.p_actions / 2)

    with pytest.raises(AssertionError, match=r"lying claims P\(A\)"):
        testing.check_search_optimal(problem, model, graph, search=lying)

    def truncating(problem, model, graph, state, executing):
        r = exhaustive_search(problem, model, graph, state, executing)
        return dataclasses.replace(r, order=r.order[:-1], nodes=r.nodes[:-1])

    with pytest.raises(AssertionError, match="truncating returned an invalid order"):
        testing.check_search_optimal(problem, model, graph, search=truncating)


def test_fast_equals_exact_and_propositions_catch_a_broken_evaluator(sf3case, monkeypatch):
    problem, model, order, _ = sf3case
    import olisipo_pgm.evaluator as evaluator

    real = evaluator.evaluate_order
    monkeypatch.setattr(evaluator, "evaluate_order",
                        lambda *a, **k: evaluator.Evaluation(real(*a, **k).p_actions, 0.9))
    with pytest.raises(AssertionError, match=r"fast != exact: P\(A ∩ G\) fast 0.9"):
        testing.check_fast_equals_exact(problem, model, order, methods=["einsum"], unpruned=False)
    with pytest.raises(AssertionError, match="proposition 3 fails on the whole order"):
        testing.check_proposition_3(problem, model, order)
    monkeypatch.undo()

    class Rising(evaluator.IncrementalEvaluator):
        @property
        def p_actions(self):
            return min(1.0, 0.1 * len(self.order))

    monkeypatch.setattr(evaluator, "IncrementalEvaluator", Rising)
    with pytest.raises(AssertionError, match=r"proposition 2 fails: appending happening 1 \(.*\) raised P\(A\)"):
        testing.check_proposition_2(problem, model, order)
    with pytest.raises(AssertionError, match="unknown exact method"):
        testing.check_fast_equals_exact(problem, model, order, methods=["nope"])
