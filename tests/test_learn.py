"""Olisipo-learn: the posterior counts what olisipo fit counts, learns, and chains are worker-independent."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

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


def _count_on_arrival(problem, observations):
    """The module's counting rules, one observation at a time (the reference for the tallied counts)."""
    n: dict = {}

    def count(key, hit):
        k, m = n.get(key, (0, 0))
        n[key] = (k + hit, m + 1)

    for before, h, ok, after in observations:
        if h.kind.value != "end" and all(lit.holds(before) for lit in problem.conditions(h)):
            count(("success", h.action, None), ok)
        affected = set()
        if ok:
            for lit in problem.effects(h):
                count(("effect", h.action, lit.fact), lit.holds(after))
                affected.add(lit.fact)
        for f in problem.facts:
            if f not in affected:
                if f in before:
                    count(("disappear", f, None), f not in after)
                else:
                    count(("appear", f, None), f in after)
    return n


@settings(max_examples=60, deadline=None)
@given(st.data())
def test_tallied_counts_equal_counting_each_observation_on_arrival(af3, data):
    # observe() tallies observations and counts them when the posterior is read; reading at any
    # point in between must give what counting every observation as it came gives
    facts = sorted(af3.facts)
    happenings = [h for a in af3.actions.values() for h in a.happenings()]
    states = st.frozensets(st.sampled_from(facts))
    obs = data.draw(st.lists(st.tuples(states, st.sampled_from(happenings), st.booleans(), states), max_size=40))
    post = Posterior(af3, uniform_model(af3, *WRONG))
    reads = data.draw(st.sets(st.integers(0, len(obs))))
    for i, o in enumerate(obs + [obs[0]] * 3 if obs else obs):     # repeats: one tally, counted thrice
        if i in reads:
            post.counts()
        post.observe(*o)
    expected = _count_on_arrival(af3, obs + [obs[0]] * 3 if obs else obs)
    got = {k: kn for k, kn in post.counts().items() if kn[1]}
    assert got == expected
    assert post.observations == sum(1 for _ in (obs + [obs[0]] * 3 if obs else obs))
    assert np.allclose(post.alpha + post.beta, post.alpha0 + post.beta0
                       + np.array([post.counts()[k][1] for k in post.keys]))


def test_a_run_of_chains_can_be_split_by_its_first_chain():
    c = bundled_config("sf3/p1")
    both = run_chains(c, 2, 3, seed=4, mode="mean", uniform=WRONG)
    second = run_chains(c, 1, 3, seed=4, mode="mean", uniform=WRONG, first=1)
    assert (second.success[0] == both.success[1]).all() and (second.happenings[0] == both.happenings[1]).all()
    assert both.decision_seconds.shape == (2,) and (both.decision_seconds > 0).all()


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
