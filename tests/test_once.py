"""Olisipo-once: PGen once per plan, a replan where Olisipo would search again, otherwise Olisipo."""

from __future__ import annotations

import pytest

from olisipo_pgm.data import bundled
from olisipo_pgm.dispatch import DISPATCHERS, make_dispatcher
from olisipo_pgm.executor import OlisipoExecutor
from olisipo_pgm.experiment import run_trial, trial_seed
from olisipo_pgm.model import load_model
from olisipo_pgm.once import OlisipoOnceExecutor
from olisipo_pgm.planning import CachedPlanner, make_planner


@pytest.fixture(scope="module")
def af3_p4(af3):
    return af3, load_model(bundled("af3/p4").model, af3)


@pytest.fixture(scope="module")
def planner():
    return CachedPlanner(make_planner("tamer"))


def _trial(name, problem, model, planner, k):
    made = []

    def make():
        made.append(make_dispatcher(name, problem, model, planner))
        return made[-1]

    outcome = run_trial(problem, model, make, trial_seed(0, "af3/p4", k))
    return outcome, made[0]


def test_registered_with_olisipo_s_options(af3_p4, planner):
    assert DISPATCHERS["olisipo-once"].role == "refined"
    assert list(DISPATCHERS["olisipo-once"].options()) == ["budget", "max_nodes"]
    d = make_dispatcher("olisipo-once", *af3_p4, planner, max_replans=3, max_nodes=500)
    assert isinstance(d, OlisipoOnceExecutor) and isinstance(d, OlisipoExecutor)
    assert (d.name, d.max_replans, d.max_nodes) == ("olisipo-once", 3, 500)


def test_pgen_runs_once_per_plan_and_a_misfit_is_a_replan(af3_p4, planner):
    problem, model = af3_p4
    skipped = searched_again = 0
    for k in range(15):
        once, ex = _trial("olisipo-once", problem, model, planner, k)
        olisipo, ref = _trial("olisipo", problem, model, planner, k)
        # every plan is searched once, right after it is made, and never again (a plan the planner
        # did not give, or gave again from the same state, is not searched)
        unused = once.reason is not None and ("found no plan" in once.reason or "no order" in once.reason)
        assert ex.pgen_calls == ex.plans - unused and ex.plans == ex.replans + 1
        # every Γ that stopped fitting led to a replan (or to the failure of one too many)
        too_many = once.reason is not None and "replans needed" in once.reason
        assert ex.searches_skipped == ex.replans + too_many
        skipped += ex.searches_skipped
        searched_again += ref.pgen_calls - ref.plans
        if ref.pgen_calls == ref.plans:
            # Olisipo never searched its plan again: both dispatched alike on the same draws
            assert (once.success, once.happenings, once.replans) == (olisipo.success, olisipo.happenings,
                                                                     olisipo.replans)
    # the 15 draws include runs where Olisipo searches again, so the ablation differs somewhere
    assert searched_again > 0 and skipped > 0
