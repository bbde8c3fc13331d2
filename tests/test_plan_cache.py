"""The first-plan disk cache (olisipo_pgm.planning.plan_cache): issue 19's start-up target."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from olisipo_pgm.cli import main
from olisipo_pgm.planning import NoPlan, installed_planners, make_planner, parse_plan_text
from olisipo_pgm.planning.plan_cache import first_plan, plan_cache_dir, plan_cache_key
from olisipo_pgm.planning.up_engine import UPPlanner

from examples import AF3_PLAN



@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("OLISIPO_CACHE_DIR", str(tmp_path / "cache"))
    return tmp_path / "cache" / "plans"


def _tamer(monkeypatch, problem, text=AF3_PLAN, timeout=None):
    """A tamer planner whose engine is replaced by a fixed plan; ``calls`` counts the engine's runs."""
    planner = make_planner("tamer", timeout=timeout)
    calls = []

    def fake(request):
        calls.append(request.state)
        return text if isinstance(text, NoPlan) else parse_plan_text(text, problem, "tamer")

    monkeypatch.setattr(planner, "_plan", fake)
    return planner, calls


def _never(monkeypatch, planner):
    def fail(request):
        raise AssertionError("the planner ran although its plan was kept")

    monkeypatch.setattr(planner, "_plan", fail)


def test_a_tamer_plan_is_kept_and_read_back_without_the_planner(af3, cache, monkeypatch):
    planner, calls = _tamer(monkeypatch, af3)
    plan = first_plan(planner, af3)
    assert len(calls) == 1 and plan is not None and len(list(cache.glob("*.json"))) == 1
    again = make_planner("tamer")
    _never(monkeypatch, again)
    kept = first_plan(again, af3)
    assert kept == plan and kept.source == "tamer" and again.last_failure is None


def test_the_key_holds_the_planner_and_its_options(af3, cache, monkeypatch):
    keys = {plan_cache_key(make_planner("tamer"), af3), plan_cache_key(make_planner("tamer", timeout=5), af3),
            plan_cache_key(make_planner("tamer", memory_mib=100), af3)}
    assert len(keys) == 3 and None not in keys
    planner, calls = _tamer(monkeypatch, af3, timeout=5)
    first_plan(planner, af3)
    other, other_calls = _tamer(monkeypatch, af3)
    first_plan(other, af3)   # another timeout: another key, so the planner runs
    assert len(calls) == len(other_calls) == 1


def test_states_failures_and_other_planners_are_not_kept(af3, cache, monkeypatch, tmp_path):
    planner, calls = _tamer(monkeypatch, af3)
    state = frozenset(af3.init)
    first_plan(planner, af3, state)
    first_plan(planner, af3, state)
    assert calls == [state, state] and not cache.exists()
    failing, fails = _tamer(monkeypatch, af3, NoPlan("planner tamer: timeout"))
    assert first_plan(failing, af3) is None and first_plan(failing, af3) is None
    assert len(fails) == 2 and failing.last_failure == "planner tamer: timeout" and not cache.exists()
    plan_file = tmp_path / "p.plan"
    plan_file.write_text(AF3_PLAN)
    assert plan_cache_key(make_planner(plan_file=str(plan_file)), af3) is None
    assert plan_cache_key(UPPlanner("aries"), af3) is None   # not known to be deterministic


@pytest.mark.parametrize("entry", ["{not json", "", '{"format": 1}', '{"format": 1, "source": "tamer", "steps": 3}',
                                   '{"format": 99, "source": "tamer", "steps": []}',
                                   # valid JSON, but the plan no longer solves the problem (a step dropped)
                                   json.dumps({"format": 1, "source": "tamer", "steps": [
                                       [0.0, "(maintain_machine m1)", 1.0, 2]]}),
                                   json.dumps({"format": 1, "source": "tamer", "steps": [
                                       [0.0, "(fly m1)", 1.0, None]]})])
def test_a_corrupt_or_stale_entry_is_ignored_and_replaced(af3, cache, monkeypatch, entry):
    planner, calls = _tamer(monkeypatch, af3)
    path = cache / f"{plan_cache_key(planner, af3)}.json"
    cache.mkdir(parents=True)
    path.write_text(entry)
    plan = first_plan(planner, af3)
    assert len(calls) == 1 and plan is not None and len(plan.steps) == 5
    assert json.loads(path.read_text())["steps"][0][1] == "(maintain_machine m1)"   # rewritten


def test_the_cache_off_keeps_nothing(af3, monkeypatch, tmp_path):
    monkeypatch.setenv("OLISIPO_CACHE_DIR", "off")
    assert plan_cache_dir() is None
    planner, calls = _tamer(monkeypatch, af3)
    first_plan(planner, af3)
    first_plan(planner, af3)
    assert len(calls) == 2


def _run(capsys, *argv):
    assert main(list(argv)) == 0
    return capsys.readouterr().out


def test_plan_prints_the_same_from_the_cache(cache, capsys, monkeypatch):
    fresh = json.loads(_run(capsys, "plan", "sf3/p1", "--json"))
    monkeypatch.setattr(UPPlanner, "_plan", lambda self, request: pytest.fail("tamer ran"))
    kept = json.loads(_run(capsys, "plan", "sf3/p1", "--json"))
    assert kept.pop("solve_seconds") < fresh.pop("solve_seconds") and kept == fresh


def test_evaluate_prints_the_same_numbers_from_the_cache(cache, capsys, monkeypatch):
    monkeypatch.setenv("OLISIPO_CACHE_DIR", "off")
    fresh = _run(capsys, "evaluate", "sf3/p1", "--method", "fast")
    monkeypatch.setenv("OLISIPO_CACHE_DIR", str(cache.parent))
    assert _run(capsys, "evaluate", "sf3/p1", "--method", "fast") == fresh   # fills the cache
    monkeypatch.setattr(UPPlanner, "_plan", lambda self, request: pytest.fail("tamer ran"))
    assert _run(capsys, "evaluate", "sf3/p1", "--method", "fast") == fresh


def test_a_warm_plan_never_imports_unified_planning(cache, capsys):
    assert main(["plan", "sf3/p1"]) == 0   # fills the ground-problem and the plan caches
    capsys.readouterr()
    code = ("import sys; from olisipo_pgm.cli import main; code = main(['plan', 'sf3/p1']);"
            " print('UP' if any(m.startswith('unified_planning') for m in sys.modules) else 'no UP', code)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         env={**os.environ, "OLISIPO_CACHE_DIR": str(cache.parent)}).stdout
    assert out.splitlines()[-1] == "no UP 0"


def test_the_default_planner_choice_is_kept(af3, cache, monkeypatch):
    from olisipo_pgm.planning import registry
    from olisipo_pgm.planning.plan_cache import cached_default_planner

    calls = []
    monkeypatch.setattr(registry, "default_planner", lambda problem: calls.append(1) or ("lpg", "a reason"))
    assert cached_default_planner(af3) == ("lpg", "a reason") == cached_default_planner(af3)
    assert len(calls) == 1
    entry = next(cache.glob("default-*.json"))
    entry.write_text("[1, 2")   # corrupt: asked again
    assert cached_default_planner(af3) == ("lpg", "a reason") and len(calls) == 2
    monkeypatch.setenv("OLISIPO_CACHE_DIR", "off")
    cached_default_planner(af3)
    assert len(calls) == 3


needs_lpg = pytest.mark.skipif("lpg" not in installed_planners(), reason="up-lpg (the lpg extra) is not installed")


@needs_lpg
def test_where_the_default_finds_no_plan_the_other_planner_is_asked_and_kept(cache, capsys, monkeypatch):
    # tamer (the default on sf3's flat types) is made to find no plan; lpg plans sf3 and is kept
    from olisipo_pgm.cli import common
    from olisipo_pgm.data import bundled

    real = common.first_plan_or_none
    asked = []

    def tamer_finds_nothing(planner, problem, state=None):
        asked.append(planner.name)
        if planner.name == "tamer":
            planner.last_failure = "planner tamer: timed out after 60 s"
            return None
        return real(planner, problem, state)

    monkeypatch.setattr(common, "first_plan_or_none", tamer_finds_nothing)
    files = [str(p) for p in bundled("sf3/p1").pddl_paths()]
    assert main(["plan", *files, "--json"]) == 0
    out, err = capsys.readouterr()
    js = json.loads(out)
    assert js["planner"] == "lpg" and asked == ["tamer", "lpg"]
    assert err.strip().splitlines() == [
        "olisipo: tamer, the default planner, found no plan from :init (planner tamer: timed out after 60 s);"
        " asking lpg",
        "olisipo: planner lpg: tamer, the default planner, found no plan from :init (planner tamer: timed out"
        " after 60 s); lpg did (name one with --planner)"]
    assert "found no plan from :init" in js["planner_choice"]
    # the next command asks lpg first, and says why in the same line
    asked.clear()
    assert main(["plan", *files]) == 0
    _, err = capsys.readouterr()
    assert asked == ["lpg"] and err.count("\n") == 1 and "tamer, the default planner, found no plan" in err
    # a planner the user names is never replaced
    asked.clear()
    assert main(["plan", *files, "--planner", "tamer"]) == 1
    assert asked == ["tamer"]


def test_where_no_other_planner_plans_it_the_first_reason_stands(af3, cache):
    from olisipo_pgm.planning.plan_cache import cached_default_planner, fallback_first_plan

    class Failing:
        def __init__(self, name):
            self.name, self.last_failure = name, f"planner {name}: crashed"

    first = Failing("tamer")
    made = []
    plan, planner, because = fallback_first_plan(first, af3, lambda n: made.append(n) or Failing(n),
                                                 lambda p, problem: None)
    assert (plan, planner, because) == (None, first, None) and "tamer" not in made
    assert first.last_failure.startswith("planner tamer: crashed; then planner ")    # every reason, in order
    assert cached_default_planner(af3) == ("tamer", None)     # nothing was kept in place of the choice


@needs_lpg
def test_an_experiment_on_files_uses_the_planner_the_fallback_found(cache, capsys, monkeypatch, tmp_path):
    from olisipo_pgm.cli import common
    from olisipo_pgm.data import bundled

    real = common.first_plan_or_none

    def tamer_finds_nothing(planner, problem, state=None):
        if planner.name == "tamer":
            planner.last_failure = "planner tamer: timed out after 60 s"
            return None
        return real(planner, problem, state)

    monkeypatch.setattr(common, "first_plan_or_none", tamer_finds_nothing)
    b = bundled("sf3/p1")
    domain, problem = (str(p) for p in b.pddl_paths())
    out = tmp_path / "run"
    assert main(["experiment", "--domain", domain, "--problem", problem, "--model", str(b.model), "--trials", "2",
                 "--dispatchers", "esterel", "--out", str(out), "--quiet"]) == 0
    _, err = capsys.readouterr()
    assert "asking lpg" in err and "lpg did" in err
    settings = json.loads((out / "summary.json").read_text())["settings"]
    assert set(settings["planners"].values()) == {"lpg"} and "lpg did" in settings["planner_choice"]["because"]


def test_a_kept_choice_of_a_planner_no_longer_installed_is_chosen_again(af3, cache):
    from olisipo_pgm.planning.plan_cache import cached_default_planner, remember_default_planner

    remember_default_planner(af3, "no-such-planner", "kept after a fallback")
    assert cached_default_planner(af3) == ("tamer", None)
