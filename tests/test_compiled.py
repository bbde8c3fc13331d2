"""The compiled-model floor: its closed forms, and every written-out copy bit for bit against them.

The fast evaluator's ``push_compiled`` writes the chain operations of
:class:`~olisipo_pgm.compiled.ReferenceEvaluator` out inline; the tests here
compare the two with ``==`` (never approximately) on random problems, as they
compare every other user of the model's arithmetic (dbn, world) with the
compiled model.  PGen's written-out copies are checked in ``tests/test_bounds.py``
and ``tests/test_search.py``.
"""

from __future__ import annotations

from types import MappingProxyType

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from olisipo_pgm import dbn
from olisipo_pgm.compiled import (ReferenceEvaluator, chain_parameters, check_executing, closed_form,
                                  compile_model, drift,
                                  literal_masks, p_true_after, release_open_actions, resolve_belief)
from olisipo_pgm.errors import InputError
from olisipo_pgm.evaluator import IncrementalEvaluator
from olisipo_pgm.model import ProbabilityModel
from olisipo_pgm.pddl import Action, GroundProblem, Happening, Literal
from olisipo_pgm.world import world_tables

from strategies import cases, probabilities

H = Happening.parse


def _fast_state(ev: IncrementalEvaluator):
    q, last, ht, hf = ev.chain_state()
    return list(q), list(last), list(ht), list(hf), ev._p, ev._r_prod, ev._r_zero, dict(ev._open)


def _ref_state(ref: ReferenceEvaluator):
    return list(ref.q), list(ref.last), list(ref.hold_t), list(ref.hold_f), ref.p, ref.r_prod, ref.r_zero, \
        dict(ref.open)


@settings(max_examples=300)
@given(cases(max_length=8))
def test_push_compiled_is_the_reference_bit_for_bit(case):
    """Every float of the written-out push equals the reference's helpers' (==, on every prefix)."""
    cm = compile_model(case.problem, case.model)
    ev = IncrementalEvaluator(case.problem, case.model, case.belief, case.executing)
    ref = ReferenceEvaluator(cm, case.belief, case.executing)
    assert _fast_state(ev) == _ref_state(ref)
    for h in case.order:
        c = ev.compiled(h)
        assert ev.push_compiled(c) == ref.push(c)
        assert _fast_state(ev) == _ref_state(ref)
        assert ev.p_success() == ref.p_success()
        for f in case.problem.facts:
            assert ev.p_fact(f) == ref.p_true(case.problem.fact_index[f], ref.layer)


@settings(max_examples=200)
@given(cases(max_length=8), st.data())
def test_pop_then_push_is_the_reference(case, data):
    """After pops, pushing again gives the reference's floats (the log restores every field)."""
    cm = compile_model(case.problem, case.model)
    ev = IncrementalEvaluator(case.problem, case.model, case.belief, case.executing)
    for h in case.order:
        ev.push(h)
    back = data.draw(st.integers(0, len(case.order)))
    for _ in range(back):
        ev.pop()
    ref = ReferenceEvaluator(cm, case.belief, case.executing)
    for h in case.order[:len(case.order) - back]:
        ref.push(cm.happening(h))
    assert _fast_state(ev) == _ref_state(ref)
    for h in case.order[len(case.order) - back:]:
        assert ev.push(h) == ref.push(cm.happening(h))
    assert _fast_state(ev) == _ref_state(ref)


@given(probabilities, probabilities, probabilities, st.integers(-2, 40))
def test_drift_is_the_closed_form_power_of_the_chain(a, d, q, k):
    """``drift`` equals the k-th power of ``[[1-a, a], [d, 1-d]]`` applied to ``q``, within round-off."""
    pi, lam = chain_parameters(a, d)
    got = drift(q, k, pi, lam)
    assert 0.0 <= got <= 1.0
    m = np.array([[1 - a, a], [d, 1 - d]])
    want = (np.array([1 - q, q]) @ np.linalg.matrix_power(m, max(k, 0)))[1]
    assert got == pytest.approx(want, abs=1e-9)
    if k <= 0 or lam == 1.0:
        assert got == q    # not evaluated at all: the same float
    else:
        x = closed_form(q, k, pi, lam)   # drift inlines it: the same float, clipped
        assert got == (0.0 if x < 0.0 else (1.0 if x > 1.0 else x))


def test_drift_clips_the_closed_form():
    # pi + lam^k (q - pi) of a chain with a + d > 1 can round outside [0, 1]; find such a case
    found = None
    for a in np.linspace(0.5, 1.0, 51):
        for d in np.linspace(0.5, 1.0, 51):
            pi, lam = chain_parameters(float(a), float(d))
            for q in (0.0, 1.0):
                for k in range(1, 8):
                    x = closed_form(q, k, pi, lam)
                    if x < 0.0 or x > 1.0:
                        found = (q, k, pi, lam, x)
    assert found is not None
    q, k, pi, lam, x = found
    assert drift(q, k, pi, lam) == (0.0 if x < 0.0 else 1.0)


def test_effects_add_is_e_delete_is_one_minus_e_and_the_add_wins():
    both = Action(name="(a)", schema="a", arguments=(), durative=False, duration=(0.0, 0.0),
                  start_conditions=(Literal("(p)", False),), overall_conditions=(), end_conditions=(),
                  start_effects=(Literal("(p)", False), Literal("(p)", True), Literal("(q)", False)),
                  end_effects=())
    problem = GroundProblem(
        name="t", domain_name="t", facts=("(p)", "(q)"), actions=MappingProxyType({"(a)": both}),
        init=frozenset({"(q)"}), goal=(Literal("(p)", True),),
        predicates=MappingProxyType({"p": (), "q": ()}), schemas=MappingProxyType({"a": ()}),
        objects=MappingProxyType({}), domain_path="<t>", problem_path="<t>", up_problem=None)
    model = ProbabilityModel(successes={"(a)": 0.9}, effects={("(a)", "(p)"): 0.7, ("(a)", "(q)"): 0.8},
                             init=problem.init, source="<t>")
    c = compile_model(problem, model).happening(H("(a)"))
    assert c.effects == ((0, 0.7), (1, 1.0 - 0.8))
    assert (c.add, c.delete) == (0b01, 0b10)
    assert (c.cond_pos, c.cond_neg, c.success) == (0, 0b01, 0.9)
    assert p_true_after(True, 0.3) == 0.3 and p_true_after(False, 0.3) == 1.0 - 0.3


@settings(max_examples=100)
@given(cases())
def test_every_user_reads_the_same_numbers(case):
    """dbn's effect CPDs, the world's arrays and the evaluator's chains are the compiled model's floats."""
    p, m = case.problem, case.model
    cm = compile_model(p, m)
    t = world_tables(p, m)
    assert t.appear.tolist() == list(cm.appear) and t.disappear.tolist() == list(cm.disappear)
    assert t.belief.tolist() == list(cm.belief)
    b = dbn._Builder(p, m, (), None, (), "chain")
    for a in p.actions.values():
        for h in a.happenings():
            c = cm.happening(h)
            w = t.happening(h)
            assert w.eff_idx.tolist() == [f for f, _ in c.effects]
            assert w.eff_p_true.tolist() == [pt for _, pt in c.effects]
            assert w.p_success == c.success
            assert sorted(w.cond_pos.tolist() + w.cond_neg.tolist()) == sorted(f for f, _ in c.conditions)
            assert b.effect_p(h) == {p.facts[f]: pt for f, pt in c.effects}
            assert (c.cond_pos, c.cond_neg) == literal_masks(p.conditions(h), p.fact_index)
            want = {}
            for lit in p.effects(h):
                e = m.effect(h.action, lit.fact)
                want[lit.fact] = e if lit.positive else 1.0 - e
            assert {p.facts[f]: pt for f, pt in c.effects} == want
    for f, (a, d) in enumerate(zip(cm.appear, cm.disappear)):
        assert (cm.pi[f], cm.lam[f]) == chain_parameters(a, d)
        assert a == m.appear(p.facts[f]) and d == m.disappear(p.facts[f])


def test_compile_model_is_cached_by_identity(sf3):
    m = ProbabilityModel.default(sf3)
    assert compile_model(sf3, m) is compile_model(sf3, m)
    assert compile_model(sf3, ProbabilityModel.default(sf3)) is not compile_model(sf3, m)


def test_bad_input_is_an_input_error(sf3):
    m = ProbabilityModel.default(sf3)
    with pytest.raises(InputError, match="unknown fact"):
        resolve_belief(sf3, m, {"(nope)": 0.5})
    with pytest.raises(InputError, match=r"\[0, 1\]"):
        resolve_belief(sf3, m, {"(machine_is_working m1)": 1.5})
    with pytest.raises(InputError, match="unknown executing"):
        check_executing(sf3, ["(fly m1)"])
    with pytest.raises(InputError, match="unknown action"):
        compile_model(sf3, m).happening(H("start (fly m1)"))
    with pytest.raises(InputError, match="not open"):
        ReferenceEvaluator(compile_model(sf3, m)).push(
            compile_model(sf3, m).happening(H("end (go_maintain_machine m1)")))


def test_dbn_keeps_its_old_names():
    assert dbn.resolve_belief is resolve_belief
    assert dbn.check_executing is check_executing
    assert dbn.release_open_actions is release_open_actions


def test_the_evaluator_does_not_import_dbn():
    import ast
    from pathlib import Path

    import olisipo_pgm.evaluator as evaluator

    tree = ast.parse(Path(evaluator.__file__).read_text())
    imported = {node.module for node in ast.walk(tree) if isinstance(node, ast.ImportFrom)}
    assert "dbn" not in imported and "compiled" in imported
