"""The vectorised PExec runs: the written-out transition against the world's, the layer rule, the value."""

from __future__ import annotations

import numpy as np
import pytest

from olisipo_pgm.evaluator import required_literals
from olisipo_pgm.model import load_model
from olisipo_pgm.pddl import HappeningKind, open_sets
from olisipo_pgm.planning import make_planner
from olisipo_pgm.rollout import CompiledOrder, pexec_value
from olisipo_pgm.world import World, simulate_open_loop


class _Feed:
    """An rng stand-in that hands the world prepared uniforms."""

    def __init__(self, rows):
        self.rows = list(rows)

    def random(self, k):
        row = self.rows.pop(0)
        assert len(row) == k
        return row


@pytest.fixture(scope="module")
def af3_p4(af3):
    from olisipo_pgm.data import bundled

    b = bundled("af3/p4")
    model = load_model(b.model, af3)
    plan = make_planner("tamer").plan(af3)
    return af3, model, plan.order(af3)


def test_dispatch_matches_the_world_draw_for_draw(af3_p4):
    problem, model, order = af3_p4
    c = CompiledOrder(problem, model, order)
    rng = np.random.default_rng(11)
    n = len(problem.facts)
    checked = 0
    for _ in range(300):
        s = rng.random(n) < 0.5
        k = int(rng.integers(len(order)))
        h = order[k]
        executing = set()
        if h.kind is HappeningKind.END:
            executing.add(h.action)
        other = [a for a in c.actions if a != h.action]
        if rng.random() < 0.5:
            executing.add(other[int(rng.integers(len(other)))])
        state = frozenset(f for f, v in zip(problem.facts, s) if v)
        # a violation recorded earlier, or now (the world checks the state it starts in)
        violated = {a for a in executing
                    if rng.random() < 0.3 or not all(lit.holds(state) for lit in problem.invariants(a))}
        u = rng.random(n + 1)
        world = World(problem, model, _Feed([u]), state=state, executing=executing, keep_trace=False)
        world._violated |= violated
        assert world.violated == violated
        obs = world.dispatch(h)
        ex = c.executing_array(executing)[None, :]
        viol = c.executing_array(violated)[None, :] & ex
        new, ex2, viol2, ok = c.dispatch(k, s[None, :], ex, viol, u[None, :])
        assert frozenset(f for f, v in zip(problem.facts, new[0]) if v) == obs.state
        assert {a for a, v in zip(c.actions, ex2[0]) if v} == set(obs.executing)
        assert bool(ok[0]) == obs.succeeded
        assert {a for a, v in zip(c.actions, viol2[0]) if v} == set(world.violated)
        checked += 1
    assert checked == 300


def test_layers_are_pexecs_lattermost_compatible_layer(af3_p4):
    problem, model, order = af3_p4
    c = CompiledOrder(problem, model, order)
    req = required_literals(problem, order)
    opens = open_sets(order)
    rng = np.random.default_rng(5)
    n = len(problem.facts)
    for _ in range(200):
        s = rng.random(n) < 0.6
        state = frozenset(f for f, v in zip(problem.facts, s) if v)
        executing = opens[int(rng.integers(len(opens)))]
        want = -1
        for i in range(len(order), -1, -1):
            if opens[i] == executing and all(lit.holds(state) for lit in req[i]):
                want = i
                break
        got = c.layers(s[None, :], c.executing_array(executing)[None, :])
        assert int(got[0]) == want


def test_value_is_the_open_loop_success_when_nothing_can_be_redone(sf3):
    # With the deterministic model every happening succeeds the first time: the value is 1.
    from olisipo_pgm.model import ProbabilityModel

    order = make_planner("tamer").plan(sf3).order(sf3)
    v = pexec_value(sf3, ProbabilityModel.default(sf3), order, sf3.init, runs=50, seed=0)
    assert v.p_success == 1.0 and v.left == 0 and v.happenings == len(order)


def test_value_is_at_least_the_open_loop_frequency(sf3):
    # PExec over Γ succeeds whenever Γ runs through without a failure, and more often.
    from olisipo_pgm.data import bundled

    model = load_model(bundled("sf3/p1").model, sf3)
    order = make_planner("tamer").plan(sf3).order(sf3)
    closed = pexec_value(sf3, model, order, sf3.init, runs=4000, seed=2).p_success
    open_loop = simulate_open_loop(sf3, model, order, 4000, seed=2).p_success
    assert closed > open_loop + 0.1


def test_same_seed_same_value_and_horizon_zero(af3_p4):
    problem, model, order = af3_p4
    a = pexec_value(problem, model, order, problem.init, runs=300, seed=9)
    b = pexec_value(problem, model, order, problem.init, runs=300, seed=9)
    assert a == b
    assert pexec_value(problem, model, order, problem.init, horizon=0, runs=10).p_success == 0.0
