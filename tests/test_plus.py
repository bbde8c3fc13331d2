"""Olisipo-plus: goal orders, staged plans, finishing before a replan, legality and reproducibility."""

from __future__ import annotations

import pytest

from olisipo_pgm.data import bundled
from olisipo_pgm.dispatch import DISPATCHERS, Observation, make_dispatcher
from olisipo_pgm.experiment import bundled_config, run_experiment, run_trial, trial_seed
from olisipo_pgm.model import ProbabilityModel, load_model
from olisipo_pgm.pddl import parse_literal
from olisipo_pgm.planning import CachedPlanner, make_planner, validate_plan
from olisipo_pgm.plus import OlisipoPlusExecutor, goal_orders, goal_problem, staged_plan


@pytest.fixture(scope="module")
def planner():
    return CachedPlanner(make_planner("tamer"))


def test_registered_and_made_through_the_registry(af3, planner):
    assert "olisipo-plus" in DISPATCHERS
    d = make_dispatcher("olisipo-plus", af3, ProbabilityModel.default(af3), planner, max_replans=3,
                        max_happenings=50, rollouts=64, budget=1.0)
    assert isinstance(d, OlisipoPlusExecutor)
    assert (d.max_replans, d.max_happenings, d.rollouts, d.budget) == (3, 50, 64, 1.0)
    # an option another dispatcher takes is dropped; a name no dispatcher takes is a typo
    e = make_dispatcher("esterel", af3, ProbabilityModel.default(af3), planner, rollouts=64)
    assert e.name == "esterel"
    from olisipo_pgm.errors import InputError
    with pytest.raises(InputError, match="unknown dispatcher option pgen_budget"):
        make_dispatcher("olisipo", af3, ProbabilityModel.default(af3), planner, pgen_budget=1.0)


def test_goal_orders():
    g = [parse_literal(f"(done {x})") for x in "abcd"]
    assert goal_orders(g[:1]) == [] and goal_orders([]) == []
    orders = goal_orders(g[:3])
    assert len(orders) == 6 and len(set(orders)) == 6 and all(len(o) == 2 for o in orders)
    assert goal_orders(g) == [(x,) for x in g]          # 4! > 6: each goal first


def test_goal_problem_plans_for_its_own_goal(af3, planner):
    m3 = parse_literal("(machine_is_maintained m3)")
    sub = goal_problem(af3, [m3])
    assert sub.goal == (m3,) and af3.goal != sub.goal
    assert goal_problem(af3, [m3]) is sub                 # cached: a CachedPlanner recognises it
    plan = planner.plan(sub, af3.init)
    assert plan is not None
    assert af3.run(plan.order(af3), require_goal=False).state >= {"(machine_is_maintained m3)"}
    assert not any("maintain_machine m1" in s.action or "maintain_machine m2" in s.action for s in plan.steps)


def test_staged_plan_reaches_the_goals_in_the_order_asked(af3, planner):
    order = [parse_literal("(machine_is_maintained m3)"), parse_literal("(machine_is_maintained m1)")]
    plan = staged_plan(af3, planner, af3.init, order)
    assert plan is not None
    validate_plan(plan, af3, af3.init)                     # a valid plan of the whole problem
    maint = [s.action for s in sorted(plan.steps, key=lambda s: s.time) if "maintain" in s.action]
    assert maint == ["(maintain_machine m3)", "(maintain_machine m1)", "(maintain_machine m2)"]


def test_first_plan_is_chosen_among_goal_orders_and_explained(af3, planner):
    model = load_model(bundled("af3/p4").model, af3)
    ex = OlisipoPlusExecutor(af3, model, planner, rollouts=256, leave_states=8)
    d = ex.next(Observation(af3.init, frozenset()))
    assert d.kind == "dispatch"
    choice = ex.choices[0]
    # the planner's plan and six goal orders, each with PGen's order and, where it differs, its own
    assert 7 <= len(choice.candidates) <= 14
    best = max(v for _, v, _ in choice.candidates)
    assert choice.candidates[choice.chosen][1] == best
    assert ex.planner_queries >= 7 and "planning at step 0" in ex.explain()


def test_finishes_a_move_instead_of_abandoning_it(af3, planner):
    model = load_model(bundled("af3/p1").model, af3)
    ex = OlisipoPlusExecutor(af3, model, planner, rollouts=0)
    ex.next(Observation(af3.init, frozenset()))
    # A move to m2 is under way before m1 was maintained: no order of the plan (which never comes
    # back to m1) can reach the goal, and abandoning the move would leave the robot nowhere.
    move = "(go_to_machine m1 m2)"
    state = frozenset(f"(machine_is_working m{i})" for i in (1, 2, 3))
    d = ex.next(Observation(state, frozenset({move}), af3.actions[move].start, True))
    assert d.kind == "dispatch" and str(d.happening) == f"end {move}" and not d.abandon
    assert ex.finished == 1 and ex.replans == 0


def test_a_violation_ends_with_its_execution(af3, planner):
    # A violated action abandoned at a replan and started again is not violated any more.
    model = load_model(bundled("af3/p1").model, af3)
    ex = OlisipoPlusExecutor(af3, model, planner, rollouts=0)
    ex.next(Observation(af3.init, frozenset()))
    act = "(maintain_machine m1)"
    ex._violated.add(act)
    ex.next(Observation(af3.init, frozenset({act}), af3.actions[act].start, True))
    assert act not in ex._violated


def test_shared_searches_are_safe_in_threads(af3, planner):
    # Trials of one process may run in threads (dask): the PGens olisipo-plus shares must not be
    # entered twice at once.
    import threading

    model = load_model(bundled("af3/p4").model, af3)
    errors = []

    def run(k):
        try:
            run_trial(af3, model, lambda: OlisipoPlusExecutor(af3, model, planner, rollouts=32, leave_states=2),
                      trial_seed(9, "threads", k))
        except Exception as exc:   # noqa: BLE001 - any exception is the failure under test
            errors.append(repr(exc))

    threads = [threading.Thread(target=run, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []


def test_does_not_end_an_action_whose_over_all_condition_failed(af3, planner):
    model = load_model(bundled("af3/p1").model, af3)
    ex = OlisipoPlusExecutor(af3, model, planner, rollouts=0)
    ex.next(Observation(af3.init, frozenset()))
    act = "(maintain_machine m1)"
    broken = af3.init - {"(machine_is_working m1)"}       # the over-all (machine_is_working m1) failed
    d = ex.next(Observation(broken, frozenset({act}), af3.actions[act].start, True))
    assert ex.finished == 0
    assert d.kind == "failure" or d.abandon or str(d.happening) != f"end {act}"


@pytest.mark.parametrize("name", ["sf3/p1", "af3/p4", "af3/p8"])
def test_never_dispatches_an_illegal_happening(name, load_bundled, planner):
    # The world raises on the start of an executing action or the end of one that is not executing.
    b = bundled(name)
    problem = load_bundled(name.split("/")[0])
    model = load_model(b.model, problem)
    for k in range(60):
        o = run_trial(problem, model, lambda: OlisipoPlusExecutor(problem, model, planner, rollouts=64,
                                                                  leave_states=4),
                      trial_seed(3, name, k))
        assert o.dispatcher == "olisipo-plus" and o.happenings <= 200


@pytest.mark.slow   # two experiments, one with a worker pool (5 s)
def test_same_seed_same_outcomes_for_any_worker_count(tmp_path):
    configs = [bundled_config("af3/p2")]
    opts = {"rollouts": 64, "leave_states": 4}
    # 16 trials in chunks of 2: each of the two workers meets observations the other cached (the bug
    # this catches is a per-process cache whose hits differ from a fresh choice)
    one = run_experiment(configs, ["olisipo-plus"], trials=16, seed=5, workers=1, out=tmp_path / "a",
                         dispatcher_options=opts)
    two = run_experiment(configs, ["olisipo-plus"], trials=16, seed=5, workers=2, out=tmp_path / "b",
                         dispatcher_options=opts, chunk_size=2)
    assert one.outcomes == two.outcomes


@pytest.mark.slow
@pytest.mark.parametrize("name", ["sf3/p1", "sf3/p7", "sf3/p9"])
def test_the_ceiling_bounds_every_dispatcher(name, tmp_path):
    # docs/MODEL.md section 7: no dispatcher beats the optimal give-up policy of the same world.
    # Each dispatcher's successes must not lie above the Wilson interval (z = 3.29, so that a
    # false alarm is rare) around the ceiling.
    from olisipo_pgm.experiment import wilson_interval

    r = run_experiment([bundled_config(name)], ["olisipo", "olisipo-plus", "esterel"], trials=300, seed=11,
                       out=tmp_path, ceiling=True, dispatcher_options={"rollouts": 128, "leave_states": 8})
    (s,) = r.summaries
    assert s.ceiling is not None and 0.3 < s.ceiling.p_optimal_give_up < 0.6
    for d, x in s.dispatchers.items():
        lo, _ = wilson_interval(x.successes, x.trials, z=3.29)
        assert lo <= s.ceiling.p_optimal_give_up, (d, x.successes, x.trials, s.ceiling)
        assert s.ratio(d) == x.rate / s.ceiling.p_optimal_give_up
