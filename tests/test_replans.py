"""Replans without rebuilding (issue 19, item 3): the template against the slow references, seed retries, the cache."""

from __future__ import annotations

import random

import pytest

from olisipo_pgm.planning.sandbox import _pddl_files
from olisipo_pgm.planning.state import ReplanTemplate, problem_from_state_reference, replan_template
from olisipo_pgm.planning import PlanRequest, problem_from_state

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
