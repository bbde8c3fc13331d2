"""The fast incremental evaluator against an independent joint-state forward computation.

``joint_reference`` below implements docs/MODEL.md section 3 directly over the
2^F joint states of the facts (no per-fact factorisation, no lazy powers, no
holds): it is the check that the evaluator's factorisation is right.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from strategies import cases

from olisipo_pgm.data import bundled
from olisipo_pgm.errors import InputError
from olisipo_pgm.evaluator import (
    Evaluation,
    IncrementalEvaluator,
    evaluate_order,
    required_literals,
)
from olisipo_pgm.model import ProbabilityModel, belief_from_state, load_model
from olisipo_pgm.pddl import Happening, HappeningKind, Literal, open_sets

H = Happening.parse


def joint_reference(problem, model, belief, executing, order):
    """P(A), P(A ∩ G) by a forward pass over joint states (the prefix definition of evaluator.py)."""
    facts = problem.facts
    idx = problem.fact_index
    n = len(facts)
    states = list(itertools.product((0, 1), repeat=n))
    b = model.initial_belief(facts)
    b.update(belief or {})
    alpha = np.array([math.prod(b[f] if s[k] else 1 - b[f] for k, f in enumerate(facts)) for s in states])

    def holds(lits, s):
        return all(s[idx[lit.fact]] == int(lit.positive) for lit in lits)

    def constrain(lits):
        for j, s in enumerate(states):
            if not holds(lits, s):
                alpha[j] = 0.0

    open_ = set(executing)
    for a in open_:
        constrain(problem.invariants(a))
    scalar = 1.0
    for h in order:
        constrain(problem.conditions(h))
        if h.kind is HappeningKind.END:
            open_.remove(h.action)
        else:
            scalar *= model.success(h.action)
        effects = {lit.fact: lit.positive for lit in problem.effects(h)}
        new = np.zeros_like(alpha)
        for j, s in enumerate(states):
            if alpha[j] == 0.0:
                continue
            for k2, t in enumerate(states):
                p = 1.0
                for k, f in enumerate(facts):
                    if f in effects:
                        e = model.effect(h.action, f)
                        pt = e if effects[f] else 1 - e
                    else:
                        pt = model.appear(f) if s[k] == 0 else 1 - model.disappear(f)
                    p *= pt if t[k] else 1 - pt
                new[k2] += alpha[j] * p
        alpha[:] = new
        if h.kind is HappeningKind.START:
            open_.add(h.action)
        for a in open_:
            constrain(problem.invariants(a))
    p_a = scalar * alpha.sum()
    p_g = scalar * sum(alpha[j] for j, s in enumerate(states) if holds(problem.goal, s))
    return p_a, p_g


@settings(max_examples=80)
@given(cases())
def test_fast_equals_joint_reference_on_every_prefix(case):
    ev = IncrementalEvaluator(case.problem, case.model, case.belief, case.executing)
    for i, h in enumerate(case.order, 1):
        ev.push(h)
        ref = joint_reference(case.problem, case.model, case.belief, case.executing, case.order[:i])
        assert ev.p_actions == pytest.approx(ref[0], abs=1e-9)
        assert ev.p_success() == pytest.approx(ref[1], abs=1e-9)


@settings(max_examples=80)
@given(cases())
def test_proposition_2_and_3(case):
    """P(A) never increases as happenings are appended; P(A) >= P(A ∩ G)."""
    ev = IncrementalEvaluator(case.problem, case.model, case.belief, case.executing)
    previous = ev.p_actions
    assert previous >= ev.p_success() - 1e-12
    for h in case.order:
        p = ev.push(h)
        assert p <= previous + 1e-12
        assert p >= ev.p_success() - 1e-12
        assert 0.0 <= ev.p_success() and p <= 1.0 + 1e-12
        previous = p


@settings(max_examples=60)
@given(cases(), st.data())
def test_pop_restores_exactly(case, data):
    ev = IncrementalEvaluator(case.problem, case.model, case.belief, case.executing)
    snapshots = [(ev.p_actions, ev.p_success(), ev.key(), ev.open_actions)]
    for h in case.order:
        ev.push(h)
        snapshots.append((ev.p_actions, ev.p_success(), ev.key(), ev.open_actions))
    k = data.draw(st.integers(0, len(case.order)))
    for _ in range(k):
        ev.pop()
    assert (ev.p_actions, ev.p_success(), ev.key(), ev.open_actions) == snapshots[len(case.order) - k]
    assert ev.order == case.order[:len(case.order) - k]
    # Pushing the same happenings again gives the same numbers bit for bit.
    for i, h in enumerate(case.order[len(case.order) - k:], len(case.order) - k + 1):
        assert ev.push(h) == snapshots[i][0]


@settings(max_examples=40)
@given(cases())
def test_evaluate_order_matches_pushes(case):
    from olisipo_pgm.dbn import release_open_actions

    got = evaluate_order(case.problem, case.model, case.order, case.belief, case.executing)
    # docs/MODEL.md's value: actions left open carry no over-all requirement (the reference,
    # like the pushes, requires them; on the restated order it computes docs/MODEL.md's value).
    problem, model, order, executing = release_open_actions(case.problem, case.model, case.order,
                                                            case.executing)
    ref = joint_reference(problem, model, case.belief, executing, order)
    assert isinstance(got, Evaluation)
    assert got.p_actions == pytest.approx(ref[0], abs=1e-9)
    assert got.p_success == pytest.approx(ref[1], abs=1e-9)


@pytest.fixture(scope="module")
def sf3p1(sf3):
    return sf3, load_model(bundled("sf3/p1").model, sf3)


def test_sf3_p1_sequential_order_by_hand(sf3p1):
    """start m1, start m2, start m3, end m1, end m2, end m3 on SF3 p1.

    Layers S0..S6; working(mi) starts true, disappears with d_i = 0.02, 0.06, 0.08
    and never reappears.  Machine i starts at layer i, ends at layer 3 + i: its
    at-start condition needs working(mi) at S(i-1), its over-all literal at
    S_i .. S_(i+2) and its at-end condition at S(i+2), so working(mi) must stay
    true over layers 0 .. i+2: (1 - d_i)^(i+2).  Each start succeeds with 0.75.
    P(A) = 0.75^3 (0.98)^3 (0.94)^4 (0.92)^5.
    maintained(mi) is set at layer 3 + i with effect 0.85 and then disappears with
    m_i = 0.01, 0.02, 0.03 for 3 - i layers (appear: m_i too, but it starts true);
    from a true value the chain stays true over k layers with probability
    P_k = pi + (1 - 2 m)^k (1 - pi) where pi = m / 2m = 1/2 (appear = disappear = m),
    so P(maintained at S6) = 0.85 P_k + 0.15 (1 - P_(k)) with the chain from false.
    """
    problem, model = sf3p1
    order = [H(f"start (go_maintain_machine m{i})") for i in (1, 2, 3)] + \
            [H(f"end (go_maintain_machine m{i})") for i in (1, 2, 3)]
    p_a = 0.75 ** 3 * 0.98 ** 3 * 0.94 ** 4 * 0.92 ** 5

    def stays(m, k):   # P(true after k layers | true now) with appear = disappear = m
        return 0.5 + 0.5 * (1 - 2 * m) ** k

    p_goal = 1.0
    for i, m in ((1, 0.01), (2, 0.02), (3, 0.03)):
        k = 3 - i
        p_goal *= 0.85 * stays(m, k) + 0.15 * (1 - stays(m, k))
    got = evaluate_order(problem, model, order)
    assert got.p_actions == pytest.approx(p_a, abs=1e-12)
    assert got.p_success == pytest.approx(p_a * p_goal, abs=1e-12)


def test_sf3_p1_interleaved_order_by_hand(sf3p1):
    """start m1, end m1, start m2, end m2, start m3, end m3: machine i needs working over 0..2i-1."""
    problem, model = sf3p1
    order = []
    for i in (1, 2, 3):
        order += [H(f"start (go_maintain_machine m{i})"), H(f"end (go_maintain_machine m{i})")]
    p_a = 0.75 ** 3 * 0.98 ** 1 * 0.94 ** 3 * 0.92 ** 5
    # maintained(mi) set at layer 2i, then 6 - 2i spontaneous layers.
    p_goal = 1.0
    for i, m in ((1, 0.01), (2, 0.02), (3, 0.03)):
        k = 6 - 2 * i
        st_ = 0.5 + 0.5 * (1 - 2 * m) ** k
        p_goal *= 0.85 * st_ + 0.15 * (1 - st_)
    got = evaluate_order(problem, model, order)
    assert got.p_actions == pytest.approx(p_a, abs=1e-12)
    assert got.p_success == pytest.approx(p_a * p_goal, abs=1e-12)


def test_empty_prefix(sf3p1):
    problem, model = sf3p1
    ev = IncrementalEvaluator(problem, model)
    assert ev.p_actions == 1.0 and ev.p_success() == 0.0
    done = belief_from_state(problem.init | {f"(machine_is_maintained m{i})" for i in (1, 2, 3)},
                             problem.facts)
    assert IncrementalEvaluator(problem, model, done).p_success() == 1.0


def test_executing_action_holds_from_layer_zero(sf3p1):
    """An action executing at layer 0 needs its over-all literal from S0 (docs/MODEL.md §3)."""
    problem, model = sf3p1
    belief = {"(machine_is_working m1)": 0.5}
    ev = IncrementalEvaluator(problem, model, belief, executing=["(go_maintain_machine m1)"])
    assert ev.p_actions == pytest.approx(0.5)
    ev.push(H("start (go_maintain_machine m2)"))
    assert ev.p_actions == pytest.approx(0.5 * 0.98 * 0.75 * 0.94)
    # m1 released at S2
    assert ev.push(H("end (go_maintain_machine m1)")) == pytest.approx(0.5 * 0.98 * 0.75 * 0.94 ** 2)
    with pytest.raises(InputError, match="not open"):
        ev.push(H("end (go_maintain_machine m1)"))
    with pytest.raises(InputError, match="already open"):
        ev.push(H("start (go_maintain_machine m2)"))


def test_key_identifies_transpositions(sf3p1):
    """Starting m1 then m2, or m2 then m1, leaves the same subproblem."""
    problem, model = sf3p1
    a = IncrementalEvaluator(problem, model)
    b = IncrementalEvaluator(problem, model)
    for h in ("start (go_maintain_machine m1)", "start (go_maintain_machine m2)"):
        a.push(H(h))
    for h in ("start (go_maintain_machine m2)", "start (go_maintain_machine m1)"):
        b.push(H(h))
    assert a.key() == b.key()
    ra, rb = a.p_actions, b.p_actions
    for h in ("end (go_maintain_machine m2)", "end (go_maintain_machine m1)"):
        a.push(H(h))
        b.push(H(h))
    assert a.p_success() / ra == pytest.approx(b.p_success() / rb, rel=1e-12)
    c = IncrementalEvaluator(problem, model)
    c.push(H("start (go_maintain_machine m1)"))
    assert c.key() != a.key()


def test_delete_effect_uses_one_minus_effect():
    """docs/MODEL.md's fix: a delete effect leaves f true with probability 1 - effect(a, f)."""
    from types import MappingProxyType

    from olisipo_pgm.pddl import Action, GroundProblem

    act = Action("(del)", "del", (), False, (0.0, 0.0), (), (), (), (Literal("(f)", False),), ())
    problem = GroundProblem("p", "d", ("(f)",), MappingProxyType({"(del)": act}), frozenset({"(f)"}),
                            (Literal("(f)", False),), MappingProxyType({"f": ()}),
                            MappingProxyType({"del": ()}), MappingProxyType({}), "", "", None)
    model = ProbabilityModel(effects={("(del)", "(f)"): 0.9}, init=problem.init)
    got = evaluate_order(problem, model, [H("(del)")])
    assert got.p_success == pytest.approx(0.9)


def test_required_literals_sf3(sf3):
    order = [H("start (go_maintain_machine m1)"), H("start (go_maintain_machine m2)"),
             H("end (go_maintain_machine m1)"), H("end (go_maintain_machine m2)")]
    r = required_literals(sf3, order)
    assert len(r) == 5
    w = {i: Literal(f"(machine_is_working m{i})") for i in (1, 2, 3)}
    m = {i: Literal(f"(machine_is_maintained m{i})") for i in (1, 2, 3)}
    # Goal m3 maintained is required everywhere (nothing has an effect on it);
    # maintained m1 / m2 are set at layers 3 / 4, so they are required from there only.
    assert r[4] == {m[1], m[2], m[3]}
    assert r[3] == {m[1], m[3], w[2]}
    assert r[2] == {m[3], w[1], w[2]}
    assert r[1] == {m[3], w[1], w[2]}
    assert r[0] == {m[3], w[1], w[2]}


@settings(max_examples=60)
@given(cases(), st.data())
def test_required_literals_are_all_the_suffix_depends_on(case, data):
    """From layer i, the rest of the order depends on the state only through R_i (docs/MODEL.md §5).

    Two certain states that agree on R_i give the suffix the same P(A) and P(A ∩ G), whatever
    the facts outside R_i are.
    """
    problem = case.problem
    r = required_literals(problem, case.order, case.executing)
    assert len(r) == len(case.order) + 1
    i = data.draw(st.integers(0, len(case.order)))
    fixed = {lit.fact: lit.positive for lit in r[i]}
    if len(fixed) < len(r[i]):
        return   # R_i contradicts itself: layer i can never be compatible
    opens = open_sets(case.order, case.executing)
    open_ = opens[i]
    values = []
    for _ in range(2):
        free = {f: data.draw(st.booleans()) for f in problem.facts}
        free.update(fixed)
        values.append(evaluate_order(problem, case.model, case.order[i:],
                                     belief_from_state({f for f, v in free.items() if v}, problem.facts),
                                     sorted(open_)))
    assert values[0].p_actions == pytest.approx(values[1].p_actions, abs=1e-12)
    assert values[0].p_success == pytest.approx(values[1].p_success, abs=1e-12)
    # R_N: the goal and the over-all literals of the actions open at the end.
    open_end = opens[-1]
    assert r[-1] == frozenset(problem.goal) | {lit for a in open_end for lit in problem.invariants(a)}
    for j, h in enumerate(case.order):
        assert set(problem.conditions(h)) <= r[j]


def test_an_action_left_open_puts_no_requirement_on_its_over_all_literals():
    """docs/MODEL.md section 3: over-all literals act only through the end of their action.

    One action ``(a)`` with over-all ``(f)``, at-start effect ``(g)``; ``(f)`` vanishes with
    probability 0.5 per layer.  The order ``start (a)`` leaves ``(a)`` open, so
    ``P(A) = success = 1`` and ``P(A ∩ G) = P(g) = 1``; the incremental evaluator's prefix value
    (the search's bound) also asks ``(f)`` to survive the start's layer: 0.5.  Closing the order
    with ``end (a)`` brings the requirement back, and both views agree again.
    """
    from types import MappingProxyType

    from olisipo_pgm.dbn import release_open_actions
    from olisipo_pgm.exact import evaluate_exact
    from olisipo_pgm.pddl import Action, GroundProblem, Literal

    f, g = "(f)", "(g)"
    a = Action("(a)", "a", (), True, (1.0, 1.0), (), (Literal(f),), (), (Literal(g),), ())
    problem = GroundProblem("t", "t", (f, g), MappingProxyType({"(a)": a}), frozenset({f}),
                            (Literal(g),), MappingProxyType({"f": (), "g": ()}),
                            MappingProxyType({"a": ()}), MappingProxyType({}), "d", "p", None)
    model = ProbabilityModel(disappears={f: 0.5}, init=problem.init)
    start, end = problem.happening("start (a)"), problem.happening("end (a)")

    assert evaluate_order(problem, model, [start]) == Evaluation(1.0, 1.0)
    for pruned in (True, False):
        e = evaluate_exact(problem, model, [start], pruned=pruned)
        assert (e.p_actions, e.p_success) == pytest.approx((1.0, 1.0), abs=1e-12)
    ev = IncrementalEvaluator(problem, model)
    assert ev.push(start) == pytest.approx(0.5)

    closed = evaluate_order(problem, model, [start, end])
    assert closed.p_actions == pytest.approx(0.5) and closed.p_success == pytest.approx(0.5)
    assert release_open_actions(problem, model, [start, end])[2] == [start, end]
    # Executing at layer 0 and never ended: no requirement either; ended: (f) must hold in S0.
    assert evaluate_order(problem, model, [], executing=["(a)"]).p_actions == 1.0
    assert evaluate_order(problem, model, [end], executing=["(a)"]).p_actions == pytest.approx(1.0)


# ------------------------------------------------------------------------------------------------
# Beyond the smallest float: the scaled P(A) and its log (docs/MODEL.md section 9)
# ------------------------------------------------------------------------------------------------

from dataclasses import replace as _replace  # noqa: E402
from types import MappingProxyType  # noqa: E402

from olisipo_pgm.compiled import ReferenceEvaluator, compile_model  # noqa: E402
from olisipo_pgm.evaluator import (  # noqa: E402
    MIN_NORMAL,
    LogEvaluator,
    LogProb,
    Underflow,
    log10_of_scaled,
)


class LogValue:
    """A probability held as its natural log: ``x * q`` adds ``log q`` (the reference's only operation)."""

    __slots__ = ("log",)

    def __init__(self, lg: float):
        self.log = lg

    def __mul__(self, q: float) -> "LogValue":
        return LogValue(self.log + math.log(q)) if q > 0.0 else LogValue(-math.inf)

    def __gt__(self, q: float) -> bool:
        return self.log > math.log(q)


class LogReference(ReferenceEvaluator):
    """:class:`ReferenceEvaluator` with ``P(A)`` in log space: every ``self.p *= x`` of its helpers adds ``log x``."""

    @property
    def p(self):
        return self._logp

    @p.setter
    def p(self, value):
        self._logp = value if isinstance(value, LogValue) else LogValue(math.log(value) if value > 0 else -math.inf)

    def log_p_success(self) -> float:
        got = self.p_success()
        return got.log if isinstance(got, LogValue) else (math.log(got) if got > 0 else -math.inf)


def scaled_model(model: ProbabilityModel, problem, factor: float) -> ProbabilityModel:
    """``model`` with every action's success multiplied by ``factor`` (to reach underflow in a few layers)."""
    return _replace(model, successes=MappingProxyType({a: model.success(a) * factor for a in problem.actions}))


def _close(a: float, b: float) -> bool:
    return a == b or math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-9)


@settings(max_examples=150)
@given(cases(max_length=10), st.sampled_from([1.0, 1e-40, 1e-120, 1e-300]))
def test_scaled_values_are_the_plain_ones_where_those_are_normal_and_the_log_reference_below(case, factor):
    """Bit for bit the plain reference wherever its value is a normal float; its log beyond."""
    model = scaled_model(case.model, case.problem, factor)
    cm = compile_model(case.problem, model)
    ev = IncrementalEvaluator(case.problem, model, case.belief, case.executing)
    lev = LogEvaluator(case.problem, model, case.belief, case.executing)
    ref = ReferenceEvaluator(cm, case.belief, case.executing)
    lref = LogReference(cm, case.belief, case.executing)
    states = [ev.scaled_p_actions]
    for h in case.order:
        c = cm.happening(h)
        got, plain = ev.push_compiled(c), ref.push(c)
        lgot = lev.push_compiled(c)
        lref.push(c)
        m, s = ev.scaled_p_actions
        assert type(lgot) is LogProb and float(lgot) == ev.log_p_actions()
        for value, log_value, reference, log_reference in (
                (ev.p_actions, ev.log_p_actions(), plain, lref.p.log),
                (ev.p_success(), ev.log_p_success(), ref.p_success(), lref.log_p_success())):
            if reference >= MIN_NORMAL or reference == 0.0 and log_reference == -math.inf:
                assert value == reference
            assert _close(log_value, log_reference)
        if plain >= MIN_NORMAL:
            assert got == plain and math.ldexp(m, -s) == plain
        else:
            assert got == math.ldexp(m, -s)   # 0 or subnormal: the plain float of the exact value
        states.append((m, s))
    # pops restore the mantissa and the scale each prefix had, and pushing again gives the same
    for k in range(len(case.order), 0, -1):
        ev.pop()
        assert ev.scaled_p_actions == states[k - 1]
        if k % 2:
            ev.push(case.order[k - 1])
            assert ev.scaled_p_actions == states[k]
            ev.pop()
    assert ev.scaled_p_actions == (ReferenceEvaluator(cm, case.belief, case.executing).p, 0)


def _sf_chain(machines: int):
    import tempfile
    from pathlib import Path

    from olisipo_pgm.generator import factory_domain, factory_problem
    from olisipo_pgm.pddl import load_problem

    d = Path(tempfile.mkdtemp(prefix="olisipo-underflow-"))
    (d / "domain.pddl").write_text(factory_domain("sf"))
    (d / "problem.pddl").write_text(factory_problem("sf", machines))
    problem = load_problem(d / "domain.pddl", d / "problem.pddl")
    order = [H(f"{k} (go_maintain_machine m{i})") for i in range(1, machines + 1) for k in ("start", "end")]
    return problem, order


def test_below_the_smallest_float_agrees_with_exact_inference():
    """Success 1e-30 per action: P(A) leaves the floats after 11 starts; VE on the same DBN agrees in log10.

    A start's success is a factor of ``P(A)`` on its own (docs/MODEL.md section 3),
    so exact inference runs on the model with every success 1 and the successes'
    log10 is added: the numbers VE multiplies stay normal floats.
    """
    from olisipo_pgm.dbn import build_pruned_dbn
    from olisipo_pgm.exact import evaluate_dbn
    from olisipo_pgm.generator import random_model

    problem, order = _sf_chain(12)
    base = random_model(problem, 5)
    one = _replace(base, successes=MappingProxyType({}))
    tiny = _replace(base, successes=MappingProxyType({a: 1e-30 for a in problem.actions}))
    e = evaluate_order(problem, tiny, order)
    assert e.p_actions < MIN_NORMAL and e.p_success < MIN_NORMAL      # the plain floats are gone
    exact = evaluate_dbn(build_pruned_dbn(problem, one, order), "ve")
    assert exact.p_success > 1e-30                                    # a normal float
    shift = 12 * math.log10(1e-30)
    assert math.isclose(e.log10_p_actions, math.log10(exact.p_actions) + shift, rel_tol=0, abs_tol=1e-9)
    assert math.isclose(e.log10_p_success, math.log10(exact.p_success) + shift, rel_tol=0, abs_tol=1e-9)
    # the same DBN with the tiny successes: whatever VE gets, it is the plain float of the same value or 0
    direct = evaluate_dbn(build_pruned_dbn(problem, tiny, order), "ve")
    assert direct.p_success < MIN_NORMAL


def test_the_guard_raises_underflow_and_the_log_evaluator_never_does():
    from olisipo_pgm.generator import random_model

    problem, order = _sf_chain(12)
    tiny = _replace(random_model(problem, 5), successes=MappingProxyType({a: 1e-30 for a in problem.actions}))
    ev = IncrementalEvaluator(problem, tiny, guard=True)
    with pytest.raises(Underflow, match=r"P\(A\) = 10\^-3"):
        for h in order:
            ev.push(h)
    assert ev.layer == 21   # the 11th start: (1e-30)^11 < 2^-1022
    lev = LogEvaluator(problem, tiny)
    values = [lev.push(h) for h in order]
    assert all(type(v) is LogProb for v in values) and values == sorted(values, reverse=True)
    assert math.isclose(float(lev.p_success()) / math.log(10),
                        evaluate_order(problem, tiny, order).log10_p_success, rel_tol=1e-12)
    assert log10_of_scaled(0.0, 7) == -math.inf
    with pytest.raises(TypeError):
        values[0] * values[1]
