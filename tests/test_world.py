"""The perturbed world (docs/MODEL.md §4): its rules, and its frequencies against the DBN's P(A ∩ G)."""

from __future__ import annotations

import itertools
from types import MappingProxyType

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.stats import binomtest

from olisipo_pgm.data import bundled
from olisipo_pgm.errors import ExecutionError
from olisipo_pgm.model import ProbabilityModel, load_model
from olisipo_pgm.pddl import Action, GroundProblem, Happening, HappeningKind, Literal
from olisipo_pgm.world import World, simulate_open_loop

H = Happening.parse
ALPHA = 0.001   # the 99.9 % interval of the issue


def rng(seed=0):
    return np.random.default_rng(seed)


def sf3_order():
    return [H(f"{k} (go_maintain_machine m{i})") for i in (1, 2, 3) for k in ("start", "end")]


# ------------------------------------------------------------------------------------------------
# Rules
# ------------------------------------------------------------------------------------------------


def test_deterministic_model_reaches_the_goal(sf3):
    w = World(sf3, ProbabilityModel.default(sf3), rng())
    assert w.state == sf3.init
    for h in sf3_order():
        assert w.dispatch(h).succeeded
    assert w.goal_holds() and not w.executing
    assert w.happenings == 6 and len(w.trace) == 6
    assert [e.happening for e in w.trace] == sf3_order()


def test_start_of_executing_and_end_of_idle_action_raise(sf3):
    w = World(sf3, ProbabilityModel.default(sf3), rng())
    with pytest.raises(ExecutionError, match="not executing"):
        w.dispatch(H("end (go_maintain_machine m1)"))
    w.dispatch(H("start (go_maintain_machine m1)"))
    with pytest.raises(ExecutionError, match="already executing"):
        w.dispatch(H("start (go_maintain_machine m1)"))
    with pytest.raises(ExecutionError):
        w.dispatch(H("(go_maintain_machine m1)"))        # not one of its happenings


def test_failed_start_adds_nothing_and_failed_end_removes(sf3):
    # success 0: every start fails; the state changes only spontaneously (nothing here).
    m = ProbabilityModel(successes={"(go_maintain_machine m1)": 0.0}, init=sf3.init)
    w = World(sf3, m, rng())
    obs = w.dispatch(H("start (go_maintain_machine m1)"))
    assert obs.succeeded is False and obs.executing == frozenset() and obs.state == sf3.init
    # A start whose condition is false fails even with success 1.
    w2 = World(sf3, ProbabilityModel.default(sf3), rng(), state=frozenset())
    assert w2.dispatch(H("start (go_maintain_machine m2)")).succeeded is False
    # An end whose at-end condition is false fails, and its action leaves the executing set.
    w3 = World(sf3, ProbabilityModel.default(sf3), rng(), state=frozenset(),
               executing=["(go_maintain_machine m3)"])
    obs = w3.dispatch(H("end (go_maintain_machine m3)"))
    assert obs.succeeded is False and obs.executing == frozenset()
    assert "(machine_is_maintained m3)" not in obs.state


def test_overall_violation_makes_the_end_fail(sf3):
    # The machine stops working right after the start: the over-all literal breaks at layer 1.
    m = ProbabilityModel(disappears={"(machine_is_working m1)": 1.0},
                         appears={"(machine_is_working m1)": 0.0}, init=sf3.init)
    w = World(sf3, m, rng())
    assert w.dispatch(H("start (go_maintain_machine m1)")).succeeded
    assert "(go_maintain_machine m1)" in w.violated
    obs = w.dispatch(H("end (go_maintain_machine m1)"))
    assert obs.succeeded is False and not obs.executing


def test_overall_violation_is_recorded_even_if_the_fact_comes_back(sf3):
    # Working flips at every layer: false after the start, true again before the end.
    m = ProbabilityModel(disappears={"(machine_is_working m1)": 1.0},
                         appears={"(machine_is_working m1)": 1.0}, init=sf3.init)
    w = World(sf3, m, rng())
    assert w.dispatch(H("start (go_maintain_machine m1)")).succeeded
    w.dispatch(H("start (go_maintain_machine m2)"))
    assert "(machine_is_working m1)" in w.state          # back again
    assert w.dispatch(H("end (go_maintain_machine m1)")).succeeded is False


def test_abandon_clears_executing_without_a_happening(sf3):
    w = World(sf3, ProbabilityModel.default(sf3), rng())
    w.dispatch(H("start (go_maintain_machine m1)"))
    before = w.state
    w.abandon()
    assert w.executing == frozenset() and w.happenings == 1 and w.state == before
    assert w.trace[-1].happening is None and w.trace[-1].abandoned == {"(go_maintain_machine m1)"}
    # The abandoned action can be started again; its end is now an error.
    with pytest.raises(ExecutionError):
        w.dispatch(H("end (go_maintain_machine m1)"))


def test_observation_reports_the_last_outcome(sf3):
    w = World(sf3, ProbabilityModel.default(sf3), rng())
    o = w.observe()
    assert o.last is None and o.succeeded is None and o.state == sf3.init
    w.dispatch(H("start (go_maintain_machine m2)"))
    o = w.observe()
    assert o.last == H("start (go_maintain_machine m2)") and o.succeeded is True
    assert o.executing == {"(go_maintain_machine m2)"}


def test_same_seed_same_trace(sf3):
    b = bundled("sf3/p6")
    m = load_model(b.model, sf3)
    traces = []
    for _ in range(2):
        w = World(sf3, m, rng(42))
        for h in sf3_order():
            w.dispatch(h)
        traces.append([(e.happening, e.succeeded, e.state) for e in w.trace])
    assert traces[0] == traces[1]


def test_initial_state_is_drawn_from_the_belief(sf3):
    m = ProbabilityModel(initial={"(machine_is_working m1)": 0.3}, init=sf3.init)
    n = 4000
    k = sum("(machine_is_working m1)" in World(sf3, m, rng(s)).state for s in range(n))
    assert binomtest(k, n, 0.3).pvalue > ALPHA
    assert all("(machine_is_working m2)" in World(sf3, m, rng(s)).state for s in range(50))


def test_delete_effect_keeps_the_fact_with_one_minus_effect(af3):
    # AF3 p1: go_to_machine succeeds w.p. 0.7 and its robot_at effects w.p. 0.75; at start it
    # deletes robot_at m1, so robot_at m1 stays true w.p. 1 - 0.75 (times no disappearance).
    b = bundled("af3/p1")
    m = load_model(b.model, af3)
    h = H("start (go_to_machine m1 m2)")
    n = 6000
    stayed = starts = 0
    for s in range(n):
        w = World(af3, m, rng(s))
        obs = w.dispatch(h)
        if obs.succeeded:
            starts += 1
            stayed += "(robot_at m1)" in obs.state
    assert binomtest(starts, n, 0.7).pvalue > ALPHA
    assert binomtest(stayed, starts, 0.25).pvalue > ALPHA


def test_spontaneous_change_of_other_facts(sf3):
    b = bundled("sf3/p1")      # machine_is_working m3 disappears w.p. 0.08 per layer
    m = load_model(b.model, sf3)
    n = 5000
    gone = 0
    for s in range(n):
        w = World(sf3, m, rng(s))
        obs = w.dispatch(H("start (go_maintain_machine m1)"))
        gone += "(machine_is_working m3)" not in obs.state
    assert binomtest(gone, n, 0.08).pvalue > ALPHA


# ------------------------------------------------------------------------------------------------
# Frequencies against P(A ∩ G): an exact forward computation written here, and the evaluator
# ------------------------------------------------------------------------------------------------


def exact_p_success(problem: GroundProblem, model: ProbabilityModel, order, executing=()) -> float:
    """P(every happening succeeds and the goal holds) by exact forward propagation of the
    joint distribution of (state, over-all violations) restricted to the event 'all succeeded so far'.
    Independent of the world's and the evaluator's code: a third reading of docs/MODEL.md §3."""
    facts = problem.facts
    dist: dict[tuple[frozenset, frozenset], float] = {}
    for bits in itertools.product((False, True), repeat=len(facts)):
        p = 1.0
        for f, b in zip(facts, bits):
            q = model.belief(f)
            p *= q if b else 1 - q
        if p > 0:
            s = frozenset(f for f, b in zip(facts, bits) if b)
            viol = frozenset(a for a in executing
                             if not all(lit.holds(s) for lit in problem.invariants(a)))
            dist[(s, viol)] = dist.get((s, viol), 0.0) + p
    ex = set(executing)
    for h in order:
        nxt: dict[tuple[frozenset, frozenset], float] = {}
        effs = {lit.fact: lit for lit in problem.effects(h)}
        for (s, viol), p in dist.items():
            if not all(lit.holds(s) for lit in problem.conditions(h)):
                continue
            if h.kind is HappeningKind.END:
                if h.action not in ex or h.action in viol:
                    continue
                ps = 1.0
            else:
                ps = model.success(h.action)
            if ps == 0:
                continue
            # Distribution of the next state, fact by fact.
            per = []
            for f in facts:
                if f in effs:
                    e = model.effect(h.action, f)
                    pt = e if effs[f].positive else 1 - e
                elif f in s:
                    pt = 1 - model.disappear(f)
                else:
                    pt = model.appear(f)
                per.append(pt)
            new_ex = set(ex)
            if h.kind is HappeningKind.START:
                new_ex.add(h.action)
            elif h.kind is HappeningKind.END:
                new_ex.discard(h.action)
            for bits in itertools.product((False, True), repeat=len(facts)):
                q = ps
                for pt, b in zip(per, bits):
                    q *= pt if b else 1 - pt
                    if q == 0:
                        break
                if q == 0:
                    continue
                s2 = frozenset(f for f, b in zip(facts, bits) if b)
                v2 = frozenset(a for a in new_ex if a in viol or
                               not all(lit.holds(s2) for lit in problem.invariants(a)))
                nxt[(s2, v2)] = nxt.get((s2, v2), 0.0) + p * q
        if h.kind is HappeningKind.START:
            ex.add(h.action)
        elif h.kind is HappeningKind.END:
            ex.discard(h.action)
        dist = nxt
    return sum(p for (s, _), p in dist.items() if problem.goal_holds(s))


def small_problem(data, with_executing: bool = False):
    """A random ground problem with 2-4 facts and 1-3 actions, a model and a well-formed order.

    Returns ``(problem, model, order)``, or with ``with_executing`` also the actions executing at
    layer 0 (some durative actions, whose ends the order contains)."""
    nf = data.draw(st.integers(2, 4), label="facts")
    facts = tuple(f"(f{i})" for i in range(nf))
    lits = st.builds(Literal, st.sampled_from(facts), st.booleans())
    conds = st.lists(lits, max_size=2, unique_by=lambda lit: lit.fact).map(tuple)
    effs = st.lists(lits, min_size=1, max_size=2, unique_by=lambda lit: lit.fact).map(tuple)
    na = data.draw(st.integers(1, 3), label="actions")
    actions = {}
    for i in range(na):
        durative = data.draw(st.booleans())
        name = f"(a{i})"
        if durative:
            actions[name] = Action(name, f"a{i}", (), True, (1.0, 1.0), data.draw(conds), data.draw(conds),
                                   data.draw(conds), data.draw(conds), data.draw(effs))
        else:
            actions[name] = Action(name, f"a{i}", (), False, (0.0, 0.0), data.draw(conds), (), (),
                                   data.draw(effs), ())
    init = frozenset(data.draw(st.sets(st.sampled_from(facts))))
    goal = tuple(data.draw(st.lists(lits, min_size=1, max_size=2, unique_by=lambda lit: lit.fact)))
    problem = GroundProblem("rand", "rand", facts, MappingProxyType(actions), init, goal,
                            MappingProxyType({f"f{i}": () for i in range(nf)}),
                            MappingProxyType({f"a{i}": () for i in range(na)}), MappingProxyType({}),
                            "<mem>", "<mem>", None)
    prob = st.sampled_from([0.0, 0.05, 0.2, 0.5, 0.8, 0.95, 1.0])
    model = ProbabilityModel(
        successes={a: data.draw(prob) for a in actions},
        effects={(a, lit.fact): data.draw(prob) for a, act in actions.items()
                 for lit in (*act.start_effects, *act.end_effects)},
        appears={f: data.draw(st.sampled_from([0.0, 0.1, 0.3])) for f in facts},
        disappears={f: data.draw(st.sampled_from([0.0, 0.1, 0.3])) for f in facts},
        initial={f: data.draw(st.sampled_from([0.0, 0.5, 1.0])) for f in facts if data.draw(st.booleans())},
        init=init)
    # A well-formed order: at most one open interval per action, every start closed.
    order: list[Happening] = []
    executing = set()
    if with_executing:
        durative = sorted(a for a, act in actions.items() if act.durative)
        executing = set(data.draw(st.sets(st.sampled_from(durative), max_size=2))) if durative else set()
    open_ = set(executing)
    for _ in range(data.draw(st.integers(1, 5))):
        a = data.draw(st.sampled_from(sorted(actions)))
        act = actions[a]
        if not act.durative:
            order.append(act.start)
        elif a in open_:
            order.append(act.end)
            open_.discard(a)
        else:
            order.append(act.start)
            open_.add(a)
    order.extend(actions[a].end for a in sorted(open_))
    if with_executing:
        return problem, model, order, tuple(sorted(executing))
    return problem, model, order


def check_frequency(problem, model, order, p, trials, seed, executing=()):
    r = simulate_open_loop(problem, model, order, trials, seed=seed, executing=executing)
    if p <= 0.0:
        assert r.successes == 0, (p, r)
    elif p >= 1.0:
        assert r.successes == trials, (p, r)
    else:
        assert binomtest(r.successes, trials, p).pvalue > ALPHA, (p, r.successes, trials)


@pytest.mark.slow
@settings(max_examples=40)
@given(st.data())
def test_open_loop_frequency_matches_exact_p_success(data):
    problem, model, order = small_problem(data)
    p = exact_p_success(problem, model, order)
    check_frequency(problem, model, order, p, 1500, seed=data.draw(st.integers(0, 2**32 - 1)))


@pytest.mark.slow
@settings(max_examples=30)
@given(st.data())
def test_open_loop_frequency_matches_the_evaluator(data):
    evaluator = pytest.importorskip("olisipo_pgm.evaluator")
    problem, model, order = small_problem(data)
    p = evaluator.evaluate_order(problem, model, order).p_success
    assert p == pytest.approx(exact_p_success(problem, model, order), abs=1e-9)
    check_frequency(problem, model, order, p, 1500, seed=data.draw(st.integers(0, 2**32 - 1)))


@pytest.mark.slow
@settings(max_examples=30)
@given(st.data())
def test_open_loop_frequency_with_actions_executing_at_layer_0(data):
    evaluator = pytest.importorskip("olisipo_pgm.evaluator")
    problem, model, order, executing = small_problem(data, with_executing=True)
    p = exact_p_success(problem, model, order, executing)
    assert evaluator.evaluate_order(problem, model, order, executing=executing).p_success == \
        pytest.approx(p, abs=1e-9)
    check_frequency(problem, model, order, p, 1500, seed=data.draw(st.integers(0, 2**32 - 1)),
                    executing=executing)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["sf3/p1", "sf3/p8", "af3/p1", "af3/p6"])
def test_bundled_plan_frequency_matches_the_dbn(name, load_bundled):
    from olisipo_pgm.planning import make_planner

    b = bundled(name)
    problem = load_bundled(name)
    model = load_model(b.model, problem)
    order = make_planner(b.planner).plan(problem).order(problem)
    if len(problem.facts) <= 6:     # the exact forward computation enumerates 2^n states per state
        p = exact_p_success(problem, model, order)
    else:
        evaluator = pytest.importorskip("olisipo_pgm.evaluator")
        p = evaluator.evaluate_order(problem, model, order).p_success
    assert 0 < p < 1
    check_frequency(problem, model, order, p, 4000, seed=11)
