"""Olisipo-learn: the posterior counts what olisipo fit counts, learns, and chains are worker-independent."""

from __future__ import annotations

import numpy as np
import pytest

from olisipo_pgm.data import bundled
from olisipo_pgm.dispatch import DISPATCHERS, make_dispatcher
from olisipo_pgm.experiment import bundled_config, run_trial, trial_seed
from olisipo_pgm.fit import fit_model, trace_records
from olisipo_pgm.learn import LearningExecutor, Posterior, run_chains, uniform_model
from olisipo_pgm.model import load_model
from olisipo_pgm.planning import CachedPlanner, make_planner

WRONG = (0.9, 0.9, 0.01, 0.05)


@pytest.fixture(scope="module")
def planner():
    return CachedPlanner(make_planner("tamer"))


def test_registered_with_its_options(sf3, planner):
    assert DISPATCHERS["olisipo-learn"].role == "refined"
    assert list(DISPATCHERS["olisipo-learn"].options()) == ["budget", "max_nodes", "pseudo_count", "thompson",
                                                            "seed"]
    d = make_dispatcher("olisipo-learn", sf3, load_model(bundled("sf3/p1").model, sf3), planner, pseudo_count=5.0)
    assert isinstance(d, LearningExecutor) and d.posterior.pseudo_count == 5.0


def test_the_posterior_counts_what_fit_counts(af3, planner):
    truth = load_model(bundled("af3/p1").model, af3)
    post = Posterior(af3, uniform_model(af3, *WRONG), pseudo_count=3.0)
    records = []
    for k in range(6):
        worlds = []
        run_trial(af3, truth, lambda: LearningExecutor(af3, post.prior, planner, posterior=post),
                  trial_seed(1, "af3/p1", k), keep_trace=True, world_out=worlds)
        records += [r for r in trace_records(worlds[0], k) if "happening" in r]
    fitted = {(p.kind, p.key): (p.k, p.n) for p in fit_model(af3, records).parameters if p.kind != "initial"}
    mine = {}
    for (kind, key, fact), kn in post.counts().items():
        mine[(kind, key if fact is None else f"{key} {fact}")] = kn
    assert mine == fitted
    assert post.observations == len(records) > 20
    # the prior: c·p pseudo-hits and c·(1 - p) pseudo-misses
    i = post.index[("success", "(maintain_machine m1)", None)]
    k, n = post.counts()[("success", "(maintain_machine m1)", None)]
    assert np.isclose(post.alpha[i], 3.0 * 0.9 + k) and np.isclose(post.beta[i], 3.0 * 0.1 + n - k)


def test_a_chain_carries_its_experience_and_moves_toward_the_world(planner, sf3):
    truth = load_model(bundled("sf3/p1").model, sf3)
    prior = uniform_model(sf3, *WRONG)
    post = Posterior(sf3, prior)
    a = "(go_maintain_machine m1)"
    for k in range(30):
        run_trial(sf3, truth, lambda: LearningExecutor(sf3, prior, planner, posterior=post),
                  trial_seed(0, "chain", k))
    i = post.index[("success", a, None)]
    assert post.counts()[("success", a, None)][1] >= 20     # experience of earlier trials is kept
    assert abs(post.means()[i] - truth.success(a)) < abs(0.9 - truth.success(a))
    # a Thompson draw keeps a certain parameter certain and stays within [0, 1]
    x = post.sample(np.random.default_rng(0))
    assert ((0 <= x) & (x <= 1)).all()


def test_chains_do_not_depend_on_which_run_holds_them():
    c = bundled_config("sf3/p1")
    both = run_chains(c, 2, 4, seed=3, mode="mean", uniform=WRONG)
    again = run_chains(c, 2, 4, seed=3, mode="mean", uniform=WRONG)
    assert (both.success == again.success).all() and (both.happenings == again.happenings).all()
    oracle = run_chains(c, 2, 4, seed=3, mode="oracle")
    assert oracle.success.shape == (2, 4)


@pytest.mark.slow
def test_chains_are_identical_for_any_number_of_workers():
    c = bundled_config("af3/p1")
    one = run_chains(c, 3, 6, seed=5, mode="thompson", uniform=WRONG, workers=1)
    two = run_chains(c, 3, 6, seed=5, mode="thompson", uniform=WRONG, workers=2)
    assert (one.success == two.success).all() and (one.happenings == two.happenings).all()


def test_thompson_draws_differ_between_the_trials_of_an_experiment(monkeypatch, tmp_path):
    # make_dispatcher took no seed, so every trial of `olisipo experiment` drew the same numbers
    import olisipo_pgm.experiment as experiment

    seeds = []
    real = experiment.make_dispatcher

    def spy(name, *args, **options):
        seeds.append(options.get("seed"))
        return real(name, *args, **options)

    monkeypatch.setattr(experiment, "make_dispatcher", spy)
    run = dict(dispatchers=["olisipo-learn"], trials=4, seed=2, dispatcher_options={"thompson": True})
    first = experiment.run_experiment([bundled_config("sf3/p1")], out=tmp_path / "a", **run)
    taken, seeds[:] = list(seeds), []
    again = experiment.run_experiment([bundled_config("sf3/p1")], out=tmp_path / "b", **run)
    assert len(set(taken)) == 4 and None not in taken and seeds == taken   # one seed a trial, reproducible
    assert [o.to_json() for o in first.outcomes] == [o.to_json() for o in again.outcomes]
