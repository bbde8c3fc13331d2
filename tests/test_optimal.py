"""The ceiling (docs/MODEL.md section 7): hand-solved values, a slow reference, the dispatcher in the world."""

from __future__ import annotations

import itertools
import json
import math
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest

from olisipo_pgm import optimal
from olisipo_pgm.cli import main
from olisipo_pgm.data import bundled
from olisipo_pgm.dispatch import DISPATCHERS, Observation, make_dispatcher
from olisipo_pgm.errors import InputError
from olisipo_pgm.experiment import run_trial, trial_seed, wilson_interval
from olisipo_pgm.model import ProbabilityModel, load_model
from olisipo_pgm.optimal import OptimalDispatcher, OptimumTooLargeError, solve_optimum
from olisipo_pgm.pddl import HappeningKind, load_problem

DATA = Path(__file__).parent / "data"
CEILING = DATA / "ceiling"
Z_WIDE = 3.3        # a false alarm about once in a thousand runs of the suite


def tiny():
    p = load_problem(CEILING / "domain.pddl", CEILING / "problem.pddl")
    return p, load_model(CEILING / "model.yaml", p)


def af2():
    p = load_problem(bundled("af3").domain, CEILING / "af2.pddl")
    return p, load_model(CEILING / "af2.yaml", p)


def load(name):
    b = bundled(name)
    p = load_problem(*b.pddl_paths())
    return p, load_model(b.model, p)


# ------------------------------------------------------------------------------------------------
# A slow, readable reference: the world of docs/MODEL.md section 4 enumerated successor by successor
# ------------------------------------------------------------------------------------------------


class Reference:
    """``V_k(state, executing, violated)`` by memoised recursion over explicit successor states."""

    def __init__(self, problem, model, give_up):
        self.p, self.m, self.give_up = problem, model, give_up
        self.facts = problem.facts
        self.value = lru_cache(maxsize=None)(self._value)
        self.reaches = lru_cache(maxsize=None)(self._reaches)

    def happenings(self, ex):
        for a in self.p.actions.values():
            if not a.durative:
                yield a.start
            else:
                yield a.end if a.name in ex else a.start

    def outcomes(self, s, ex, vi, h):
        """Every (probability, state, executing, violated) after dispatching ``h``."""
        p, m = self.p, self.m
        a = h.action
        ok = all(lit.holds(s) for lit in p.conditions(h))
        if h.kind is HappeningKind.END:
            p_ok = 1.0 if ok and a not in vi else 0.0
        else:
            p_ok = m.success(a) if ok else 0.0
        out = []
        for success, q in ((True, p_ok), (False, 1.0 - p_ok)):
            if q == 0:
                continue
            eff = {}
            if success:
                for lit in p.effects(h):        # deletes first, so that an add wins
                    if not lit.positive:
                        eff[lit.fact] = 1.0 - m.effect(a, lit.fact)
                for lit in p.effects(h):
                    if lit.positive:
                        eff[lit.fact] = m.effect(a, lit.fact)
            p_true = [eff[f] if f in eff else (1.0 - m.disappear(f) if f in s else m.appear(f))
                      for f in self.facts]
            if h.kind is HappeningKind.START:
                ex2 = ex | {a} if success else ex
            elif h.kind is HappeningKind.END:
                ex2 = ex - {a}
            else:
                ex2 = ex
            vi2 = vi - {a} if h.kind is HappeningKind.END else vi
            for bits in itertools.product((True, False), repeat=len(self.facts)):
                pr = q * math.prod(pt if b else 1.0 - pt for pt, b in zip(p_true, bits))
                if pr == 0:
                    continue
                s2 = frozenset(f for f, b in zip(self.facts, bits) if b)
                vi3 = vi2 | {b for b in ex2 if not all(lit.holds(s2) for lit in p.invariants(b))}
                out.append((pr, s2, frozenset(ex2), frozenset(vi3)))
        return out

    def _reaches(self, s, ex):
        """Deterministic semantics, over-all literals ignored: can the goal be reached with nothing executing?"""
        p = self.p
        seen, todo = {(s, ex)}, [(s, ex)]
        while todo:
            s1, e1 = todo.pop()
            if p.goal_holds(s1) and not e1:
                return True
            for h in self.happenings(e1):
                if not all(lit.holds(s1) for lit in p.conditions(h)):
                    continue
                e2 = e1 | {h.action} if h.kind is HappeningKind.START else (
                    e1 - {h.action} if h.kind is HappeningKind.END else e1)
                nxt = (p.successor(s1, h), frozenset(e2))
                if nxt not in seen:
                    seen.add(nxt)
                    todo.append(nxt)
        return False

    def dead(self, s, ex):
        return not self.reaches(s, ex) and not self.reaches(s, frozenset())

    def q_values(self, k, s, ex, vi):
        return {h: sum(pr * self.value(k - 1, *o) for pr, *o in self.outcomes(s, ex, vi, h))
                for h in self.happenings(ex)}

    def _value(self, k, s, ex, vi):
        if self.p.goal_holds(s) and not ex:
            return 1.0
        if self.give_up and self.dead(s, ex):
            return 0.0
        if k == 0:
            return 0.0
        return max(self.q_values(k, s, ex, vi).values(), default=0.0)

    def initial(self, k):
        total = 0.0
        for bits in itertools.product((True, False), repeat=len(self.facts)):
            pr = math.prod(self.m.belief(f) if b else 1.0 - self.m.belief(f) for f, b in zip(self.facts, bits))
            if pr:
                total += pr * self.value(k, frozenset(f for f, b in zip(self.facts, bits) if b),
                                         frozenset(), frozenset())
        return total


def toy():
    """The toy domain (instantaneous actions, negative conditions, start deletes) with made-up rates."""
    p = load_problem(DATA / "toy" / "domain.pddl", DATA / "toy" / "problem.pddl")
    m = ProbabilityModel(
        successes={"(add_p)": 0.6, "(use_p)": 0.7, "(over_p)": 0.8, "(del_r)": 0.9},
        effects={("(add_p)", "(p)"): 0.7, ("(del_p)", "(p)"): 0.6, ("(over_p)", "(s)"): 0.9},
        appears={"(p)": 0.1, "(r)": 0.05, "(s)": 0.02},
        disappears={"(p)": 0.15, "(q)": 0.05, "(r)": 0.1},
        initial={"(p)": 0.3}, init=p.init)
    return p, m


# ------------------------------------------------------------------------------------------------
# Values
# ------------------------------------------------------------------------------------------------


def test_hand_solved_values():
    """One action ``work``: at start and over all (ready), at end (done) with 0.8; success 0.5.

    ready: appear 0.2, disappear 0.1; belief(ready) = 0.5; goal (done).  Write V_k(r, d, status).

    * k=1: from (1, 0, idle) the start cannot reach the goal in one step: 0.  From (r, 0, running)
      the end succeeds (not violated) and sets done with 0.8: 0.8.  Violated: the end fails: 0.
    * k=2: (1, 0, idle): the start succeeds with 0.5; ready stays true with 0.9 (else the over-all
      check records a violation, value 0): 0.5 * 0.9 * 0.8 = 0.36; the failed start leaves (r', 0,
      idle) with V_1 = 0.  (0, 0, idle): the start fails: 0.
    * k=3: (1, 0, idle): success branch 0.5 * 0.9 * V_2(1, 0, running) = 0.5 * 0.9 * 0.8 = 0.36
      (V_2(r, 0, running) = 0.8: the end; a violated run's end fails, then 0); failure branch
      0.5 * (0.9 * V_2(1, 0, idle) + 0.1 * V_2(0, 0, idle)) = 0.5 * 0.9 * 0.36 = 0.162: 0.522.
      (0, 0, idle) without stopping rule: the start fails, ready appears with 0.2: 0.2 * 0.36 = 0.072;
      with the stopping rule it is a dead end (nothing can make ready true): 0.
    * Initial values: horizon 2: 0.5 * 0.36 = 0.18 both; horizon 3: p_optimal = 0.5 * 0.522 +
      0.5 * 0.072 = 0.297, p_optimal_give_up = 0.5 * 0.522 = 0.261.
    """
    p, m = tiny()
    assert solve_optimum(p, m, horizon=1).p_optimal == 0.0
    r2 = solve_optimum(p, m, horizon=2)
    assert r2.p_optimal == pytest.approx(0.18, abs=1e-12)
    assert r2.p_optimal_give_up == pytest.approx(0.18, abs=1e-12)
    r3 = solve_optimum(p, m, horizon=3)
    assert r3.p_optimal == pytest.approx(0.297, abs=1e-12)
    assert r3.p_optimal_give_up == pytest.approx(0.261, abs=1e-12)
    assert (r3.configurations, r3.fact_vectors, r3.states) == (3, 4, 10)   # running needs ready
    pol = r3.policy
    assert pol.is_dead_end(frozenset(), frozenset())
    assert not pol.is_dead_end(frozenset(), frozenset({"(work)"}))     # its end still makes done
    assert str(pol.decide({"(ready)"}, (), (), 3)) == "start (work)"
    assert pol.decide(frozenset(), (), (), 3) is None                  # a dead end: give up
    assert pol.decide({"(done)"}, (), (), 3) is None                   # success


@pytest.mark.parametrize("case,horizon", [("tiny", 5), ("toy", 4), ("sf3/p1", 3), ("sf3/p7", 3), ("af2", 2)])
def test_against_the_slow_reference(case, horizon):
    p, m = {"tiny": tiny, "toy": toy, "af2": af2}.get(case, lambda: load(case))()
    r = solve_optimum(p, m, horizon=horizon)
    for give_up, value in ((True, r.p_optimal_give_up), (False, r.p_optimal)):
        ref = Reference(p, m, give_up)
        assert value == pytest.approx(ref.initial(horizon), abs=1e-12)


@pytest.mark.parametrize("case", ["toy", "sf3/p1", pytest.param("af2", marks=pytest.mark.slow)])   # af2: 5 s
def test_policy_and_dead_ends_against_the_reference(case):
    """Every decision reaches the reference's best value; dead ends agree everywhere."""
    p, m = {"toy": toy, "af2": af2}.get(case, lambda: load(case))()
    horizon = 2
    r = solve_optimum(p, m, horizon=horizon)
    ref = Reference(p, m, True)
    rng = np.random.default_rng(5)
    facts = p.facts
    names = [a.name for a in p.actions.values() if a.durative]
    checked = 0
    for _ in range(120):
        s = frozenset(f for f in facts if rng.random() < 0.5)
        ex = frozenset(a for a in names if rng.random() < 0.3)
        # Violated: every running action whose over-all literals fail, and by chance some others that have some.
        vi = frozenset(a for a in ex if not all(lit.holds(s) for lit in p.invariants(a))
                       or (p.invariants(a) and rng.random() < 0.3))
        try:
            dead = r.policy.is_dead_end(s, ex)
        except ValueError:
            continue        # an action that can never start
        assert dead == ref.dead(s, ex)
        k = int(rng.integers(1, horizon + 1))
        h = r.policy.decide(s, ex, vi, k)
        if h is None:
            assert (p.goal_holds(s) and not ex) or dead
            continue
        q = ref.q_values(k, s, ex, vi)
        assert q[h] == pytest.approx(max(q.values()), abs=1e-9)
        checked += 1
    assert checked > 20


def test_direct_path_equals_the_inverse_path(monkeypatch):
    p, m = af2()
    fast = solve_optimum(p, m, horizon=12)
    optimal._TABLE_CACHE.clear()
    monkeypatch.setattr(optimal, "_INVERSE_MIN", 2.0)      # never invert: S_h W straight from W
    slow = solve_optimum(p, m, horizon=12)
    optimal._TABLE_CACHE.clear()
    assert slow.p_optimal == pytest.approx(fast.p_optimal, abs=1e-12)
    assert slow.p_optimal_give_up == pytest.approx(fast.p_optimal_give_up, abs=1e-12)


@pytest.mark.parametrize("case", ["sf3/p1", "sf3/p10", "af2"])
def test_monotone_in_the_horizon_and_give_up_below(case):
    p, m = af2() if case == "af2" else load(case)
    r = solve_optimum(p, m, horizon=100, keep_policy=False)
    values = [r.by_horizon[k] for k in sorted(r.by_horizon)]
    for a, b in zip(values, values[1:]):
        assert b.p_optimal >= a.p_optimal - 1e-12
        assert b.p_optimal_give_up >= a.p_optimal_give_up - 1e-12
    for v in values:
        assert v.p_optimal >= v.p_optimal_give_up - 1e-12
    assert 0.0 < r.p_optimal_give_up < r.p_optimal <= 1.0
    only = solve_optimum(p, m, horizon=100, give_up=True, keep_policy=False)
    assert only.p_optimal is None and only.p_optimal_give_up == pytest.approx(r.p_optimal_give_up, abs=1e-12)


def test_deterministic_model_is_certain(sf3):
    r = solve_optimum(sf3, ProbabilityModel.default(sf3), horizon=6)
    assert r.p_optimal == pytest.approx(1.0) and r.p_optimal_give_up == pytest.approx(1.0)
    assert solve_optimum(sf3, ProbabilityModel.default(sf3), horizon=5).p_optimal == 0.0   # 6 needed


# ------------------------------------------------------------------------------------------------
# Limits and bad input
# ------------------------------------------------------------------------------------------------


def test_size_limit_refusal():
    p, m = af2()
    with pytest.raises(OptimumTooLargeError) as e:
        solve_optimum(p, m, horizon=3, limit=1000)
    msg = str(e.value)
    assert "task2" in msg and "9,216" in msg and "1,000" in msg
    assert isinstance(e.value, InputError)


def test_bad_arguments(sf3):
    m = ProbabilityModel.default(sf3)
    with pytest.raises(InputError):
        solve_optimum(sf3, m, horizon=-1)
    with pytest.raises(InputError):
        solve_optimum(sf3, m, give_up="sometimes")
    r = solve_optimum(sf3, m, horizon=4)
    with pytest.raises(ValueError):
        r.policy.decide(sf3.init, (), (), 5)                 # above the horizon
    with pytest.raises(ValueError):
        r.policy.decide({"(nonsense)"}, (), (), 2)


# ------------------------------------------------------------------------------------------------
# The dispatcher in the world
# ------------------------------------------------------------------------------------------------


def run_optimal(p, m, name, trials, max_happenings=200):
    outcomes = []
    for k in range(trials):
        o = run_trial(p, m, lambda: make_dispatcher("optimal", p, m, None, max_happenings=max_happenings),
                      trial_seed(0, name, k), name=name, trial=k)
        outcomes.append(o)
    return outcomes


def test_registered_and_counts():
    assert "optimal" in DISPATCHERS
    p, m = load("sf3/p1")
    d = make_dispatcher("optimal", p, m, None, max_happenings=30)
    assert isinstance(d, OptimalDispatcher) and d.name == "optimal"
    dec = d.next(Observation(p.init, frozenset()))
    assert dec.kind == "dispatch" and d.happenings == 1 and d.replans == 0 and d.plans == 0
    # The policy is solved once per process per (problem, model, horizon).
    assert make_dispatcher("optimal", p, m, None, max_happenings=30).policy is d.policy


def test_dispatcher_declares_success_and_dead_ends():
    p, m = tiny()
    d = OptimalDispatcher(p, m, max_happenings=5)
    assert d.next(Observation(frozenset({"(done)"}), frozenset())).kind == "success"
    dec = OptimalDispatcher(p, m, max_happenings=5).next(Observation(frozenset(), frozenset()))
    assert dec.kind == "failure" and dec.reason.startswith("dead end")


def test_dispatcher_tracks_violations_from_observations():
    """A running action whose over-all literal failed stays violated until it ends."""
    p, m = tiny()
    d = OptimalDispatcher(p, m, max_happenings=10)
    d.next(Observation(frozenset({"(ready)"}), frozenset()))
    d.next(Observation(frozenset(), frozenset({"(work)"})))         # ready lost: violated
    assert d._violated == {"(work)"}
    d.next(Observation(frozenset({"(ready)"}), frozenset({"(work)"})))  # back, but still violated
    assert d._violated == {"(work)"}
    d.next(Observation(frozenset({"(ready)"}), frozenset()))
    assert d._violated == frozenset()


def check_monte_carlo(name, p, m, trials, max_happenings=200):
    r = optimal.cached_optimum(p, m, max_happenings)
    outcomes = run_optimal(p, m, name, trials, max_happenings)       # the world raises on an illegal happening
    wins = sum(o.success for o in outcomes)
    lo, hi = wilson_interval(wins, trials, Z_WIDE)
    print(f"{name}: {wins}/{trials} successes, Wilson z={Z_WIDE} [{lo:.4f}, {hi:.4f}],"
          f" p_optimal_give_up {r.p_optimal_give_up:.4f}")
    assert lo <= r.p_optimal_give_up <= hi, (name, wins, trials, r.p_optimal_give_up)
    assert all(o.happenings <= max_happenings for o in outcomes)


def test_monte_carlo_sf3_p1():
    p, m = load("sf3/p1")
    check_monte_carlo("sf3/p1", p, m, 1000)


def test_monte_carlo_af2():
    p, m = af2()
    check_monte_carlo("af2", p, m, 600)


@pytest.mark.slow
def test_monte_carlo_af3_p1():
    # The full AF3 world (2,985,984 states, self-moves included) against its exact ceiling.  Horizon
    # 40, not the experiment's 200: solving AF3 with its policy kept takes ~7 times as long at 200
    # (3 minutes, where the trials take seconds), and the value barely moves (0.41189 at 40, 0.41202
    # at 200).  The world and the policy meet the same states either way; the saving pays for 1000
    # trials instead of 600 (a half-width of 0.05 at z = 3.3).
    p, m = load("af3/p1")
    check_monte_carlo("af3/p1", p, m, 1000, max_happenings=40)


# ------------------------------------------------------------------------------------------------
# The command line
# ------------------------------------------------------------------------------------------------


def test_cli_json(capsys):
    assert main(["optimum", "sf3/p1", "--horizon", "50", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) >= {"p_optimal", "p_optimal_give_up", "by_horizon", "states", "seconds", "first_decisions"}
    assert sorted(out["by_horizon"]) == ["20", "50"]
    assert out["p_optimal"] >= out["p_optimal_give_up"] > 0
    assert out["first_decisions"][0]["happening"].startswith("start (go_maintain_machine m")
    assert out["first_decisions_end"] == "success" and len(out["first_decisions"]) == 6


def test_cli_text_and_paths(capsys):
    args = ["optimum", str(CEILING / "domain.pddl"), str(CEILING / "problem.pddl"), "--model",
            str(CEILING / "model.yaml"), "--horizon", "3"]
    assert main(args) == 0
    out = capsys.readouterr().out
    assert "p_optimal_give_up 0.261000" in out and "p_optimal 0.297000" in out


def test_cli_bad_input(capsys):
    with pytest.raises(SystemExit) as e:            # argparse refuses the flag, in one line
        main(["optimum", "sf3/p1", "--horizon", "-2"])
    assert e.value.code == 2
    assert main(["optimum", "sf3"]) == 2           # no probability file
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2


# ------------------------------------------------------------------------------------------------
# Horizons of any size (issue 21.4): the fixpoint, or lower bounds at the iteration's limit
# ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("case", ["tiny", "toy"])
def test_a_huge_horizon_stops_at_the_fixpoint_with_the_values_of_every_horizon_past_it(case):
    p, m = {"tiny": tiny, "toy": toy}[case]()
    big = solve_optimum(p, m, horizon=10 ** 30)
    assert big.fixpoint is not None and big.iterations == big.fixpoint < 10 ** 30
    for h in (big.fixpoint, big.fixpoint + 7):   # the whole iteration, step by step, gives the same bits
        r = solve_optimum(p, m, horizon=h)
        assert (r.p_optimal, r.p_optimal_give_up) == (big.p_optimal, big.p_optimal_give_up)
        assert r.by_horizon[h] == big.by_horizon[10 ** 30]
    s = frozenset(p.init)
    assert big.policy.decide(s, (), (), 10 ** 30) == solve_optimum(p, m, horizon=big.fixpoint + 7).policy.decide(
        s, (), (), big.fixpoint + 7)


def test_a_horizon_past_the_iteration_s_limit_gives_lower_bounds(monkeypatch, capsys):
    import olisipo_pgm.optimal as optimal
    from olisipo_pgm.cli import main

    p, m = toy()
    exact = solve_optimum(p, m, horizon=10 ** 9)
    monkeypatch.setattr(optimal, "MAX_ITERATIONS", 3)
    r = solve_optimum(p, m, horizon=10 ** 9)
    assert r.fixpoint is None and r.iterations == 3
    three = solve_optimum(p, m, horizon=3)
    assert (r.p_optimal, r.p_optimal_give_up) == (three.p_optimal, three.p_optimal_give_up)
    assert r.p_optimal <= exact.p_optimal and r.p_optimal_give_up <= exact.p_optimal_give_up
    assert main(["optimum", "sf3/p1", "--horizon", str(10 ** 30)]) == 0
    assert "stopped after 3 happenings (the limit of the iteration) without reaching the values' fixpoint: the" \
           f" values are lower bounds of horizon {10 ** 30}'s" in capsys.readouterr().out
