"""Validation of a time-triggered plan: durations, PDDL 2.1's semantics point by point, unified-planning's opinion.
"""

from __future__ import annotations

import warnings
from fractions import Fraction

from ..errors import PlanError
from ..pddl import GroundProblem, canonical_fact
from .plans import DURATION_TOLERANCE, TimedPlan, _exact
from .state import _quiet_up, problem_from_state


#: Plans of at most this many steps also get unified-planning's opinion in :func:`validate_plan`
#: (its validator takes time quadratic in the plan's length: 9 s for 500 steps, 85 s for 2000).
UP_VALIDATION_MAX_STEPS = 200


def validate_plan(plan: TimedPlan, problem: GroundProblem, state: frozenset[str] | None = None,
                  up_problem=None, up_check: bool | None = None) -> TimedPlan:
    """Check that ``plan`` solves ``problem`` from ``state`` (``:init`` if None); return it.

    Durations are checked against the actions' bounds, then the happenings
    are run time point by time point with PDDL 2.1's semantics
    (:func:`check_timed_happenings`, time linear in the plan's length), then,
    for plans of at most :data:`UP_VALIDATION_MAX_STEPS` steps,
    unified-planning's time-triggered validator gives its opinion on
    ``up_problem`` (by default the problem, re-initialised to ``state``).
    ``up_check=True`` asks for that opinion whatever the length, ``False``
    never; the tests cross-check the two validators on small plans.

    Raises
    ------
    PlanError
        Naming the plan's source, the step's line where known, and the first
        failing happening or the unmet goal.
    """
    planned = plan.happenings(problem)
    for step in plan.steps:
        act = problem.actions[step.action]
        if act.durative:
            lo, hi = act.duration
            if step.duration is None or not (lo - DURATION_TOLERANCE <= step.duration
                                             <= hi + DURATION_TOLERANCE):
                raise PlanError(f"invalid plan: duration {step.duration} of {step.action} is outside"
                                f" [{lo:g}, {hi:g}]", plan.source, step.line)
    failure = check_timed_happenings(planned, problem, state)
    if failure is not None:
        index, reason = failure
        if index is None:
            raise PlanError(f"invalid plan: {reason}", plan.source)
        bad = planned[index]
        raise PlanError(f"invalid plan: happening {index + 1} at time {float(bad.time):g} fails:"
                        f" {reason}", plan.source, plan.steps[bad.step].line)
    if up_check or (up_check is None and len(plan.steps) <= UP_VALIDATION_MAX_STEPS):
        _validate_with_up(plan, problem, state, up_problem)
    return plan


def check_timed_happenings(planned, problem: GroundProblem,
                           state: frozenset[str] | None = None) -> tuple[int | None, str] | None:
    """Run time-stamped happenings with PDDL 2.1's semantics; return None or ``(index, reason)``.

    Happenings at one time point form one step, as in unified-planning's
    time-triggered validator: each one's conditions are checked in the state
    before the point; their effects apply together, and two of them may not
    have conflicting effects (one adds a fact the other deletes: they need to
    be ε apart).  An over-all condition holds on the open
    interval between its action's start and end: it is checked after every
    point strictly inside it, after the point of the start, and not after the
    point of the end.  At the end the goal must hold and nothing may be
    executing.

    ``index`` is the position in ``planned`` of the first failing happening
    (None for an unmet goal).

    Parameters
    ----------
    planned : sequence of PlannedHappening
        As :meth:`TimedPlan.happenings` returns them (sorted by time).
    problem : GroundProblem
    state : frozenset of str, optional
        Where the plan starts; ``:init`` by default.
    """
    # Linear in the plan's length (issue 13): the state is updated in place, and after a time point
    # only the over-all conditions it can have broken are checked again (those on a fact it changed,
    # and those of the actions it started); the others held after the previous point and still hold.
    s = set(problem.init if state is None else state)
    executing: set[str] = set()
    watchers: dict[str, set[str]] = {}   # fact -> executing actions with an over-all condition on it
    i, n = 0, len(planned)
    while i < n:
        j = i
        while j < n and planned[j].time == planned[i].time:
            j += 1
        group = planned[i:j]
        ending = {x.happening.action for x in group if x.happening.is_end}
        for k, x in enumerate(group, i):
            h = x.happening
            if h.is_start and h.action in executing and h.action not in ending:
                return k, f"{h}: {h.action} is already executing"
            if h.is_end and h.action not in executing:
                return k, f"{h}: {h.action} is not executing"
            for lit in problem.conditions(h):
                if not lit.holds(s):
                    return k, f"{h}: condition {lit} does not hold"
        clash = _interference(group, problem)
        if clash is not None:
            a, b, why = clash
            return i + b, (f"{group[a].happening} and {group[b].happening} at the same time have"
                           f" conflicting effects ({why}): they need to be apart by some epsilon > 0")
        adds: set[str] = set()
        dels: set[str] = set()
        for x in group:
            for lit in problem.effects(x.happening):
                (adds if lit.positive else dels).add(lit.fact)
        # the add wins (docs/MODEL.md section 3), as in a sequential run of non-interfering happenings
        changed = {f for f in adds if f not in s} | {f for f in dels - adds if f in s}
        s -= dels - adds
        s |= adds
        for action in ending:
            executing.discard(action)
            for lit in problem.invariants(action):
                watchers.get(lit.fact, set()).discard(action)
        # a start whose own end is at the same point (a zero duration) leaves nothing executing
        ended_steps = {x.step for x in group if x.happening.is_end}
        started = {x.happening.action for x in group if x.happening.is_start and x.step not in ended_steps}
        executing |= started
        for action in started:
            for lit in problem.invariants(action):
                watchers.setdefault(lit.fact, set()).add(action)
        suspects = set(started)
        for f in changed:
            suspects |= watchers.get(f, set())
        for other in sorted(suspects):
            for lit in problem.invariants(other):
                if not lit.holds(s):
                    k = next((k for k, x in enumerate(group, i)
                              if any(e.fact == lit.fact for e in problem.effects(x.happening))), i)
                    return k, f"{planned[k].happening}: breaks over-all condition {lit} of {other}"
        i = j
    unmet = [str(lit) for lit in problem.goal if not lit.holds(s)]
    if unmet:
        return None, "goal not reached: " + " ".join(unmet)
    if executing:
        return None, "actions still executing at the end: " + " ".join(sorted(executing))
    return None


def _interference(group, problem: GroundProblem) -> tuple[int, int, str] | None:
    """The first pair ``(a, b)`` of happenings at one time point whose effects conflict (one adds, one deletes).

    Found through an index of who adds and who deletes each fact, so that a
    point without a conflict costs time linear in its effects.
    """
    if len(group) < 2:
        return None
    effs = [problem.effects(x.happening) for x in group]
    adders: dict[str, list[int]] = {}
    deleters: dict[str, list[int]] = {}
    for a, lits in enumerate(effs):
        for lit in lits:
            (adders if lit.positive else deleters).setdefault(lit.fact, []).append(a)
    for a, lits in enumerate(effs):
        rivals = [b for lit in lits for b in (deleters if lit.positive else adders).get(lit.fact, ())
                  if b > a and group[b].step != group[a].step]
        if rivals:
            b = min(rivals)
            adds_a = {lit.fact for lit in lits if lit.positive}
            dels_a = {lit.fact for lit in lits if not lit.positive}
            adds_b = {lit.fact for lit in effs[b] if lit.positive}
            dels_b = {lit.fact for lit in effs[b] if not lit.positive}
            both = (adds_a & dels_b) | (dels_a & adds_b)
            return a, b, f"one adds and the other deletes {min(both)}"
    return None


def _validate_with_up(plan: TimedPlan, problem: GroundProblem, state, up_problem) -> None:
    """Unified-planning's time-triggered validator (PDDL 2.1 timing); skipped if it cannot run."""
    verdict = up_verdict(plan, problem, state, up_problem)
    if verdict is not None:
        why, line = verdict
        raise PlanError(f"invalid plan: {why}", plan.source, line)


def up_verdict(plan: TimedPlan, problem: GroundProblem, state: frozenset[str] | None = None,
               up_problem=None) -> tuple[str, int | None] | None:
    """Return unified-planning's verdict on ``plan``: None if valid (or it cannot run), else ``(why, line)``.

    The second opinion :func:`validate_plan` asks for, also used to cross-check
    our validator (:func:`check_timed_happenings`) in the tests.
    """
    try:
        from unified_planning.engines import ValidationResultStatus
        from unified_planning.plans import ActionInstance, TimeTriggeredPlan
        from unified_planning.shortcuts import PlanValidator
    except ImportError:  # pragma: no cover - unified-planning is a dependency
        return None
    _quiet_up()
    if not plan.steps:
        return None
    upp = up_problem if up_problem is not None else (
        problem.up_problem if state is None else problem_from_state(problem, state))
    try:
        items = []
        for step in plan.steps:
            act = problem.actions[step.action]
            ua = upp.action(_up_name(upp, act.schema, "action"))
            objs = tuple(upp.object(_up_name(upp, a, "object")) for a in act.arguments)
            dur = None if step.duration is None else _exact(step.duration)
            if dur is not None and act.duration[0] == act.duration[1]:
                # a duration computed at grounding ((/ (distance a b) (speed t)) = 11/9) is a float here;
                # unified-planning compares it with its exact value
                dur = Fraction(act.duration[0]).limit_denominator(10 ** 6)
            items.append((_exact(step.time), ActionInstance(ua, objs), dur))
        ttp = TimeTriggeredPlan(items)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            with PlanValidator(name="up_time_triggered_validator") as v:
                res = v.validate(upp, ttp)
    except Exception:  # noqa: BLE001 - the validator is a second opinion; ours has already run
        return None
    if res.status is ValidationResultStatus.VALID:
        return None
    why = getattr(res, "reason", None)
    why = why.name.lower().replace("_", " ") if why is not None else "invalid"
    bad = getattr(res, "inapplicable_action", None)
    line = None
    if bad is not None:
        name = canonical_fact(bad.action.name, (str(p) for p in bad.actual_parameters))
        line = next((s.line for s in plan.steps if s.action == name), None)
        why = (f"{name} is not applicable where it is scheduled (PDDL 2.1 timing, checked by"
               " unified-planning's validator: happenings that interfere need a separation"
               " epsilon > 0 and may not be simultaneous)")
    else:
        why = f"{why} (PDDL 2.1 timing, checked by unified-planning's validator)"
    return why, line


def _up_name(upp, lowered: str, kind: str) -> str:
    """Find the unified-planning name whose lower case is ``lowered``."""
    items = upp.actions if kind == "action" else upp.all_objects
    for it in items:
        if it.name.lower() == lowered:
            return it.name
    raise KeyError(lowered)
