"""Trials, seeds, metrics, parallel runs and the results file of the experiment."""

from __future__ import annotations

import csv
import json

import pytest
from scipy.stats import norm
from statsmodels.stats.proportion import proportion_confint

from olisipo_pgm import experiment as E
from olisipo_pgm.data import DATA_DIR
from olisipo_pgm.errors import InputError
from olisipo_pgm.experiment import (TrialOutcome, bundled_config, file_config, improvement_interval,
                                    make_dispatcher, read_outcomes, run_experiment, run_trial, summarise, trial_seed,
                                    wilson_interval)
from olisipo_pgm.model import ProbabilityModel
from olisipo_pgm.planning import CachedPlanner, make_planner


@pytest.mark.parametrize("k,n", [(0, 10), (1, 10), (250, 2000), (459, 2000), (1999, 2000), (2000, 2000),
                                 (3, 7)])
def test_wilson_matches_statsmodels(k, n):
    alpha = 2 * (1 - norm.cdf(E.Z_PAPER))      # statsmodels takes alpha; this alpha gives z = 1.9599
    lo, hi = proportion_confint(k, n, alpha=alpha, method="wilson")
    assert wilson_interval(k, n) == pytest.approx((lo, hi), abs=1e-12)


def test_wilson_and_improvement_reproduce_table1():
    from olisipo_pgm.report import paper_summaries

    rows = list(csv.DictReader(open(DATA_DIR / "results" / "table1_derived.csv")))
    assert len(rows) == 18
    ours = {s.name: s for s in paper_summaries()}
    for r in rows:
        s = ours[f"{r['domain'].lower()}/{r['problem']}"]
        for d in ("esterel", "olisipo"):
            x = s.dispatchers[d]
            assert x.trials == int(r[f"{d}_trials"]) and x.successes == int(r[f"{d}_successes"])
            lo, hi = x.wilson
            assert (lo + hi) / 2 == pytest.approx(float(r[f"{d}_wilson_center"]), abs=5e-5)
            assert (hi - lo) / 2 == pytest.approx(float(r[f"{d}_wilson_halfwidth"]), abs=5e-5)
            assert x.mean_replans_success == pytest.approx(float(r[f"{d}_mean_replans_success"]), abs=5e-4)
            assert x.mean_happenings_success == pytest.approx(float(r[f"{d}_mean_actions_success"]), abs=5e-4)
            assert x.mean_happenings_failure == pytest.approx(float(r[f"{d}_mean_actions_failure"]), abs=5e-4)
        lo, hi = s.improvement()
        assert lo == pytest.approx(float(r["improvement_low"]), abs=2e-4)
        assert hi == pytest.approx(float(r["improvement_high"]), abs=2e-4)


def test_improvement_is_the_difference_of_the_intervals():
    assert improvement_interval((0.3, 0.5), (0.1, 0.2)) == pytest.approx((0.1, 0.4))


def test_trial_seeds_are_keyed_and_distinct():
    s = {tuple(trial_seed(3, n, k).generate_state(4)) for n in ("sf3/p1", "sf3/p2") for k in range(50)}
    assert len(s) == 100
    assert tuple(trial_seed(3, "sf3/p1", 7).generate_state(4)) != tuple(trial_seed(4, "sf3/p1", 7).generate_state(4))


def test_common_random_numbers_across_dispatchers(sf3):
    # With an uncertain initial belief, trial k draws the same initial state for every dispatcher.
    model = ProbabilityModel(initial={"(machine_is_working m1)": 0.5, "(machine_is_maintained m2)": 0.5},
                             init=sf3.init)
    planner = CachedPlanner(make_planner("tamer"))
    per_trial = []
    for k in range(12):
        starts = set()
        for d in ("esterel", "sequential", "olisipo"):
            worlds = []
            run_trial(sf3, model, lambda: make_dispatcher(d, sf3, model, planner), trial_seed(0, "x", k),
                      world_out=worlds)
            starts.add(worlds[0].initial_state)
        assert len(starts) == 1
        per_trial.append(starts.pop())
    assert len(set(per_trial)) > 1           # the belief is really drawn, differently per trial


def test_trial_outcome_round_trips_through_json():
    o = TrialOutcome("sf3/p1", "olisipo", 4, False, 2, 17, "no plan", 9)
    assert TrialOutcome.from_json(json.loads(json.dumps(o.to_json()))) == o


def test_summarise_counts_and_means():
    outs = [TrialOutcome("p", "esterel", 0, True, 1, 8), TrialOutcome("p", "esterel", 1, True, 0, 6),
            TrialOutcome("p", "esterel", 2, False, 3, 4)]
    (s,) = summarise(outs)
    x = s.dispatchers["esterel"]
    assert (x.trials, x.successes) == (3, 2)
    assert x.mean_replans_success == 0.5 and x.mean_happenings_success == 7 and x.mean_happenings_failure == 4
    assert x.replans_success == {1: 1, 0: 1} and x.happenings_failure == {4: 1}
    assert s.improvement() is None


def _key(outcomes):
    return sorted((o.problem, o.dispatcher, o.trial, o.success, o.replans, o.happenings) for o in outcomes)


def test_run_experiment_writes_every_trial(tmp_path):
    configs = [bundled_config("sf3/p1"), bundled_config("af3/p5")]
    r = run_experiment(configs, ["esterel", "sequential"], trials=6, seed=1, workers=1, out=tmp_path)
    assert r.ran == 24 and len(r.outcomes) == 24
    lines = (tmp_path / "trials.jsonl").read_text().splitlines()
    assert len(lines) == 24 and _key(read_outcomes(tmp_path / "trials.jsonl")) == _key(r.outcomes)
    assert [s.name for s in r.summaries] == ["sf3/p1", "af3/p5"]
    assert list(r.summaries[0].dispatchers) == ["esterel", "sequential"]
    assert r.timing.trials == 24 and r.timing.total > 0
    js = r.to_json()
    d = js["problems"][0]["dispatchers"]["esterel"]
    assert set(d) >= {"trials", "successes", "wilson", "mean_replans_success", "mean_happenings_success",
                      "mean_happenings_failure"}


def test_existing_results_are_never_overwritten_silently(tmp_path):
    c = [bundled_config("sf3/p1")]
    run_experiment(c, ["esterel"], trials=3, seed=0, out=tmp_path)
    before = (tmp_path / "trials.jsonl").read_text()
    with pytest.raises(InputError, match="--resume"):
        run_experiment(c, ["esterel"], trials=3, seed=0, out=tmp_path)
    assert (tmp_path / "trials.jsonl").read_text() == before
    with pytest.raises(InputError, match="cannot resume"):
        run_experiment(c, ["esterel"], trials=3, seed=5, out=tmp_path, resume=True)
    r = run_experiment(c, ["esterel"], trials=2, seed=0, out=tmp_path, overwrite=True)
    assert len((tmp_path / "trials.jsonl").read_text().splitlines()) == 2 and r.ran == 2


def test_resume_runs_only_the_missing_trials_and_gives_the_same_numbers(tmp_path):
    c = [bundled_config("sf3/p6")]
    full = run_experiment(c, ["esterel", "sequential"], trials=12, seed=3, out=tmp_path / "full")
    run_experiment(c, ["esterel", "sequential"], trials=5, seed=3, out=tmp_path / "part")
    # An interrupted write leaves half a line at the end: it is dropped, that trial runs again.
    with open(tmp_path / "part" / "trials.jsonl", "a") as fh:
        fh.write('{"problem": "sf3/p6", "dispatcher": "es')
    r = run_experiment(c, ["esterel", "sequential"], trials=12, seed=3, out=tmp_path / "part", resume=True)
    assert r.ran == 14
    assert _key(r.outcomes) == _key(full.outcomes)
    assert len((tmp_path / "part" / "trials.jsonl").read_text().splitlines()) == 24


def test_a_failing_trial_keeps_the_earlier_results(tmp_path, monkeypatch):
    real = E._run_chunk
    calls = []

    def flaky(*args):
        calls.append(1)
        if len(calls) == 3:
            raise RuntimeError("boom")
        return real(*args)

    monkeypatch.setattr(E, "_run_chunk", flaky)
    with pytest.raises(RuntimeError, match="boom"):
        run_experiment([bundled_config("sf3/p1")], ["esterel"], trials=8, seed=0, out=tmp_path, chunk_size=2)
    kept = read_outcomes(tmp_path / "trials.jsonl")
    assert len(kept) == 4 and sorted(o.trial for o in kept) == [0, 1, 2, 3]
    monkeypatch.setattr(E, "_run_chunk", real)
    r = run_experiment([bundled_config("sf3/p1")], ["esterel"], trials=8, seed=0, out=tmp_path, resume=True)
    assert r.ran == 4 and len(r.outcomes) == 8


def test_bad_arguments(tmp_path):
    with pytest.raises(InputError, match="unknown dispatcher"):
        run_experiment([bundled_config("sf3/p1")], ["rosplan"], trials=1, out=tmp_path)
    with pytest.raises(InputError, match="backend"):
        run_experiment([bundled_config("sf3/p1")], ["esterel"], trials=1, out=tmp_path, backend="spark")
    with pytest.raises(InputError, match="same name"):
        run_experiment([bundled_config("sf3/p1")] * 2, ["esterel"], trials=1, out=tmp_path)


@pytest.mark.slow
def test_one_or_two_workers_give_the_same_numbers(tmp_path):
    configs = [bundled_config("sf3/p1"), bundled_config("af3/p1")]
    ds = ["olisipo", "esterel"]
    one = run_experiment(configs, ds, trials=16, seed=7, workers=1, out=tmp_path / "one")
    two = run_experiment(configs, ds, trials=16, seed=7, workers=2, out=tmp_path / "two", chunk_size=3)
    assert _key(one.outcomes) == _key(two.outcomes)
    assert [s.to_json() for s in one.summaries] == [s.to_json() for s in two.summaries]


@pytest.mark.slow
def test_dask_backend_on_a_local_cluster(tmp_path):
    distributed = pytest.importorskip("distributed")
    configs = [bundled_config("sf3/p1")]
    local = run_experiment(configs, ["esterel", "sequential"], trials=8, seed=2, out=tmp_path / "local")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                                  dashboard_address=None) as cluster:
        r = run_experiment(configs, ["esterel", "sequential"], trials=8, seed=2, backend="dask",
                           scheduler=cluster.scheduler_address, out=tmp_path / "dask", chunk_size=3)
    assert _key(r.outcomes) == _key(local.outcomes)


def test_dask_backend_needs_a_scheduler(tmp_path):
    pytest.importorskip("distributed")
    with pytest.raises(InputError, match="scheduler"):
        run_experiment([bundled_config("sf3/p1")], ["esterel"], trials=2, backend="dask", out=tmp_path)


def _sf3_plan_text(sf3) -> str:
    from olisipo_pgm.planning import make_planner

    plan = make_planner("tamer").plan(sf3)
    return "".join(f"{s.time}: {s.action} [{s.duration}]\n" for s in plan.steps)


def test_a_planner_that_fails_inside_trials_is_no_plan_and_the_run_goes_on(tmp_path, sf3):
    # docs/MODEL.md section 8: the first plan (from the original files) is fine; every replan (from a
    # problem file written for the observed state) crashes.  Each trial that needs a replan fails
    # with the planner's error as its reason; the run completes every trial.
    import sys

    from olisipo_pgm.data import bundled

    plan = tmp_path / "good.plan"
    plan.write_text(_sf3_plan_text(sf3))
    script = tmp_path / "planner.py"
    original = str(bundled("sf3").problem)
    script.write_text(
        "import sys, shutil\n"
        f"if sys.argv[2] == {original!r}:\n"
        f"    print(open({str(plan)!r}).read())\n"
        "else:\n"
        "    sys.stderr.write('segmentation fault (simulated)\\n'); sys.exit(139)\n")
    b = bundled("sf3/p1")
    config = file_config(str(b.domain), str(b.problem), str(b.model), name="sf3/crashing",
                         planner_cmd=f"{sys.executable} {script} {{domain}} {{problem}}")
    r = run_experiment([config], ["olisipo", "esterel"], trials=30, seed=1, out=tmp_path / "out")
    assert len(r.outcomes) == 60
    failed = [o for o in r.outcomes if not o.success and o.replans > 0]
    assert failed, "some trial must have needed a replan"
    assert all("segmentation fault (simulated)" in (o.reason or "") or "status 139" in (o.reason or "")
               for o in failed)


def test_a_worker_keeps_child_planner_processes_for_its_last_configurations_only(monkeypatch):
    # every configuration's planner stays loaded with its plans; only the most recent keep their forked child
    import olisipo_pgm.experiment as experiment

    monkeypatch.setattr(experiment, "_WORKER", {})
    monkeypatch.setattr(experiment, "LIVE_PLANNERS", 2)
    loaded = []
    for name in ("sf3/p1", "sf3/p2", "sf3/p3"):
        problem, _, planner = experiment._load(experiment.bundled_config(name))
        assert planner.plan(problem) is not None   # forks the engine's child
        loaded.append((problem, planner))
    engines = [p.inner.planner.planner for _, p in loaded]   # _TimedPlanner > CachedPlanner > Tolerant > UPPlanner
    assert [len(e._processes) for e in engines] == [0, 1, 1]
    problem, planner = loaded[0]
    before = planner.calls
    assert planner.plan(problem) is not None and planner.misses == 1   # the cached plan, no new child needed
    assert planner.calls == before + 1 and len(engines[0]._processes) == 0
    for e in engines:
        e.close()


def test_a_configuration_bounds_every_planner_call_by_the_command_line_s_defaults():
    # the Python API's runs (verification scripts, a user's run_experiment) are bounded as the CLI's are:
    # with no timeout a tamer replan of a misspecified belief planned for minutes
    from olisipo_pgm.planning import DEFAULT_PLANNER_MEMORY, DEFAULT_PLANNER_TIMEOUT

    c = bundled_config("sf3/p1")
    assert (c.planner_timeout, c.planner_memory) == (DEFAULT_PLANNER_TIMEOUT, DEFAULT_PLANNER_MEMORY)
