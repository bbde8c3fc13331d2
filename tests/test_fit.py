"""Fitting the model from traces: the round trip from a known model, the trace format, the CLI."""

from __future__ import annotations

import json

import pytest
from scipy.stats import binom

from olisipo_pgm.data import bundled
from olisipo_pgm.errors import InputError
from olisipo_pgm.fit import fit_model, read_traces, simulate_traces, write_traces
from olisipo_pgm.model import load_model
from olisipo_pgm.planning import parse_plan_text

PLANS = {
    "sf3": "0.0: (go_maintain_machine m1) [1.0]\n0.0: (go_maintain_machine m2) [1.0]\n"
           "0.0: (go_maintain_machine m3) [1.0]\n",
    "af3": "0.0: (maintain_machine m1) [1.0]\n1.01: (go_to_machine m1 m2) [1.0]\n"
           "2.02: (maintain_machine m2) [1.0]\n3.03: (go_to_machine m2 m3) [1.0]\n"
           "4.04: (maintain_machine m3) [1.0]\n",
}


def _setup(name, load_bundled):
    problem = load_bundled(name)
    truth = load_model(bundled(name).model, problem)
    return problem, truth, parse_plan_text(PLANS[name.split("/")[0]], problem).order(problem)


def _truth(truth, p):
    if p.kind == "success":
        return truth.success(p.key)
    if p.kind == "effect":
        i = p.key.index(") ") + 1
        return truth.effect(p.key[:i], p.key[i + 1:])
    return {"appear": truth.appear, "disappear": truth.disappear, "initial": truth.belief}[p.kind](p.key)


def _coverage(name, load_bundled, seeds, trials=2000):
    """(misses, intervals) over the informed parameters whose true value is strictly between 0 and 1."""
    problem, truth, order = _setup(name, load_bundled)
    misses = total = 0
    for seed in seeds:
        fit = fit_model(problem, simulate_traces(problem, truth, order, trials, seed))
        for p in fit.parameters:
            if not p.informed:
                continue
            t = _truth(truth, p)
            if t in (0.0, 1.0):   # a degenerate truth is always observed exactly: k = 0 or k = n
                assert p.estimate == t, (p, t)
                continue
            total += 1
            misses += not (p.low <= t <= p.high)
    return misses, total


def _consistent_with_95(misses, total):
    lo, hi = binom.ppf(0.0005, total, 0.05), binom.ppf(0.9995, total, 0.05)
    return lo <= misses <= hi


@pytest.mark.parametrize("name", ["sf3/p1", "af3/p1"])
def test_round_trip_one_fit_of_2000_trials(name, load_bundled):
    misses, total = _coverage(name, load_bundled, [2021])
    print(f"{name}: {total - misses}/{total} intervals cover the truth")
    assert total >= 10 and misses <= binom.ppf(0.9995, total, 0.05)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["sf3/p1", "af3/p1"])
def test_round_trip_coverage_rate_is_95_percent(name, load_bundled):
    misses, total = _coverage(name, load_bundled, range(10))
    print(f"{name}: coverage {(total - misses) / total:.3f} over {total} intervals")
    assert _consistent_with_95(misses, total), (misses, total)


def test_uninformed_parameters_are_reported_and_left_out(load_bundled):
    problem, truth, order = _setup("af3/p1", load_bundled)
    fit = fit_model(problem, simulate_traces(problem, truth, order, 50, 3))
    names = {(p.kind, p.key) for p in fit.uninformed}
    assert ("success", "(go_to_machine m3 m1)") in names     # never tried by the plan
    assert "(go_to_machine m3 m1)" not in fit.model.successes
    assert "(maintain_machine m1)" in fit.model.successes


def test_yaml_is_a_probability_file_and_prior_shrinks(load_bundled, tmp_path):
    problem, truth, order = _setup("sf3/p1", load_bundled)
    recs = simulate_traces(problem, truth, order, 100, 5)
    fit = fit_model(problem, recs)
    path = tmp_path / "m.yaml"
    path.write_text(fit.to_yaml())
    back = load_model(path, problem)
    for p in fit.parameters:
        if p.kind == "success" and p.informed:
            assert back.success(p.key) == pytest.approx(p.estimate)
    bayes = fit_model(problem, recs, prior=(1.0, 1.0))
    p, q = fit.parameter("success", "(go_maintain_machine m1)"), bayes.parameter("success", "(go_maintain_machine m1)")
    assert q.estimate == pytest.approx((p.k + 1) / (p.n + 2)) and q.low < q.estimate < q.high


def test_trace_files_round_trip_and_bad_lines(load_bundled, tmp_path):
    problem, truth, order = _setup("sf3/p1", load_bundled)
    recs = simulate_traces(problem, truth, order, 30, 1)
    d = tmp_path / "traces"
    d.mkdir()
    write_traces(d / "a.jsonl", recs[:40])
    write_traces(d / "b.jsonl", recs[40:])
    back = read_traces(d, problem)
    assert fit_model(problem, back).to_json() == fit_model(problem, recs).to_json()
    bad = tmp_path / "bad.jsonl"
    bad.write_text(json.dumps(recs[0]) + "\n" + '{"trial": 1, "happening": "start (nothing)", "succeeded": true,'
                   ' "before": [], "after": []}\n')
    with pytest.raises(InputError, match=r"bad\.jsonl:2: 'happening': expected a happening"):
        read_traces(bad, problem)
    bad.write_text("{not json\n")
    with pytest.raises(InputError, match=r"bad\.jsonl:1:2: expected one JSON object per line"):
        read_traces(bad, problem)
    with pytest.raises(InputError, match="no such file or directory"):
        read_traces(tmp_path / "absent.jsonl", problem)


def test_cli_fit(load_bundled, tmp_path, capsys):
    from olisipo_pgm.cli import main

    problem, truth, order = _setup("sf3/p1", load_bundled)
    traces = write_traces(tmp_path / "t.jsonl", simulate_traces(problem, truth, order, 200, 9))
    out = tmp_path / "fitted.yaml"
    assert main(["fit", str(traces), "--domain", "sf3", "--out", str(out), "--json"]) == 0
    got = json.loads(capsys.readouterr().out)
    assert got["trials"] == 200 and out.is_file()
    assert load_model(out, problem).success("(go_maintain_machine m1)") == pytest.approx(
        next(p["estimate"] for p in got["parameters"] if p["key"] == "(go_maintain_machine m1)"))
    assert main(["fit", str(traces), "--domain", "sf3", "--out", str(out), "--prior", "1,1"]) == 0
    assert "Beta" in capsys.readouterr().out
    assert main(["fit", str(traces), "--domain", "sf3", "--out", str(out), "--prior", "0,1"]) == 2
    assert "--prior" in capsys.readouterr().err


def test_shared_parameters_pool_the_ground_counts(load_bundled):
    problem, truth, order = _setup("sf3/p1", load_bundled)
    recs = simulate_traces(problem, truth, order, 300, 4)
    ground = fit_model(problem, recs)
    shared = fit_model(problem, recs, share="schema")
    p = shared.parameter("success", "go_maintain_machine")
    parts = [ground.parameter("success", f"(go_maintain_machine m{i})") for i in (1, 2, 3)]
    assert (p.k, p.n) == (sum(q.k for q in parts), sum(q.n for q in parts))
    assert all(shared.model.success(f"(go_maintain_machine m{i})") == p.estimate for i in (1, 2, 3))
    d = shared.parameter("disappear", "machine_is_working")
    assert d.n == sum(ground.parameter("disappear", f"(machine_is_working m{i})").n for i in (1, 2, 3))
    with pytest.raises(InputError, match="--share"):
        fit_model(problem, recs, share="predicate")


@pytest.mark.parametrize("name", ["sf3/p1", "af3/p1"])
def test_fitted_model_predicts_the_true_worlds_success_rate(name, load_bundled):
    """P(A ∩ G) of the plan under the fitted model lies in the 99.9 % interval of the true world's rate."""
    from olisipo_pgm.evaluator import evaluate_order
    from olisipo_pgm.fit import wilson_interval
    from olisipo_pgm.world import simulate_open_loop

    problem, truth, order = _setup(name, load_bundled)
    fitted = fit_model(problem, simulate_traces(problem, truth, order, 2000, 77)).model
    runs = simulate_open_loop(problem, truth, order, 4000, seed=78)
    lo, hi = wilson_interval(runs.successes, runs.trials, z=3.2905)
    predicted = evaluate_order(problem, fitted, order).p_success
    assert lo <= predicted <= hi, (predicted, lo, hi)
    lo, hi = wilson_interval(runs.all_succeeded, runs.trials, z=3.2905)
    assert lo <= evaluate_order(problem, fitted, order).p_actions <= hi


@pytest.mark.slow
def test_experiment_with_the_fitted_model_matches_the_true_models_rates():
    """Fit from closed-loop traces; the experiment with the fitted model has the true one's success rates.

    And the control: a fit dragged by a strong wrong prior is caught by the same comparison.
    """
    import importlib.util
    import sys
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "verification" / "fit_round_trip.py"
    spec = importlib.util.spec_from_file_location("fit_round_trip", path)
    rt = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("fit_round_trip", rt)   # its dataclasses look their module up there
    spec.loader.exec_module(rt)

    fitted, rows = rt.round_trip("sf3/p1", fit_trials=200, trials=200)
    assert not fitted.uninformed
    assert [r.dispatcher for r in rows] == ["olisipo", "esterel"]
    for r in rows:
        assert r.inside(rt.Z999), (r, r.true_interval)
    _, bad = rt.round_trip("sf3/p1", fit_trials=200, trials=200, prior=(1.0, 2000.0))
    assert not any(r.inside(rt.Z999) for r in bad), bad


def test_simulate_writes_the_traces_fit_reads(load_bundled, tmp_path, capsys):
    """``simulate --traces``: open-loop traces are the printed trials; closed-loop ones are fit's input."""
    from olisipo_pgm.cli import main

    problem, truth, order = _setup("sf3/p1", load_bundled)
    path = tmp_path / "open.jsonl"
    assert main(["simulate", "sf3/p1", "--trials", "60", "--seed", "4", "--traces", str(path), "--json"]) == 0
    got = json.loads(capsys.readouterr().out)
    recs = read_traces(path, problem)
    assert len({r["trial"] for r in recs}) == 60
    # a trial every one of whose happenings succeeded has a line per happening, all succeeded
    full = [t for t in {r["trial"] for r in recs}
            if sum(r["trial"] == t for r in recs) == len(got["order"])
            and all(r["succeeded"] for r in recs if r["trial"] == t)]
    assert len(full) == got["all_succeeded"]
    # the same traces as the library's, and the same draws as without --traces
    same = simulate_traces(problem, truth, order, 60, 4)
    assert [{k: v for k, v in r.items() if k != "_where"} for r in recs] == same
    assert main(["simulate", "sf3/p1", "--trials", "60", "--seed", "4", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["successes"] == got["successes"]

    closed = tmp_path / "closed.jsonl"
    assert main(["simulate", "sf3/p1", "--dispatcher", "esterel", "--trials", "30", "--traces", str(closed),
                 "--json"]) in (0, 1)
    out = json.loads(capsys.readouterr().out)
    recs = read_traces(closed, problem)
    per_trial = {}
    for r in recs:
        per_trial.setdefault(int(r["trial"]), []).append(r)
    assert sorted(per_trial) == list(range(30))
    for o in out["outcomes"]:   # one line per happening the world ran (abandonments add their own)
        assert sum("happening" in r for r in per_trial[o["trial"]]) == o["happenings"]
    assert fit_model(problem, recs).trials == 30
    assert main(["simulate", "sf3/p1", "--trials", "5", "--traces", str(tmp_path / "no" / "t.jsonl")]) == 2
