"""Replans without rebuilding (issue 19, item 3): the template against the slow references, seed retries, the cache."""

from __future__ import annotations

import random

import pytest

from olisipo_pgm.errors import PlanError, PlannerError
from olisipo_pgm.planning import (CachedPlanner, LPGPlanner, PlanFilePlanner, Planner, PlanRequest, lpg_binary,
                                  parse_plan_text, problem_from_state)
from olisipo_pgm.planning.lpg import LPG_SEED_RETRIES
from olisipo_pgm.planning.sandbox import _pddl_files
from olisipo_pgm.planning.state import ReplanTemplate, problem_from_state_reference, replan_template

from examples import AF3_PLAN

#: One problem of each bundled family whose replans write PDDL or build a unified-planning problem.
FAMILIES = ("sf3", "af3", "delivery/w4_m3_g2", "skip_door/r1_w3", "ipc/depots/p01", "ipc/driverlog/p01",
            "ipc/floortile/p01", "ipc/matchcellar/p01", "ipc/rovers/p01", "ipc/satellite/p01",
            "ipc/zenotravel/p01")


def _states(problem, n: int, seed: int = 0):
    """``problem.init``, the empty state, every fact, and ``n`` random subsets of the facts."""
    rng = random.Random(seed)
    facts = sorted(problem.facts)
    yield frozenset(problem.init)
    yield frozenset()
    yield frozenset(facts)
    for _ in range(n):
        yield frozenset(f for f in facts if rng.random() < 0.5)


def _writer_text(upp) -> tuple[str, str]:
    from unified_planning.io import PDDLWriter

    w = PDDLWriter(upp)
    return w.get_domain(), w.get_problem()


@pytest.mark.parametrize("name", FAMILIES)
def test_template_problem_equals_the_reference(load_bundled, name):
    problem = load_bundled(name)
    for state in _states(problem, 3):
        fast, slow = problem_from_state(problem, state), problem_from_state_reference(problem, state)
        assert list(fast.initial_values.items()) == list(slow.initial_values.items())
        assert fast == slow


@pytest.mark.parametrize("name", FAMILIES)
def test_template_pddl_is_the_writers_bytes(load_bundled, name):
    problem = load_bundled(name)
    template = replan_template(problem)
    for state in _states(problem, 4, seed=1):
        domain, text = _writer_text(problem_from_state_reference(problem, state))
        assert template.problem_text(state) == text
        assert template.domain() == domain


def test_pddl_files_write_the_template(load_bundled):
    problem = load_bundled("delivery/w4_m3_g2")
    state = frozenset(sorted(problem.facts)[::3])
    domain, text = _writer_text(problem_from_state_reference(problem, state))
    with _pddl_files(PlanRequest(problem, state)) as (d, p, rename):
        assert open(d).read() == domain and open(p).read() == text
        some = next(iter(problem.objects))
        assert rename(some).lower() == some


def test_template_is_built_once_per_problem_and_never_changed(load_bundled):
    problem = load_bundled("af3")
    t = replan_template(problem)
    assert replan_template(problem) is t and isinstance(t, ReplanTemplate)
    before = list(t.up_problem.initial_values.items())
    problem_from_state(problem, frozenset())
    assert list(t.up_problem.initial_values.items()) == before


# -- seed retries ---------------------------------------------------------------------------------

#: The same plan with its last step gone: the goal is not reached.
AF3_SHORT = "\n".join(AF3_PLAN.splitlines()[:-1])


class _Stochastic(Planner):
    """A planner whose attempts ``0 .. bad - 1`` give an invalid plan (or raise ``error``), the rest a valid one."""

    name = "stochastic"

    def __init__(self, bad: int, retries: int, error: Exception | None = None):
        super().__init__()
        self.bad, self.seed_retries, self.error, self.attempts = bad, retries, error, []

    def _plan(self, request):
        self.attempts.append(request.attempt)
        if request.attempt < self.bad:
            if self.error is not None:
                raise self.error
            return parse_plan_text(AF3_SHORT, request.problem, "bad")
        return parse_plan_text(AF3_PLAN, request.problem, "good")


def test_an_invalid_plan_is_retried_and_the_retries_counted(af3):
    p = _Stochastic(bad=2, retries=3)
    assert p.plan(af3) is not None
    assert p.attempts == [0, 1, 2] and p.retries == 2 and p.rejected == 0 and p.last_error is None


def test_retries_are_bounded_and_the_call_rejected(af3):
    p = _Stochastic(bad=10, retries=3)
    with pytest.raises(PlanError, match="goal not reached"):
        p.plan(af3)
    assert p.attempts == [0, 1, 2, 3] and p.retries == 3 and p.rejected == 1
    t = _Stochastic(bad=10, retries=3).tolerant()
    assert t.plan(af3) is None and "goal not reached" in t.last_error
    assert (t.retries, t.rejected) == (3, 1)


def test_a_deterministic_planner_is_not_retried(af3):
    p = _Stochastic(bad=1, retries=0)
    assert p.tolerant().plan(af3) is None
    assert p.attempts == [0] and p.retries == 0 and p.rejected == 1


def test_a_failed_run_is_retried_a_planner_that_cannot_run_is_not(af3):
    crash = PlannerError("planner x failed (status 3)")
    crash.retryable = True
    p = _Stochastic(bad=1, retries=2, error=crash)
    assert p.plan(af3) is not None and p.attempts == [0, 1]
    p = _Stochastic(bad=1, retries=2, error=PlannerError("planner x is not installed"))
    with pytest.raises(PlannerError, match="not installed"):
        p.plan(af3)
    assert p.attempts == [0] and p.rejected == 1


def test_cached_planner_passes_the_counters_on(af3):
    c = CachedPlanner(_Stochastic(bad=1, retries=2).tolerant())
    assert c.plan(af3) is not None and c.plan(af3) is not None
    assert (c.calls, c.misses, c.retries, c.rejected) == (2, 1, 1, 0)


def test_lpg_reruns_with_the_next_seed_after_a_crash(af3, monkeypatch, tmp_path):
    import types

    from olisipo_pgm.planning import lpg

    if lpg.lpg_binary() is None:
        monkeypatch.setattr(lpg, "lpg_binary", lambda: "/bin/false")
    seeds = []

    def fake_run(cmd, cwd, **kwargs):
        seeds.append(int(cmd[cmd.index("-seed") + 1]))
        if len(seeds) == 1:   # the first seed's search crashes
            return types.SimpleNamespace(timed_out=False, over_limit=False, returncode=3, stdout="", stderr="boom")
        with open(f"{cwd}/plan", "w") as fh:
            fh.write("; a plan\n" + AF3_PLAN)
        return types.SimpleNamespace(timed_out=False, over_limit=False, returncode=0, stdout="", stderr="")

    monkeypatch.setattr(lpg, "run_in_group", fake_run)
    p = LPGPlanner(seed=5)
    assert p.seed_retries == LPG_SEED_RETRIES > 0
    assert p.plan(af3) is not None
    assert seeds == [5, 6] and p.retries == 1 and p.rejected == 0
    seeds.clear()
    p = LPGPlanner(seed=5, seed_retries=0)
    with pytest.raises(PlannerError, match="status 3"):
        p.plan(af3)
    assert seeds == [5]
    with pytest.raises(PlannerError, match="seed retries"):
        LPGPlanner(seed_retries=-1)


# -- unified-planning's second opinion --------------------------------------------------------------


def test_trials_use_our_validator_only_unless_asked(af3, monkeypatch, tmp_path):
    from olisipo_pgm.planning import validation

    asked = []
    monkeypatch.setattr(validation, "_validate_with_up", lambda *a: asked.append(a))
    path = tmp_path / "af3.plan"
    path.write_text(AF3_PLAN)
    p = PlanFilePlanner(path)
    assert p.plan(af3, in_trial=True) is not None and asked == []
    assert p.plan(af3) is not None and len(asked) == 1          # outside a trial: asked (a short plan)
    p.up_validate = True
    assert p.plan(af3, in_trial=True) is not None and len(asked) == 2
    p.up_validate = False
    assert p.plan(af3) is not None and len(asked) == 2


# -- the per-worker cache -------------------------------------------------------------------------


def _outcomes(problem, model, planner, dispatcher: str, trials: int, name: str):
    from olisipo_pgm.dispatch import make_dispatcher
    from olisipo_pgm.experiment import run_trial, trial_seed

    return [run_trial(problem, model, lambda: make_dispatcher(dispatcher, problem, model, planner, 10, 200),
                      trial_seed(0, name, k), name=name, trial=k).to_json() for k in range(trials)]


def _same_with_and_without_cache(load_bundled, name: str, planner: str, dispatcher: str, trials: int) -> None:
    from olisipo_pgm.data import bundled
    from olisipo_pgm.model import ProbabilityModel, load_model
    from olisipo_pgm.planning import make_planner

    problem = load_bundled(name)
    b = bundled(name)
    model = ProbabilityModel.default(problem) if b.model is None else load_model(b.model, problem)
    cached = CachedPlanner(make_planner(planner).tolerant())
    with_cache = _outcomes(problem, model, cached, dispatcher, trials, name)
    assert cached.hits > 0   # the cache answered some calls
    assert with_cache == _outcomes(problem, model, make_planner(planner).tolerant(), dispatcher, trials, name)


@pytest.mark.parametrize("dispatcher", ["olisipo", "esterel"])
def test_trial_outcomes_are_the_same_with_and_without_the_cache(load_bundled, dispatcher):
    _same_with_and_without_cache(load_bundled, "af3/p4", "tamer", dispatcher, 2)


@pytest.mark.slow
@pytest.mark.parametrize("dispatcher", ["olisipo", "esterel"])
def test_lpg_trial_outcomes_are_the_same_with_and_without_the_cache(load_bundled, dispatcher):
    # LPG with its seed retries: still a function of the state
    _same_with_and_without_cache(load_bundled, "ipc/depots/p01", "lpg", dispatcher, 12)


@pytest.mark.parametrize("choice, asked", [("auto", 1), ("always", 1), ("never", 0)])
def test_check_asks_unified_planning_as_up_validate_says(monkeypatch, tmp_path, capsys, choice, asked):
    from olisipo_pgm.cli import main
    from olisipo_pgm.planning import validation

    calls = []
    monkeypatch.setattr(validation, "_validate_with_up", lambda *a: calls.append(a))
    path = tmp_path / "af3.plan"
    path.write_text(AF3_PLAN)
    assert main(["check", "af3", "--plan", str(path), "--up-validate", choice]) == 0
    assert len(calls) == asked
    assert "valid" in capsys.readouterr().out


def test_up_validate_refuses_an_unknown_choice_in_one_line(capsys):
    from olisipo_pgm.cli import main

    with pytest.raises(SystemExit) as e:
        main(["plan", "af3", "--up-validate", "sometimes"])
    assert e.value.code == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "up-validate" in err


# -- instances that break their own over-all condition --------------------------------------------


@pytest.mark.parametrize("name", FAMILIES)
def test_only_delivery_has_self_contradictory_bindings(load_bundled, name):
    t = replan_template(load_bundled(name))
    assert t.exclusions == ([("wait_load_at_machine", "r", "h")] if name.startswith("delivery/") else [])


def test_a_rerun_domain_is_stricter_and_nothing_else(load_bundled):
    problem = load_bundled("delivery/w4_m3_g2")
    t = replan_template(problem)
    plain, rerun = t.domain(), t.domain(rerun=True)
    assert "(not (= ?r ?h))" in rerun and "(not (= ?r ?h))" not in plain
    # only conditions at start (and the requirements they need) are added: every plan of the rerun
    # domain is one of the original's
    added = [line for line in rerun.splitlines() if line not in plain.splitlines()]
    assert "(at start (robot_at ?r ?w))" in " ".join(added)   # ditch's over-all condition, also at its start
    assert all(line.strip().startswith("(at start") or ":requirements" in line for line in added), added
    with _pddl_files(PlanRequest(problem, None), rerun=True) as (d, p, _):
        assert open(d).read() == rerun and open(p).read() == t.problem_text(problem.init)
    with _pddl_files(PlanRequest(problem, None)) as (d, p, rename):
        assert rename is None and d == str(problem.domain_path)


def test_a_rerun_domain_plans_what_lpg_got_wrong(load_bundled):
    # a state the world perturbed, where LPG-td's plan from the plain domain starts ditch and moves the
    # robot away while ditch needs it there; from the rerun domain its plan is valid
    if lpg_binary() is None:
        pytest.skip("up-lpg is not installed")
    problem = load_bundled("delivery/w4_m3_g2")
    state = frozenset({
        "(asked_unload robot1)", "(delivery_destination wp2)", "(delivery_destination wp3)", "(localised robot0)",
        "(localised robot1)", "(localised robot2)", "(machine_off machine0)", "(machine_off machine1)",
        "(nocarrying_order robot0)", "(nocarrying_order robot1)", "(robot_at robot0 machine2)",
        "(robot_at robot1 machine2)", "(robot_at robot2 machine2)", "(undocked robot0)", "(undocked robot1)",
        "(undocked robot2)"})
    lpg = LPGPlanner(seed_retries=0)
    assert lpg.plan(problem, state, in_trial=True) is None and "invalid plan" in lpg.last_error
    lpg = LPGPlanner()
    assert lpg.plan(problem, state, in_trial=True) is not None and lpg.retries >= 1


@pytest.mark.slow   # a closed loop with tamer: about 10 s on a loaded machine
def test_simulate_json_reports_the_planner_calls(capsys):
    import json

    from olisipo_pgm.cli import main

    assert main(["simulate", "sf3/p1", "--dispatcher", "esterel", "--trials", "3", "--json", "--quiet"]) in (0, 1)
    out = json.loads(capsys.readouterr().out)
    planner = out["planner"]
    assert set(planner) == {"calls", "cache_hits", "retries", "rejected"}
    assert planner["calls"] >= 3 and planner["cache_hits"] >= 2 and planner["retries"] == planner["rejected"] == 0
