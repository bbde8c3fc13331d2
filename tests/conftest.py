"""Shared fixtures and the Hypothesis profiles.

The ``ci`` profile (derandomised, no deadline) is loaded when the ``CI``
environment variable is set, so CI runs are reproducible.
"""

from __future__ import annotations

import os

import pytest
from hypothesis import HealthCheck, settings

settings.register_profile("ci", derandomize=True, deadline=None, print_blob=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("dev", deadline=None, suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("ci" if os.environ.get("CI") else "dev")

# The ground-problem cache is off in the tests (they monkeypatch the reader, count parses, edit files):
# tests/test_pddl.py turns it on where it is the subject.  Subprocesses inherit the setting.
os.environ.setdefault("OLISIPO_CACHE_DIR", "off")


@pytest.fixture(scope="session")
def load_bundled():
    """Return a cached loader ``load_bundled(name) -> GroundProblem`` for bundled problems."""
    from olisipo_pgm.data import bundled
    from olisipo_pgm.pddl import load_problem

    cache: dict[str, object] = {}

    def load(name: str):
        b = bundled(name)
        key = b.pddl_paths()
        if key not in cache:
            cache[key] = load_problem(*key)
        return cache[key]

    return load


@pytest.fixture(scope="session")
def sf3(load_bundled):
    return load_bundled("sf3")


@pytest.fixture(scope="session")
def af3(load_bundled):
    return load_bundled("af3")


def pytest_report_header(config):
    """Say which tier runs, and the other tier's command."""
    marks = config.getoption("markexpr", "")
    if marks == "not slow":
        return "tier: fast (the slow tier runs with `pytest -m slow`; both with `pytest -m \"\"`)"
    if marks == "slow":
        return "tier: slow (the fast tier runs with `pytest`)"
    return None


#: Doctests too slow for the fast tier, run in the slow one; what each shows is also tested in the fast tier.
SLOW_DOCTESTS = {
    "olisipo_pgm.plus": "9 s, olisipo-plus's first decision on af3/p4 (tests/test_plus.py::"
                        "test_first_plan_is_chosen_among_goal_orders_and_explained)",
}


@pytest.hookimpl(tryfirst=True)   # before -m deselects
def pytest_collection_modifyitems(config, items):
    for item in items:
        if type(item).__name__ == "DoctestItem" and item.name in SLOW_DOCTESTS:
            item.add_marker(pytest.mark.slow)
