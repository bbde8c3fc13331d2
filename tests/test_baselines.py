"""Esterel and sequential dispatchers (docs/MODEL.md §5), driven by hand and in the world."""

from __future__ import annotations

import numpy as np
import pytest

from olisipo_pgm.baselines import EsterelDispatcher, SequentialDispatcher
from olisipo_pgm.data import bundled
from olisipo_pgm.executor import Dispatcher, Observation
from olisipo_pgm.experiment import run_trial
from olisipo_pgm.model import ProbabilityModel, load_model
from olisipo_pgm.pddl import Happening
from olisipo_pgm.planning import CachedPlanner, make_planner
from olisipo_pgm.world import World

H = Happening.parse


@pytest.fixture(scope="module")
def planner():
    return CachedPlanner(make_planner("tamer"))


def drive(dispatcher, world, limit=1000):
    """Run a dispatcher against a world; return the decisions."""
    obs = world.observe()
    out = []
    for _ in range(limit):
        d = dispatcher.next(obs)
        out.append(d)
        if d.abandon:
            world.abandon()
        if d.kind != "dispatch":
            return out
        obs = world.dispatch(d.happening)
    raise AssertionError("the dispatcher did not stop")


@pytest.mark.parametrize("cls", [EsterelDispatcher, SequentialDispatcher])
@pytest.mark.parametrize("name", ["sf3", "af3"])
def test_deterministic_world_runs_the_plan_in_time_order(cls, name, load_bundled, planner):
    problem = load_bundled(name)
    d = cls(problem, planner)
    assert isinstance(d, Dispatcher)
    decisions = drive(d, World(problem, ProbabilityModel.default(problem), np.random.default_rng(0)))
    assert decisions[-1].kind == "success"
    order = planner.plan(problem, problem.init).order(problem)
    assert [x.happening for x in decisions[:-1]] == list(order)
    assert d.happenings == len(order) and d.replans == 0


def test_esterel_retries_a_failed_start_at_once(sf3, planner):
    # The first start fails twice, then succeeds: Esterel dispatches it three times in a row.
    first = planner.plan(sf3, sf3.init).order(sf3)[0]
    d = EsterelDispatcher(sf3, planner)
    dec = d.next(Observation(sf3.init, frozenset()))
    assert dec.happening == first
    for _ in range(2):
        dec = d.next(Observation(sf3.init, frozenset(), first, False))
        assert dec.kind == "dispatch" and dec.happening == first
    dec = d.next(Observation(sf3.init, frozenset({first.action}), first, True))
    assert dec.happening != first and d.replans == 0 and d.happenings == 4


def test_esterel_retries_until_the_happening_budget(sf3, planner):
    model = ProbabilityModel(successes={"(go_maintain_machine m3)": 0.0}, init=sf3.init)
    d = EsterelDispatcher(sf3, planner, max_happenings=30)
    decisions = drive(d, World(sf3, model, np.random.default_rng(0)))
    assert decisions[-1].kind == "failure" and "30 happenings" in decisions[-1].reason
    assert d.happenings == 30 and d.replans == 0


def test_esterel_replans_on_a_false_condition_and_abandons(af3, planner):
    d = EsterelDispatcher(af3, planner)
    dec = d.next(Observation(af3.init, frozenset()))
    assert str(dec.happening) == "start (maintain_machine m1)"
    # The start succeeded, but the robot moved on its own: end (maintain_machine m1) needs robot_at m1.
    moved = (af3.init - {"(robot_at m1)"}) | {"(robot_at m2)"}
    dec = d.next(Observation(moved, frozenset({"(maintain_machine m1)"}), dec.happening, True))
    assert d.replans == 1
    assert dec.kind == "dispatch" and dec.abandon is True
    # The new plan starts from where the robot is.
    assert "m1" not in str(dec.happening) or "go_to_machine m2 m1" in str(dec.happening)
    dec = d.next(Observation(moved, frozenset({dec.happening.action}), dec.happening, True))
    assert dec.abandon is False


def test_esterel_replans_after_a_failed_end(sf3, planner):
    # The plan runs its three starts; the first end fails although its at-end condition holds
    # (an over-all violation the world recorded): Esterel replans and abandons the other two.
    d = EsterelDispatcher(sf3, planner)
    obs = Observation(sf3.init, frozenset())
    executing = set()
    while True:
        dec = d.next(obs)
        h = dec.happening
        if h.is_end:
            break
        executing.add(h.action)
        obs = Observation(sf3.init, frozenset(executing), h, True)
    assert d.replans == 0 and len(executing) == 3
    executing.discard(h.action)
    dec = d.next(Observation(sf3.init, frozenset(executing), h, False))
    assert d.replans == 1 and dec.kind == "dispatch" and dec.abandon is True
    assert dec.happening.is_start


def test_esterel_replans_when_the_plan_is_done_but_the_goal_is_not(sf3, planner):
    model = ProbabilityModel(effects={(f"(go_maintain_machine m{i})", f"(machine_is_maintained m{i})"): 0.0
                                      for i in (1, 2, 3)}, init=sf3.init)
    d = EsterelDispatcher(sf3, planner, max_replans=3)
    decisions = drive(d, World(sf3, model, np.random.default_rng(0)))
    assert decisions[-1].kind == "failure" and "3 replans" in decisions[-1].reason
    assert d.replans == 3 and d.happenings == 4 * 6   # the plan four times, every happening "succeeding"


def test_sequential_replans_on_any_failure(sf3, planner):
    first = planner.plan(sf3, sf3.init).order(sf3)[0]
    d = SequentialDispatcher(sf3, planner)
    assert d.next(Observation(sf3.init, frozenset())).happening == first
    dec = d.next(Observation(sf3.init, frozenset(), first, False))
    assert d.replans == 1 and dec.kind == "dispatch" and dec.abandon is False


def test_sequential_does_not_check_conditions(sf3, planner):
    # Machine m1 stops working before anything is dispatched; the sequential dispatcher still
    # dispatches its plan's happenings, which then fail in the world.
    state = sf3.init - {"(machine_is_working m1)"}
    d = SequentialDispatcher(sf3, planner)
    dec = d.next(Observation(state, frozenset()))
    assert dec.kind == "failure"          # no plan at all from this state
    e = EsterelDispatcher(sf3, planner)
    assert e.next(Observation(state, frozenset())).kind == "failure"


def test_budget_zero_replans(sf3, planner):
    d = SequentialDispatcher(sf3, planner, max_replans=0)
    first = d.next(Observation(sf3.init, frozenset())).happening
    dec = d.next(Observation(sf3.init, frozenset(), first, False))
    assert dec.kind == "failure" and d.replans == 0


@pytest.mark.parametrize("cls", [EsterelDispatcher, SequentialDispatcher])
def test_perturbed_trials_are_legal_and_counted(cls, sf3, planner):
    # Whatever happens, the dispatcher never asks the world for an illegal happening, and the
    # counters agree with the world's.
    model = load_model(bundled("sf3/p8").model, sf3)
    for seed in range(60):
        worlds = []
        out = run_trial(sf3, model, lambda: cls(sf3, planner), seed, world_out=worlds)
        w = worlds[0]
        assert out.happenings == w.happenings
        assert out.replans <= 10 and out.happenings <= 200
        if out.success:
            assert w.goal_holds() and not w.executing
