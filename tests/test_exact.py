"""Exact inference: fast == exact pruned == exact unpruned, the rules preserve the probabilities,
forward sampling of the unpruned network agrees, and known answers on SF3 p1."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from olisipo_pgm.errors import InputError
from olisipo_pgm.data import bundled
from olisipo_pgm.dbn import build_dbn, build_pruned_dbn, prune, prune_barren, prune_conditions, prune_effects
from olisipo_pgm.evaluator import evaluate_order
from olisipo_pgm.exact import evaluate_dbn, evaluate_exact, joint_probability
from olisipo_pgm.model import load_model
from olisipo_pgm.pddl import Happening

from strategies import cases

H = Happening.parse
TOL = 1e-9


def _close(a, b):
    assert a.p_actions == pytest.approx(b.p_actions, abs=TOL)
    assert a.p_success == pytest.approx(b.p_success, abs=TOL)


@settings(max_examples=40)
@given(cases(max_length=5))
def test_fast_equals_exact_pruned_equals_exact_unpruned(case):
    from olisipo_pgm.dbn import release_open_actions
    from olisipo_pgm.evaluator import IncrementalEvaluator

    # docs/MODEL.md's value (actions left open carry no over-all requirement) ...
    fast = evaluate_order(case.problem, case.model, case.order, case.belief, case.executing)
    problem, model, order, executing = release_open_actions(case.problem, case.model, case.order,
                                                            case.executing)
    released = (problem, model, order, case.belief, executing)
    for dbn in (build_dbn(*released), build_pruned_dbn(*released)):
        for method in ("ve", "einsum"):
            _close(evaluate_dbn(dbn, method), fast)
    # ... and the prefix value the search prunes with, on the network of the order as given.
    ev = IncrementalEvaluator(case.problem, case.model, case.belief, case.executing)
    for h in case.order:
        ev.push(h)
    args = (case.problem, case.model, case.order, case.belief, case.executing)
    for dbn in (build_dbn(*args), build_pruned_dbn(*args)):
        got = evaluate_dbn(dbn, "einsum")
        assert got.p_actions == pytest.approx(ev.p_actions, abs=TOL)
        assert got.p_success == pytest.approx(ev.p_success(), abs=TOL)


@settings(max_examples=25)
@given(cases(max_length=4), st.sampled_from([prune_barren, prune_conditions, prune_effects]))
def test_each_rule_alone_preserves_both_probabilities(case, rule):
    dbn = build_dbn(case.problem, case.model, case.order, case.belief, case.executing)
    before = evaluate_dbn(dbn, "einsum")
    after, record = rule(dbn)
    _close(evaluate_dbn(after, "einsum"), before)
    _close(evaluate_dbn(after, "ve"), before)


@settings(max_examples=25)
@given(cases(max_length=4))
def test_direct_overall_parents_give_the_same_numbers(case):
    args = (case.problem, case.model, case.order, case.belief, case.executing)
    chain = evaluate_dbn(build_dbn(*args, overall="chain"), "einsum")
    direct = evaluate_dbn(build_dbn(*args, overall="direct"), "ve")
    _close(chain, direct)


@pytest.fixture(scope="module")
def sf3p1(sf3):
    return sf3, load_model(bundled("sf3/p1").model, sf3)


def _sequential():
    return [H(f"start (go_maintain_machine m{i})") for i in (1, 2, 3)] + \
           [H(f"end (go_maintain_machine m{i})") for i in (1, 2, 3)]


def test_sf3_p1_known_answer_exact(sf3p1):
    """The order start m1..m3, end m1..m3 worked out by hand (see test_evaluator for the derivation):
    P(A) = 0.75^3 0.98^3 0.94^4 0.92^5, and maintained(mi) set with 0.85 at layer 3+i then
    drifting (appear = disappear = m_i) for 3 - i layers."""
    problem, model = sf3p1
    p_a = 0.75 ** 3 * 0.98 ** 3 * 0.94 ** 4 * 0.92 ** 5
    p_goal = 1.0
    for i, m in ((1, 0.01), (2, 0.02), (3, 0.03)):
        stay = 0.5 + 0.5 * (1 - 2 * m) ** (3 - i)
        p_goal *= 0.85 * stay + 0.15 * (1 - stay)
    for pruned in (False, True):
        for method in ("ve", "einsum"):
            got = evaluate_exact(problem, model, _sequential(), pruned=pruned, method=method)
            assert got.p_actions == pytest.approx(p_a, abs=1e-12)
            assert got.p_success == pytest.approx(p_a * p_goal, abs=1e-12)
            assert got.pruned is pruned
    small = evaluate_exact(problem, model, _sequential(), pruned=True)
    big = evaluate_exact(problem, model, _sequential(), pruned=False)
    assert small.nodes < big.nodes


def test_impossible_evidence_is_zero_not_normalised(sf3p1):
    """A start whose condition is surely false: pgmpy would normalise a conditional query; we get 0."""
    problem, model = sf3p1
    belief = {"(machine_is_working m1)": 0.0}
    order = [H("start (go_maintain_machine m1)")]
    for pruned in (False, True):
        got = evaluate_exact(problem, model, order, belief, pruned=pruned)
        assert got.p_actions == 0.0 and got.p_success == 0.0


def test_joint_probability_of_single_facts(sf3p1):
    problem, model = sf3p1
    dbn = build_dbn(problem, model, [])
    assert joint_probability(dbn, {"(machine_is_working m1)@0": 1}) == pytest.approx(1.0)
    assert joint_probability(dbn, {"(machine_is_working m1)@0": 0}, "einsum") == pytest.approx(0.0)
    with pytest.raises(InputError, match="not in the network"):
        joint_probability(dbn, {"(nothing)@0": 1})
    with pytest.raises(InputError, match="unknown exact method"):
        evaluate_dbn(dbn, "guess")


def test_af3_plan_order_three_ways(af3):
    """A real AF3 order: go to m1 … maintain each machine (delete effects of robot_at at start)."""
    model = load_model(bundled("af3/p1").model, af3)
    steps = ["(go_to_machine m1 m2)", "(maintain_machine m2)", "(go_to_machine m2 m3)",
             "(maintain_machine m3)"]
    order = []
    for a in steps:
        order += [H("start " + a), H("end " + a)]
    belief = {"(robot_at m1)": 1.0}
    fast = evaluate_order(af3, model, order, belief)
    assert 0 < fast.p_success < fast.p_actions < 1
    for pruned in (False, True):
        _close(evaluate_exact(af3, model, order, belief, pruned=pruned), fast)
        _close(evaluate_exact(af3, model, order, belief, pruned=pruned, method="einsum"), fast)


def _wilson(k, n, z=3.2905):   # 99.9 %
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return c - h, c + h


def _sampled(dbn, n, seed):
    from pgmpy.sampling import BayesianModelSampling

    from olisipo_pgm.dbn import import_pgmpy

    import_pgmpy()
    df = BayesianModelSampling(dbn.network).forward_sample(size=n, seed=seed, show_progress=False)
    ok = np.ones(n, dtype=bool)
    for node, v in dbn.evidence.items():
        ok &= df[node].to_numpy().astype(int) == v
    goal = ok & (df[dbn.goal].to_numpy().astype(int) == 1)
    return int(ok.sum()), int(goal.sum())


@pytest.mark.slow
def test_forward_sampling_of_the_unpruned_network(sf3p1, af3):
    problem, model = sf3p1
    cases_ = [(problem, model, _sequential(), None)]
    amodel = load_model(bundled("af3/p2").model, af3)
    order = [H("start (go_to_machine m1 m2)"), H("end (go_to_machine m1 m2)"),
             H("start (maintain_machine m2)"), H("end (maintain_machine m2)")]
    cases_.append((af3, amodel, order, {"(robot_at m1)": 1.0}))
    n = 10000
    for seed, (p, m, o, b) in enumerate(cases_):
        dbn = build_dbn(p, m, o, b)
        exact = evaluate_dbn(dbn)
        k_a, k_g = _sampled(dbn, n, seed)
        lo, hi = _wilson(k_a, n)
        assert lo <= exact.p_actions <= hi, (k_a / n, exact.p_actions)
        lo, hi = _wilson(k_g, n)
        assert lo <= exact.p_success <= hi, (k_g / n, exact.p_success)


def test_prune_records_and_result_evaluate_like_the_direct_build(sf3p1):
    problem, model = sf3p1
    dbn = build_dbn(problem, model, _sequential())
    pruned, records = prune(dbn)
    assert [r.rule for r in records][:3] == [2, 3, 1]
    _close(evaluate_dbn(pruned), evaluate_dbn(build_pruned_dbn(problem, model, _sequential())))


# ------------------------------------------------------------------------------------------------
# pyAgrum, the second exact engine (the optional extra "agrum")
# ------------------------------------------------------------------------------------------------


@settings(max_examples=40)
@given(cases(max_length=5))
def test_agrum_equals_fast_on_random_cases(case):
    pytest.importorskip("pyagrum")
    from olisipo_pgm.dbn import release_open_actions

    fast = evaluate_order(case.problem, case.model, case.order, case.belief, case.executing)
    problem, model, order, executing = release_open_actions(case.problem, case.model, case.order,
                                                            case.executing)
    for dbn in (build_dbn(problem, model, order, case.belief, executing),
                build_pruned_dbn(problem, model, order, case.belief, executing)):
        _close(evaluate_dbn(dbn, "agrum"), fast)
        assert joint_probability(dbn, dict(dbn.evidence), "agrum") == pytest.approx(fast.p_actions, abs=TOL)


def test_agrum_known_answer_and_impossible_evidence(sf3p1):
    pytest.importorskip("pyagrum")
    problem, model = sf3p1
    order = [H("start (go_maintain_machine m1)"), H("end (go_maintain_machine m1)")]
    got = evaluate_exact(problem, model, order, pruned=False, method="agrum")
    assert (round(got.p_actions, 12), round(got.p_success, 12)) == (0.735, 0.00142532964)
    impossible = evaluate_exact(problem, model, order[:1], {"(machine_is_working m1)": 0.0}, method="agrum")
    assert impossible.p_actions == 0.0 and impossible.p_success == 0.0


def test_method_table_serves_every_name(sf3p1):
    from olisipo_pgm.exact import METHODS, available_methods, exact_method

    assert list(METHODS) == ["ve", "einsum", "agrum"]
    assert all(METHODS[n].description and METHODS[n].name == n for n in METHODS)
    assert set(available_methods()) <= set(METHODS)
    with pytest.raises(InputError, match="unknown exact method 'guess'; expected one of ve, einsum, agrum"):
        exact_method("guess")


def test_agrum_missing_says_so_in_one_line(monkeypatch, sf3p1, capsys):
    import importlib.util

    from olisipo_pgm.cli import main

    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda n, *a: None if n == "pyagrum" else real(n, *a))
    problem, model = sf3p1
    with pytest.raises(InputError, match=r'needs pyagrum, which is not installed: pip install "olisipo_pgm\[agrum\]"'):
        evaluate_dbn(build_dbn(problem, model, []), "agrum")
    order = ["start (go_maintain_machine m1)", "end (go_maintain_machine m1)"]
    assert main(["evaluate", "sf3/p1", "--order", *order, "--method", "agrum"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "not installed" in err


def _largest_factor_by_products(scopes, order, keep):
    """Eliminate ``order`` on factors as sets of variables, plainly: the size of the largest product formed."""
    factors = [frozenset(s) for s in scopes]
    largest = len(set(keep))
    for v in order:
        touching = [f for f in factors if v in f]
        product = frozenset().union(*touching)
        largest = max(largest, len(product))
        factors = [f for f in factors if v not in f] + [product - {v}]
    return largest


@settings(max_examples=40)
@given(cases(max_length=5))
def test_the_cost_estimate_is_the_largest_factor_elimination_builds(case):
    # issue 19: evaluate guards exact inference by this estimate; it must be what the min-fill order builds
    from olisipo_pgm.dbn import release_open_actions
    from olisipo_pgm.exact import _min_fill_order, _ve_scopes, ve_largest_factor

    problem, model, order, executing = release_open_actions(case.problem, case.model, case.order, case.executing)
    dbn = build_pruned_dbn(problem, model, order, case.belief, executing)
    scopes, query = _ve_scopes(dbn)
    assert ve_largest_factor(dbn) == _largest_factor_by_products(scopes, _min_fill_order(scopes, query), query)
    assert ve_largest_factor(dbn) >= max(len(s) for s in scopes)


def _plain_min_fill(scopes, keep):
    """Greedy min-fill written plainly (every key recomputed at every step): the reference of exact._min_fill."""
    adj = {}
    for scope in scopes:
        for v in scope:
            adj.setdefault(v, set())
        for i, v in enumerate(scope):
            for w in scope[i + 1:]:
                if v != w:
                    adj[v].add(w)
                    adj[w].add(v)
    keep = set(keep)
    remaining = {v for v in adj if v not in keep}
    order, largest = [], len(keep)

    def fill(v):
        nb = list(adj[v])
        return sum(1 for i, a in enumerate(nb) for b in nb[i + 1:] if b not in adj[a])

    while remaining:
        best = min(remaining, key=lambda v: (fill(v), len(adj[v]), v))
        nb = list(adj[best])
        largest = max(largest, len(nb) + 1)
        for i, a in enumerate(nb):
            for b in nb[i + 1:]:
                adj[a].add(b)
                adj[b].add(a)
        for a in nb:
            adj[a].discard(best)
        del adj[best]
        remaining.discard(best)
        order.append(best)
    return order, largest


@settings(max_examples=150, deadline=None)
@given(st.data())
def test_the_heap_min_fill_gives_the_plain_greedy_order_and_stops_at_a_limit(data):
    from olisipo_pgm.exact import _min_fill

    names = [f"v{i}" for i in range(data.draw(st.integers(2, 30)))]
    scopes = data.draw(st.lists(st.lists(st.sampled_from(names), min_size=1, max_size=5), min_size=1, max_size=60))
    keep = data.draw(st.lists(st.sampled_from(names), max_size=2))
    order, width = _min_fill(scopes, keep)
    assert (order, width) == _plain_min_fill(scopes, keep)
    limit = data.draw(st.integers(1, 8))
    prefix, seen = _min_fill(scopes, keep, limit)
    assert prefix == order[:len(prefix)]
    assert (seen > limit) if width > limit else (prefix, seen) == (order, width)
