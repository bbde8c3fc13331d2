"""Replanning from an observed state: the unified-planning problem re-initialised to it.
"""

from __future__ import annotations


from ..pddl import GroundProblem, canonical_fact



def problem_from_state(problem: GroundProblem, state: frozenset[str]):
    """Return a clone of ``problem.up_problem`` whose boolean initial values are ``state``.

    Numeric initial values (static durations) are kept; every boolean fluent
    not in ``state`` is false.  Executing actions are abandoned on a replan
    (docs/MODEL.md section 4), so the state is facts only.
    """
    state = problem.check_state(state)
    upp = problem.up_problem.clone()
    em = upp.environment.expression_manager
    user = {v: k for k, v in problem.up_names.items()}   # renamed predicates: internal -> user's name
    for fl in upp.fluents:
        if not fl.type.is_bool_type():
            continue
        domains = [list(upp.objects(prm.type)) for prm in fl.signature]
        pred = user.get(fl.name.lower(), fl.name)
        for combo in _product(domains):
            fact = canonical_fact(pred, (o.name for o in combo))
            upp.set_initial_value(em.FluentExp(fl, combo), em.TRUE() if fact in state else em.FALSE())
    return upp


def _product(domains):
    import itertools

    return itertools.product(*domains)


def _quiet_up() -> None:
    from unified_planning.shortcuts import get_environment

    get_environment().credits_stream = None
