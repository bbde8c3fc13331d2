"""The Olisipo executor on hand-made observations and in the simulated world."""

from __future__ import annotations

import numpy as np
import pytest

from olisipo_pgm.data import bundled
from olisipo_pgm.errors import ExecutionError
from olisipo_pgm.executor import Decision, Dispatcher, Observation, OlisipoExecutor
from olisipo_pgm.model import ProbabilityModel, load_model
from olisipo_pgm.planning import PlanStep, TimedPlan, parse_plan_text
from olisipo_pgm.pddl import Happening
from olisipo_pgm.search import pgen
from olisipo_pgm.world import World

H = Happening.parse


class FixedPlanner:
    """Returns the same plan every time (or None); counts its calls."""

    name = "fixed"

    def __init__(self, plan):
        self.fixed = plan
        self.calls: list[frozenset[str] | None] = []

    def plan(self, problem, state=None):
        self.calls.append(state)
        return self.fixed


class SF3Planner:
    """A planner for the simple factory: maintain, one after the other, every machine not yet maintained."""

    name = "sf3-fake"

    def __init__(self):
        self.calls: list[frozenset[str] | None] = []

    def plan(self, problem, state=None):
        self.calls.append(state)
        s = problem.init if state is None else state
        todo = [lit.fact for lit in problem.goal if lit.fact not in s]
        steps = []
        for i, fact in enumerate(todo):
            m = fact[1:-1].split()[1]
            if f"(machine_is_working {m})" not in s:
                return None
            steps.append(PlanStep(1.01 * i, f"(go_maintain_machine {m})", 1.0))
        return TimedPlan(tuple(steps), "sf3-fake")


SEQ_SF3 = "0: (go_maintain_machine m1) [1]\n1.01: (go_maintain_machine m2) [1]\n2.02: (go_maintain_machine m3) [1]"


def after(problem, state, *texts):
    """The deterministic successor of ``state`` after the happenings."""
    for t in texts:
        state = problem.successor(state, H(t))
    return state


def test_protocol(sf3):
    ex = OlisipoExecutor(sf3, ProbabilityModel.default(sf3), SF3Planner())
    assert isinstance(ex, Dispatcher) and ex.name == "olisipo"
    assert (ex.happenings, ex.replans, ex.pgen_calls) == (0, 0, 0)


def test_door_found_open_skips_its_opening(load_bundled):
    p = load_bundled("skip_door/r1_w3")
    plan = parse_plan_text("0.0: (navigate mbot wp1 wp2 door1 door2) [1]\n"
                           "1.01: (open_door mbot wp2 door2) [1]\n"
                           "2.02: (navigate mbot wp2 wp3 door2 door3) [1]", p, "door.plan")
    planner = FixedPlanner(plan)
    ex = OlisipoExecutor(p, ProbabilityModel.default(p), planner)
    s = p.init
    d = ex.next(Observation(s, frozenset()))
    assert d == Decision("dispatch", H("start (navigate mbot wp1 wp2 door1 door2)"))
    s = after(p, s, "start (navigate mbot wp1 wp2 door1 door2)")
    d = ex.next(Observation(s, frozenset({"(navigate mbot wp1 wp2 door1 door2)"}), d.happening, True))
    assert d.happening == H("end (navigate mbot wp1 wp2 door1 door2)")
    # the robot arrives and the door is already open (someone opened it)
    s = after(p, s, "end (navigate mbot wp1 wp2 door1 door2)") | {"(door_is_open door2)"}
    d = ex.next(Observation(s, frozenset(), d.happening, True))
    assert d.happening == H("start (navigate mbot wp2 wp3 door2 door3)")
    assert ex.trace[-1].skipped == (H("start (open_door mbot wp2 door2)"), H("end (open_door mbot wp2 door2)"))
    assert ex.trace[-1].layer == 4 and not ex.trace[-1].new_gamma
    s = after(p, s, "start (navigate mbot wp2 wp3 door2 door3)")
    d = ex.next(Observation(s, frozenset({"(navigate mbot wp2 wp3 door2 door3)"}), d.happening, True))
    assert d.happening == H("end (navigate mbot wp2 wp3 door2 door3)")
    s = after(p, s, "end (navigate mbot wp2 wp3 door2 door3)")
    d = ex.next(Observation(s, frozenset(), d.happening, True))
    assert d.kind == "success"
    assert ex.happenings == 4 and ex.replans == 0 and ex.pgen_calls == 1 and len(planner.calls) == 1
    assert "skipped: start (open_door mbot wp2 door2)" in ex.explain()


def test_door_closed_is_opened(load_bundled):
    p = load_bundled("skip_door/r1_w3")
    plan = parse_plan_text("0.0: (navigate mbot wp1 wp2 door1 door2) [1]\n"
                           "1.01: (open_door mbot wp2 door2) [1]\n"
                           "2.02: (navigate mbot wp2 wp3 door2 door3) [1]", p, "door.plan")
    ex = OlisipoExecutor(p, ProbabilityModel.default(p), FixedPlanner(plan))
    s = after(p, p.init, "start (navigate mbot wp1 wp2 door1 door2)", "end (navigate mbot wp1 wp2 door1 door2)")
    ex.next(Observation(p.init, frozenset()))
    ex.next(Observation(after(p, p.init, "start (navigate mbot wp1 wp2 door1 door2)"),
                        frozenset({"(navigate mbot wp1 wp2 door1 door2)"})))
    d = ex.next(Observation(s, frozenset()))
    assert d.happening == H("start (open_door mbot wp2 door2)")


def test_failed_start_is_retried(sf3):
    ex = OlisipoExecutor(sf3, ProbabilityModel.default(sf3), FixedPlanner(parse_plan_text(SEQ_SF3, sf3)))
    d = ex.next(Observation(sf3.init, frozenset()))
    first = d.happening
    assert first.is_start
    for _ in range(3):   # the start fails: nothing changed, nothing executing
        d = ex.next(Observation(sf3.init, frozenset(), first, False))
        assert d.happening == first
        assert ex.trace[-1].repeated == (first,) and ex.trace[-1].layer == 0
    assert ex.pgen_calls == 1 and ex.replans == 0 and ex.happenings == 4


def test_undone_effect_repeats_an_earlier_happening(sf3):
    planner = FixedPlanner(parse_plan_text(SEQ_SF3, sf3))
    ex = OlisipoExecutor(sf3, ProbabilityModel.default(sf3), planner)
    s = sf3.init
    texts = ["start (go_maintain_machine m1)", "end (go_maintain_machine m1)",
             "start (go_maintain_machine m2)", "end (go_maintain_machine m2)"]
    obs = Observation(s, frozenset())
    for t in texts:
        d = ex.next(obs)
        assert d.happening == H(t)
        s = after(sf3, s, t)
        obs = Observation(s, frozenset({H(t).action}) if H(t).is_start else frozenset(), d.happening, True)
    # the world undoes m1's maintenance
    s = s - {"(machine_is_maintained m1)"}
    d = ex.next(Observation(s, frozenset(), d.happening, True))
    assert d.happening == H("start (go_maintain_machine m1)")
    assert ex.trace[-1].layer == 0
    assert ex.trace[-1].repeated == tuple(H(t) for t in texts)
    assert ex.pgen_calls == 1 and ex.replans == 0


def test_goal_already_holding_is_success_without_dispatch(sf3):
    planner = SF3Planner()
    ex = OlisipoExecutor(sf3, ProbabilityModel.default(sf3), planner)
    done = sf3.init | {f"(machine_is_maintained m{i})" for i in (1, 2, 3)}
    d = ex.next(Observation(done, frozenset()))
    assert d.kind == "success" and d.happening is None
    assert ex.happenings == 0 and ex.replans == 0
    with pytest.raises(ExecutionError, match="run is over"):
        ex.next(Observation(done, frozenset()))


def test_stuck_executing_action_is_abandoned_by_a_replan(sf3):
    planner = SF3Planner()
    ex = OlisipoExecutor(sf3, ProbabilityModel.default(sf3), planner)
    ex.next(Observation(sf3.init, frozenset()))
    # m1 executing, but it stopped working (its end can never succeed) although it got maintained
    s = (sf3.init - {"(machine_is_working m1)"}) | {"(machine_is_maintained m1)"}
    d = ex.next(Observation(s, frozenset({"(go_maintain_machine m1)"})))
    assert d.kind == "dispatch" and d.abandon
    assert d.happening.is_start and d.happening.action != "(go_maintain_machine m1)"
    assert ex.replans == 1 and planner.calls[-1] == s and ex.trace[-1].replanned
    # the next observation shows nothing executing: no further abandonment
    d2 = ex.next(Observation(after(sf3, s, str(d.happening)), frozenset({d.happening.action}), d.happening, True))
    assert d2.kind == "dispatch" and not d2.abandon and d2.happening.is_end


def test_failures(sf3):
    # the planner finds no plan at all
    ex = OlisipoExecutor(sf3, ProbabilityModel.default(sf3), FixedPlanner(None))
    d = ex.next(Observation(sf3.init, frozenset()))
    assert d.kind == "failure" and "no plan" in d.reason
    # a machine broke after the first plan: PGen finds nothing, the planner neither
    ex = OlisipoExecutor(sf3, ProbabilityModel.default(sf3), SF3Planner())
    first = ex.next(Observation(sf3.init, frozenset())).happening
    broken = sf3.init - {"(machine_is_working m2)"}
    d = ex.next(Observation(broken, frozenset({first.action}), first, True))
    assert d.kind == "failure" and "from the observed state" in d.reason and ex.replans == 1
    # a planner that keeps returning the same plan, which cannot work from the state: one replan
    stale = FixedPlanner(parse_plan_text(SEQ_SF3, sf3))
    ex = OlisipoExecutor(sf3, ProbabilityModel.default(sf3), stale, max_replans=3)
    d = ex.next(Observation(broken, frozenset()))
    assert d.kind == "failure" and "P(A ∩ G) = 0" in d.reason
    assert ex.replans == 2 and len(stale.calls) == 3 and ex.pgen_calls == 2
    # the replan budget: plans that change every time and never work from the state
    plans = [parse_plan_text(SEQ_SF3, sf3), parse_plan_text(SEQ_SF3.replace("m1", "mx").replace(
        "m3", "m1").replace("mx", "m3"), sf3)]

    class Alternating(FixedPlanner):
        def plan(self, problem, state=None):
            self.calls.append(state)
            return plans[len(self.calls) % 2]

    alt = Alternating(None)
    ex = OlisipoExecutor(sf3, ProbabilityModel.default(sf3), alt, max_replans=3)
    d = ex.next(Observation(broken, frozenset()))
    assert d.kind == "failure" and "more than 3 replans" in d.reason
    assert ex.replans == 3 and len(alt.calls) == 4 and ex.pgen_calls == 4
    # the happening budget
    ex = OlisipoExecutor(sf3, ProbabilityModel.default(sf3), SF3Planner(), max_happenings=2)
    first = ex.next(Observation(sf3.init, frozenset())).happening
    assert ex.next(Observation(sf3.init, frozenset(), first, False)).kind == "dispatch"
    d = ex.next(Observation(sf3.init, frozenset(), first, False))
    assert d.kind == "failure" and "more than 2 happenings" in d.reason and ex.happenings == 2


def test_bad_observations(sf3):
    ex = OlisipoExecutor(sf3, ProbabilityModel.default(sf3), SF3Planner())
    with pytest.raises(ExecutionError, match="unknown fact"):
        ex.next(Observation(frozenset({"(robot_at m1)"}), frozenset()))
    with pytest.raises(ExecutionError, match="durative action"):
        ex.next(Observation(sf3.init, frozenset({"(fly m1)"})))


def run_in_world(problem, model, planner, seed, check_replans=True, **kw):
    """Run one trial; check every dispatch against the executing set and that replans follow PGen failures."""
    world = World(problem, model, np.random.default_rng(seed))
    ex = OlisipoExecutor(problem, model, planner, **kw)
    obs = world.observe()
    while True:
        graph, calls, replans = ex.relaxed_graph, ex.pgen_calls, ex.replans
        executing = frozenset() if ex._abandon else obs.executing
        d = ex.next(obs)
        step = ex.trace[-1]
        if check_replans and graph is not None and step.new_gamma:
            # PGen ran from this observation on the previous Π^f: a replan happened iff it found nothing
            found = pgen(problem, model, graph, obs.state, executing).found
            assert step.replanned == (not found)
            assert ex.replans - replans == (0 if found else ex.pgen_calls - calls - 1)
        if step.replanned:
            assert ex.replans > replans
        if d.kind != "dispatch":
            return ex, d, world
        if d.abandon:
            world.abandon()
        h = d.happening
        if h.is_start:
            assert h.action not in world.executing
        if h.is_end:
            assert h.action in world.executing
        obs = world.dispatch(h)   # raises ExecutionError on a start of an executing action and the like


@pytest.mark.parametrize("name", ["sf3/p1", "sf3/p10"])
def test_simulated_runs_sf3(name, sf3):
    model = load_model(bundled(name).model, sf3)
    kinds = set()
    for seed in range(40):
        ex, d, world = run_in_world(sf3, model, SF3Planner(), seed)
        kinds.add(d.kind)
        assert ex.happenings == world.happenings
        if d.kind == "success":
            assert world.goal_holds() and not world.executing
    assert kinds == {"success", "failure"}


def test_simulated_runs_af3(af3):
    from olisipo_pgm.planning import CachedPlanner, make_planner

    planner = CachedPlanner(make_planner("tamer"))
    model = load_model(bundled("af3/p2").model, af3)
    outcomes = []
    for seed in range(12):
        ex, d, world = run_in_world(af3, model, planner, seed)
        outcomes.append(d.kind)
        if d.kind == "success":
            assert world.goal_holds() and not world.executing
    assert "success" in outcomes


def test_a_plan_that_cannot_succeed_fails_after_one_replan_not_the_whole_budget(sf3):
    """If the planner's plan from the observed state has no order with P(A ∩ G) > 0, asking the
    planner again from the same state would return the same plan: the run fails at once."""
    plan = parse_plan_text(SEQ_SF3, sf3)
    model = ProbabilityModel(successes={"(go_maintain_machine m1)": 0.0}, init=sf3.init)
    planner = FixedPlanner(plan)
    ex = OlisipoExecutor(sf3, model, planner)
    d = ex.next(Observation(sf3.init, frozenset()))
    assert d.kind == "failure" and "P(A ∩ G) = 0" in d.reason
    assert ex.replans == 2 and len(planner.calls) == 3 and ex.happenings == 0
    assert planner.calls == [None, sf3.init, sf3.init]


def test_the_first_plan_is_made_from_the_observed_state_when_it_is_not_init(sf3):
    start = sf3.init | {"(machine_is_maintained m1)"}
    planner = SF3Planner()
    ex = OlisipoExecutor(sf3, ProbabilityModel.default(sf3), planner)
    d = ex.next(Observation(start, frozenset()))
    assert planner.calls == [start]
    assert d.kind == "dispatch" and d.happening.action != "(go_maintain_machine m1)"


@pytest.mark.parametrize("name", ["sf3/p9", "af3/p2"])
def test_a_warm_start_changes_no_decision_and_is_counted(name, load_bundled):
    from olisipo_pgm.planning import CachedPlanner, make_planner

    problem = load_bundled(name.split("/")[0])
    model = load_model(bundled(name).model, problem)
    planner = CachedPlanner(make_planner("tamer"))
    perturbed = 0
    for seed in range(8):
        warm, dw, _ = run_in_world(problem, model, planner, seed, check_replans=False)
        cold, dc, _ = run_in_world(problem, model, planner, seed, check_replans=False, warm_start=False)
        assert [s.decision for s in warm.trace] == [s.decision for s in cold.trace]
        assert [g.nodes for g in warm.gammas] == [g.nodes for g in cold.gammas]
        assert [g.p_success for g in warm.gammas] == [g.p_success for g in cold.gammas]
        for ex in (warm, cold):
            assert len(ex.pgen_stats) == ex.pgen_calls
            assert ex.pgen_nodes == sum(s.expanded for s in ex.pgen_stats)
        perturbed += warm.pgen_calls > 1
    assert perturbed   # some trials called PGen again after a perturbation


def test_a_warm_start_changes_no_order_among_exactly_tied_ones(load_bundled):
    """Powers of two (many exactly tied orders): the warm executor's Γ are the cold one's.

    The previous Γ enters the next search as floors (strict lower bounds); as hints it would win the
    ties and change Γ.
    """
    from dataclasses import replace
    from types import MappingProxyType

    from olisipo_pgm.planning import CachedPlanner, make_planner

    problem = load_bundled("sf3")
    default = ProbabilityModel.default(problem)
    planner = CachedPlanner(make_planner("tamer"))
    calls = 0
    for vals in ((0.5, 0.5, 0.5), (0.25, 0.5, 1.0), (1.0, 0.5, 0.25)):
        # maintenance may be undone (1/4 per layer): observations that no layer of Γ matches, so PGen runs again
        undone = {f: 0.25 for f in problem.facts if f.startswith("(machine_is_maintained")}
        model = replace(default, successes=MappingProxyType(dict(zip(sorted(problem.actions), vals))),
                        disappears=MappingProxyType(undone))
        for seed in range(6):
            warm, _, _ = run_in_world(problem, model, planner, seed, check_replans=False)
            cold, _, _ = run_in_world(problem, model, planner, seed, check_replans=False, warm_start=False)
            assert [g.nodes for g in warm.gammas] == [g.nodes for g in cold.gammas]
            assert [s.decision for s in warm.trace] == [s.decision for s in cold.trace]
            calls += warm.pgen_calls - 1
    assert calls   # failures made the executor search again, warm
