"""Time-triggered plans: a unified-planning engine by name, a plan file, or a command.

Every plan source is a :class:`Planner`, found by name in one registry,
:data:`PLANNERS` (``{name: PlannerSpec}``, imported lazily, as
unified-planning's engine factory does), with :func:`make_planner` as its
front door:

* ``tamer`` (the default) and ``aries``: unified-planning ``OneshotPlanner``
  engines (:class:`UPPlanner`; aries when up-aries is installed);
* ``lpg``: LPG-td, the binary that up-lpg ships, run directly (up-lpg 0.1.3
  cannot read its own planner's output, see :class:`LPGPlanner`);
* ``file``: a plan file in the POPF / OPTIC / LPG output format
  ``t: (action a1 a2) [duration]`` (:func:`parse_plan_text`);
* ``command``: an external command template such as ``"popf {domain} {problem}"``
  whose output is read as a plan file.

:func:`installed_planners` says which of them can run on this machine.

Every plan a planner returns has been validated against the problem (from
``:init``, or from the observed state when replanning): its happenings, in the
order of :meth:`TimedPlan.happenings`, are run under the deterministic semantics
(:meth:`olisipo_pgm.pddl.GroundProblem.run`), each duration is checked against
the action's bounds, and unified-planning's time-triggered validator checks the
PDDL 2.1 timing.  An invalid plan is refused with a :class:`PlanError` that names
the plan's source and the first failing happening or the unmet goal.  Inside a
trial (docs/MODEL.md section 8) ``plan(..., in_trial=True)`` or
:meth:`Planner.tolerant` turn that, a crash or a timeout into "no plan" with the
reason in :attr:`Planner.last_failure`.

Where things go
---------------
A new planner adapter is a subclass of :class:`Planner` that implements only
``_plan(request) -> TimedPlan | NoPlan``: run the planner on
``request.problem`` from ``request.state`` (None: ``:init``; the
re-initialised unified-planning problem is ``request.up_problem``) and return
its plan as printed, or :class:`NoPlan` with the reason.  The base class
validates, orders simultaneous steps and times the call, so the adapter does
not.  Register it at the end of this module (or from your own package) with
``register_planner(name, "package.module:Factory", summary, installed=...,
install=...)``; ``--planner NAME``, :func:`make_planner` and the help texts
then list it.

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem
>>> problem = load_problem(*bundled("af3").pddl_paths())
>>> plan = parse_plan_text('''
... 0.0: (maintain_machine m1) [1.0]
... 1.01: (go_to_machine m1 m2) [1.0]
... 2.02: (maintain_machine m2) [1.0]
... 3.03: (go_to_machine m2 m3) [1.0]
... 4.04: (maintain_machine m3) [1.0]
... ''', problem, "af3.plan")
>>> [str(h) for h in plan.order(problem)[:3]]
['start (maintain_machine m1)', 'end (maintain_machine m1)', 'start (go_to_machine m1 m2)']
>>> validate_plan(plan, problem) is plan
True
"""

from __future__ import annotations

import abc
import contextlib
import gc
import importlib
import importlib.util
import math
import os
import pickle
import re
import select
import shlex
import signal
import subprocess
import sys
import tempfile
import time
import warnings
import weakref
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Protocol, runtime_checkable

from .errors import PlanError, PlannerError
from .pddl import GroundProblem, Happening, canonical_fact
from .registry import Entry, Registry

__all__ = [
    "PlanStep",
    "PlannedHappening",
    "TimedPlan",
    "NoPlan",
    "PlanRequest",
    "SupportsPlan",
    "Planner",
    "TolerantPlanner",
    "UPPlanner",
    "LPGPlanner",
    "PlanFilePlanner",
    "CommandPlanner",
    "CachedPlanner",
    "PlannerSpec",
    "PLANNERS",
    "DEFAULT_PLANNER_TIMEOUT",
    "DEFAULT_PLANNER_MEMORY",
    "UP_VALIDATION_MAX_STEPS",
    "register_planner",
    "installed_planners",
    "describe_planners",
    "make_planner",
    "default_planner",
    "parse_plan_text",
    "read_plan_file",
    "validate_plan",
    "check_timed_happenings",
    "up_verdict",
    "sort_simultaneous_steps",
    "problem_from_state",
    "available_engines",
    "lpg_binary",
]

#: Absolute tolerance on a plan step's duration against the action's bounds (planners print
#: durations rounded to a few decimals).
DURATION_TOLERANCE = 1e-6


@dataclass(frozen=True, slots=True)
class PlanStep:
    """One action of a time-triggered plan.

    Attributes
    ----------
    time : float
        Start time.
    action : str
        Canonical ground action ``(name a1 a2)``.
    duration : float or None
        ``None`` for an instantaneous action.
    line : int or None
        Line of the plan file it was read from, where there is one (not compared).
    """

    time: float
    action: str
    duration: float | None
    line: int | None = field(default=None, compare=False)


def _exact(x: float) -> Fraction:
    """The decimal value a planner printed, exactly (``0.1 + 0.2`` ties with ``0.3``)."""
    return Fraction(repr(float(x)))


@dataclass(frozen=True, slots=True)
class PlannedHappening:
    """One happening of a time-triggered plan, as :meth:`TimedPlan.happenings` lists them.

    Attributes
    ----------
    time : Fraction
        Its time, exactly as the planner printed it (``0.1 + 0.2`` ties with ``0.3``).
    happening : Happening
        The start or end of a durative action, or an instantaneous action.
    step : int
        The index in :attr:`TimedPlan.steps` of the step it belongs to.
    """

    time: Fraction
    happening: Happening
    step: int


@dataclass(frozen=True, slots=True)
class TimedPlan:
    """A time-triggered plan.

    Attributes
    ----------
    steps : tuple of PlanStep
        In the planner's order (not necessarily sorted by time).
    source : str
        ``"tamer"``, a plan file's path, or the command.
    """

    steps: tuple[PlanStep, ...]
    source: str

    def happenings(self, problem: GroundProblem) -> tuple[PlannedHappening, ...]:
        """Return the plan's happenings in time order, each with its exact time and its step.

        The order is the one every stage reads (validation, the plan graph,
        the executors): by time, ties broken with ends before starts and
        instantaneous actions, then by plan order (the index in :attr:`steps`).
        Happenings at one time point are then moved only where that order would
        break an over-all condition that PDDL 2.1 does not require at that
        point (:func:`_order_simultaneous`): the end of an action comes before
        a simultaneous happening that deletes its invariant (an over-all
        condition holds on the open interval), and a start comes after a
        simultaneous happening that adds its invariant.

        Raises
        ------
        PlanError
            If a step names an action the problem lacks.

        Examples
        --------
        >>> from olisipo_pgm.data import bundled
        >>> from olisipo_pgm.pddl import load_problem
        >>> p = load_problem(*bundled("sf3").pddl_paths())
        >>> plan = TimedPlan((PlanStep(0.5, "(go_maintain_machine m1)", 1.0),), "example")
        >>> [(str(x.time), str(x.happening), x.step) for x in plan.happenings(p)]
        [('1/2', 'start (go_maintain_machine m1)', 0), ('3/2', 'end (go_maintain_machine m1)', 0)]
        """
        keyed = []
        for i, step in enumerate(self.steps):
            act = problem.actions.get(step.action)
            if act is None:
                raise PlanError(f"unknown action {step.action} in the plan", self.source, step.line)
            t = _exact(step.time)
            # ties: ends (rank 0) before starts and instantaneous actions (rank 1), then plan order
            keyed.append(((t, 1, i), PlannedHappening(t, act.start, i)))
            if act.durative:
                d = _exact(step.duration if step.duration is not None else act.duration[0])
                keyed.append(((t + d, 0, i), PlannedHappening(t + d, act.end, i)))
        keyed.sort(key=lambda r: r[0])
        return _order_simultaneous(tuple(x for _, x in keyed), problem)

    def timed_happenings(self, problem: GroundProblem) -> tuple[tuple[float, Happening], ...]:
        """Return the plan's happenings with their times, sorted by time.

        Ties are broken with ends before starts (and instantaneous actions),
        then by plan order.

        >>> from olisipo_pgm.data import bundled
        >>> from olisipo_pgm.pddl import load_problem
        >>> p = load_problem(*bundled("sf3").pddl_paths())
        >>> plan = TimedPlan((PlanStep(0.0, "(go_maintain_machine m1)", 1.0),
        ...                   PlanStep(1.0, "(go_maintain_machine m2)", 1.0)), "example")
        >>> [(t, str(h)) for t, h in plan.timed_happenings(p)]   # doctest: +NORMALIZE_WHITESPACE
        [(0.0, 'start (go_maintain_machine m1)'), (1.0, 'end (go_maintain_machine m1)'),
         (1.0, 'start (go_maintain_machine m2)'), (2.0, 'end (go_maintain_machine m2)')]
        """
        return tuple((float(x.time), x.happening) for x in self.happenings(problem))

    def order(self, problem: GroundProblem) -> tuple[Happening, ...]:
        """Return the happenings of :meth:`timed_happenings`, without the times."""
        return tuple(x.happening for x in self.happenings(problem))

    def makespan(self, problem: GroundProblem) -> float:
        """Return the time of the last happening (0 for an empty plan)."""
        th = self.timed_happenings(problem)
        return th[-1][0] if th else 0.0

    def to_json(self) -> list[dict]:
        """Return the plan as a list of ``{"time", "action", "duration"}``."""
        return [{"time": s.time, "action": s.action, "duration": s.duration} for s in self.steps]


# ------------------------------------------------------------------------------------------------
# Plan files
# ------------------------------------------------------------------------------------------------

_NUM = r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
# LPG-td 1.4 prints a stray ")" after the duration ("[1.0000])"): accept it.
_STEP = re.compile(rf"^\s*(?P<time>{_NUM})\s*:\s*\((?P<body>[^()]*)\)\s*"
                   rf"(?:\[\s*(?P<dur>{_NUM})\s*\])?\s*\)?\s*$")
_STEP_START = re.compile(rf"^\s*{_NUM}\s*:")


def _strip_comment(line: str) -> str:
    return line.split(";", 1)[0]


def parse_plan_text(text: str, problem: GroundProblem, source: str = "<plan>",
                    rename: Callable[[str], str] | None = None, lenient: bool = False) -> TimedPlan:
    """Parse a plan in the POPF / OPTIC / LPG format ``t: (action a1 a2) [duration]``.

    ``;`` starts a comment; blank lines are skipped; the duration may be left
    out for an instantaneous action (and for a durative action of fixed
    duration).  Names are case-insensitive.

    Parameters
    ----------
    text : str
        The plan.
    problem : GroundProblem
        The problem whose actions the plan names.
    source : str
        Where the plan came from (used in errors and as :attr:`TimedPlan.source`).
    rename : callable, optional
        Maps a name as printed (action or object) to the problem's name; used
        when the planner was given files written by unified-planning's PDDL writer.
    lenient : bool
        Skip lines that are not plan steps (planner output on stdout) and keep the
        last block of consecutive steps (anytime planners print several plans).

    Raises
    ------
    PlanError
        A malformed line, an unknown action, a negative time, or a missing or
        out-of-range duration, with the file and line number.

    >>> from olisipo_pgm.data import bundled
    >>> from olisipo_pgm.pddl import load_problem
    >>> p = load_problem(*bundled("sf3").pddl_paths())
    >>> parse_plan_text("0.000: (GO_MAINTAIN_MACHINE M1) [1.000] ; first", p).steps
    (PlanStep(time=0.0, action='(go_maintain_machine m1)', duration=1.0, line=1),)
    >>> parse_plan_text("0.0 (go_maintain_machine m1)", p, "x.plan")
    Traceback (most recent call last):
    ...
    olisipo_pgm.errors.PlanError: x.plan:1:1: malformed plan line: expected 't: (action args) [duration]', found '0.0 (go_maintain_machine m1)'
    """
    blocks: list[list[PlanStep]] = [[]]
    for lineno, raw in enumerate(text.splitlines(), 1):
        code = _strip_comment(raw)
        if not code.strip():
            if lenient and raw.strip():
                blocks.append([])  # a comment ends a block of planner output
            continue
        m = _STEP.match(code)
        if m is None:
            if lenient:
                blocks.append([])
                continue
            col = len(code) - len(code.lstrip()) + 1
            raise PlanError("malformed plan line: expected 't: (action args) [duration]',"
                            f" found {code.strip()!r}", source, lineno, col)
        blocks[-1].append(_step(m, lineno, problem, source, rename))
    steps = next((b for b in reversed(blocks) if b), [])
    return TimedPlan(tuple(steps), source)


def _step(m: re.Match, lineno: int, problem: GroundProblem, source: str,
          rename: Callable[[str], str] | None) -> PlanStep:
    toks = m.group("body").split()
    col = m.start("body") + 1
    if not toks:
        raise PlanError("malformed plan line: expected an action inside the parentheses, found ()",
                        source, lineno, col)
    if rename is not None:
        try:
            toks = [rename(t) for t in toks]
        except (KeyError, ValueError):
            pass  # reported below as an unknown action
    name = canonical_fact(toks[0], toks[1:])
    act = problem.actions.get(name)
    if act is None:
        schema = toks[0].lower()
        hint = (f"action schema {schema} has no instance {name} (wrong arguments or types?)"
                if schema in problem.schemas else
                f"expected one of the domain's actions ({', '.join(sorted(problem.schemas))})")
        raise PlanError(f"unknown action {name}: {hint}", source, lineno, col)
    time = float(m.group("time"))
    if not math.isfinite(time):
        raise PlanError(f"start time {m.group('time')} of {name}: expected a finite number", source, lineno,
                        m.start("time") + 1)
    if time < 0:
        raise PlanError(f"negative start time {m.group('time')} for {name}", source, lineno, 1)
    dur_text = m.group("dur")
    if not act.durative:
        return PlanStep(time, name, None, lineno)
    lo, hi = act.duration
    if dur_text is None:
        if lo != hi:
            raise PlanError(f"expected a duration [d] for {name}, whose duration lies in [{lo:g}, {hi:g}]",
                            source, lineno, m.end("body") + 2)
        return PlanStep(time, name, lo, lineno)
    dur = float(dur_text)
    if not math.isfinite(dur):
        raise PlanError(f"duration {dur_text} of {name}: expected a finite number", source, lineno,
                        m.start("dur") + 1)
    # planners print durations rounded (LPG: 4 decimals, 1.2222 for 11/9): accept half a unit of the
    # last printed digit, and keep the domain's value (the bound) for what rounding put outside it
    tol = max(DURATION_TOLERANCE, _print_precision(dur_text))
    if not (lo - tol <= dur <= hi + tol):
        want = f"{lo:g}" if lo == hi else f"in [{lo:g}, {hi:g}]"
        raise PlanError(f"duration {dur_text} of {name}: expected {want}", source, lineno,
                        m.start("dur") + 1)
    return PlanStep(time, name, min(max(dur, lo), hi), lineno)


def _print_precision(text: str) -> float:
    """Half a unit of the last digit of a printed decimal number: ``"1.2222"`` -> 5e-05."""
    mantissa, _, exp = text.lower().partition("e")
    decimals = len(mantissa.partition(".")[2])
    return 0.5 * 10.0 ** (-decimals + (int(exp) if exp else 0)) + 1e-12


def read_plan_file(path: str | Path, problem: GroundProblem) -> TimedPlan:
    """Read and parse a plan file (see :func:`parse_plan_text`); it is not validated here."""
    path = str(path)
    try:
        text = Path(path).read_text(errors="replace")
    except FileNotFoundError:
        raise PlanError("no such file: expected a plan file", path) from None
    except OSError as exc:
        raise PlanError(f"cannot read the plan file: {exc.strerror}", path) from None
    return parse_plan_text(text, problem, path)


# ------------------------------------------------------------------------------------------------
# Validation
# ------------------------------------------------------------------------------------------------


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


def _order_simultaneous(planned: tuple[PlannedHappening, ...],
                        problem: GroundProblem) -> tuple[PlannedHappening, ...]:
    """Order happenings at one time point so that a sequential run keeps PDDL 2.1's over-all semantics.

    Within a time point the default order (ends first, then plan order) is
    kept, except that a happening that changes a condition of another one goes
    after it (conditions hold before the point), a happening deleting an
    over-all condition of an action that ends at the same point goes after
    that end, and a start goes after a simultaneous happening that adds its
    over-all condition.  Plans whose
    default order already respects this keep it unchanged.
    """
    out: list[PlannedHappening] = []
    i, n = 0, len(planned)
    while i < n:
        j = i
        while j < n and planned[j].time == planned[i].time:
            j += 1
        group = list(planned[i:j])
        out.extend(_order_group(group, problem) if len(group) > 1 else group)
        i = j
    return tuple(out)


def _order_group(group: list[PlannedHappening], problem: GroundProblem) -> list[PlannedHappening]:
    m = len(group)
    after: list[set[int]] = [set() for _ in range(m)]   # after[b] = happenings that must precede b
    for a, x in enumerate(group):
        inv = {lit.fact for lit in problem.invariants(x.happening.action)}
        needs = {lit.fact: lit.positive for lit in problem.conditions(x.happening)}
        for b, y in enumerate(group):
            if a == b or x.step == y.step:
                continue
            effs = problem.effects(y.happening)
            if any(needs.get(e.fact, e.positive) != e.positive for e in effs):
                after[b].add(a)      # x's conditions hold before the point: x before y falsifies one
            if x.happening.is_end and any(not e.positive and e.fact in inv for e in effs):
                after[b].add(a)      # the end of x before y deletes x's invariant
            if x.happening.is_start and any(e.positive and e.fact in inv for e in effs):
                after[a].add(b)      # y adds x's invariant before x starts
    if not any(after):
        return group
    placed: list[int] = []
    done: set[int] = set()
    while len(placed) < m:
        nxt = next((k for k in range(m) if k not in done and after[k] <= done), None)
        if nxt is None:  # a cycle: no sequential order keeps every invariant; keep the default one
            return group
        placed.append(nxt)
        done.add(nxt)
    return [group[k] for k in placed]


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


# ------------------------------------------------------------------------------------------------
# Replanning from an observed state
# ------------------------------------------------------------------------------------------------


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


# ------------------------------------------------------------------------------------------------
# The planner base: shared work around each adapter's _plan()
# ------------------------------------------------------------------------------------------------


#: Default wall-clock limit of one planner call in the command line, in seconds.
DEFAULT_PLANNER_TIMEOUT = 60.0

#: Default memory limit of one planner call, in MiB (``--planner-memory``): the address space the
#: planner's process may use (for a unified-planning engine, what it may add to the forked process).
DEFAULT_PLANNER_MEMORY = 2048


@dataclass(frozen=True, slots=True)
class NoPlan:
    """What an adapter's :meth:`Planner._plan` returns when it found no plan, and why.

    Attributes
    ----------
    reason : str
        One line, e.g. ``"planner lpg: no solution"`` or ``"timed out after 60 s"``.
    """

    reason: str


class PlanRequest:
    """One call to a planner: the problem, the state to plan from, and its unified-planning form.

    Parameters
    ----------
    problem : GroundProblem
    state : frozenset of str or None
        The observed state (canonical facts), or None to plan from ``:init``.

    Attributes
    ----------
    problem, state
        As given.
    """

    __slots__ = ("problem", "state", "_up")

    def __init__(self, problem: GroundProblem, state: frozenset[str] | None):
        self.problem = problem
        self.state = state
        self._up = None

    @property
    def up_problem(self):
        """The unified-planning problem to plan: the original, or a clone re-initialised to ``state``.

        Built once per request and shared by the adapter and the validation.
        """
        if self._up is None:
            self._up = (self.problem.up_problem if self.state is None
                        else problem_from_state(self.problem, self.state))
        return self._up

    @property
    def init(self) -> frozenset[str]:
        """The facts true where the plan starts."""
        return self.problem.init if self.state is None else self.state


@runtime_checkable
class SupportsPlan(Protocol):
    """Anything with a ``name`` and ``plan(problem, state=None)``: a planner or a wrapper of one."""

    name: str

    def plan(self, problem: GroundProblem, state: frozenset[str] | None = None) -> TimedPlan | None:
        """Return a validated plan from ``:init`` (``state=None``) or from ``state``, or None."""
        ...


class Planner(abc.ABC):
    """Base of every plan source: the public :meth:`plan` runs the shared work around :meth:`_plan`.

    An adapter (a unified-planning engine, LPG, a plan file, a command)
    implements only ``_plan(request)``, which returns the plan as the planner
    gave it, or a :class:`NoPlan` (or None) when it found none.  :meth:`plan`
    then, for every adapter alike:

    1. canonicalises the state (refusing unknown facts), and gives no plan
       without calling the adapter when the goal alone shows that none exists
       (:meth:`GroundProblem.unreachable_goal`);
    2. orders simultaneous steps deterministically where the adapter's own
       order is not reproducible (:attr:`sort_simultaneous`);
    3. validates the plan against the problem from that state
       (:func:`validate_plan`), so that no adapter can return an invalid plan;
    4. times the call and records why it gave no plan (:attr:`last_failure`).

    With ``in_trial=True`` (or through :meth:`tolerant`) a planner that
    returns an invalid plan, fails or crashes gives no plan (None) for that
    call, with the reason in :attr:`last_failure`, instead of an exception
    (docs/MODEL.md section 8).

    Parameters
    ----------
    timeout : float, optional
        Wall-clock limit of one call in seconds, for adapters that honour it;
        a planner that runs out of time found no plan.
    memory_mib : float, optional
        Memory limit of one call in MiB (default :data:`DEFAULT_PLANNER_MEMORY`;
        None: none), for adapters that run the planner in a child process
        (every one but a plan file); a planner that runs out of memory found no plan.

    Attributes
    ----------
    name : str
        The planner's name as printed (``tamer``, ``lpg``, a file path, a command).
    timeout : float or None
    memory_mib : float or None
    last_failure : str or None
        Why the last call gave no plan; None after a call that returned a plan.
    last_error : str or None
        With ``in_trial``: the error behind the last "no plan" (an invalid plan,
        a planner that cannot run); None when the planner simply found no plan.
    calls : int
        Calls to :meth:`plan`.
    seconds : float
        Wall-clock time spent in :meth:`plan`, validation included.
    """

    name: str = "planner"
    #: Sort steps that start at the same time by action name: for adapters whose order of
    #: simultaneous steps varies from process to process (PDDL 2.1 gives it no meaning).
    sort_simultaneous: bool = False

    def __init__(self, timeout: float | None = None, memory_mib: float | None = DEFAULT_PLANNER_MEMORY):
        if timeout is not None and not timeout > 0:
            raise PlannerError(f"planner timeout: expected a positive number of seconds, found {timeout}")
        if memory_mib is not None and not (isinstance(memory_mib, (int, float)) and math.isfinite(memory_mib)
                                           and memory_mib > 0):
            raise PlannerError(f"planner memory limit: expected a positive number of MiB, found {memory_mib}")
        self.timeout = timeout
        self.memory_mib = memory_mib
        self.last_failure: str | None = None
        self.last_error: str | None = None
        self.calls = 0
        self.seconds = 0.0

    def plan(self, problem: GroundProblem, state: frozenset[str] | None = None, *,
             in_trial: bool = False) -> TimedPlan | None:
        """Plan from ``:init`` (``state=None``) or from an observed state; return a validated plan.

        Parameters
        ----------
        problem : GroundProblem
        state : iterable of str, optional
            The true facts of the observed state; None plans from ``:init``.
        in_trial : bool
            Inside a trial (docs/MODEL.md section 8): turn an invalid plan
            (:class:`PlanError`) and a failing planner (:class:`PlannerError`)
            into None, with the reason in :attr:`last_failure`.

        Returns
        -------
        TimedPlan or None
            None when the planner found no plan (see :attr:`last_failure`).

        Raises
        ------
        PlanError
            The planner's plan is malformed or does not solve the problem (not with ``in_trial``).
        PlannerError
            The planner cannot run or failed (not with ``in_trial``).
        InputError
            The state names facts the problem lacks.
        """
        request = PlanRequest(problem, None if state is None else problem.check_state(state))
        self.last_failure = self.last_error = None
        t0 = time.perf_counter()
        try:
            # a goal no plan can reach, seen on the goal alone, costs no planner call (a runaway one on
            # g and (not g)); from :init the loader has refused it already
            unreachable = problem.unreachable_goal(request.state)
            out = NoPlan(unreachable) if unreachable is not None else self._plan(request)
            if out is None or isinstance(out, NoPlan):
                self.last_failure = out.reason if out is not None else f"planner {self.name} found no plan"
                return None
            if self.sort_simultaneous:
                out = sort_simultaneous_steps(out)
            return validate_plan(out, problem, request.state, request.up_problem)
        except (PlanError, PlannerError) as exc:
            if not in_trial:
                raise
            self.last_failure = self.last_error = str(exc)
            return None
        finally:
            self.calls += 1
            self.seconds += time.perf_counter() - t0

    @abc.abstractmethod
    def _plan(self, request: PlanRequest) -> TimedPlan | NoPlan | None:
        """Return the adapter's plan for ``request`` (not validated), or why there is none."""

    def tolerant(self) -> TolerantPlanner:
        """Return this planner wrapped for trials: :meth:`plan` never raises for a failing planner."""
        return TolerantPlanner(self)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.name!r})"


class TolerantPlanner:
    """A planner whose :meth:`plan` runs with ``in_trial=True`` (docs/MODEL.md section 8).

    Dispatchers call ``planner.plan(problem, state)``; wrapping the planner of a
    trial in this class makes an invalid plan, a crash or a timeout "no plan"
    for that call, with the reason in :attr:`last_failure`.

    Parameters
    ----------
    planner : Planner
    """

    def __init__(self, planner: Planner):
        self.planner = planner
        self.name = planner.name

    def __repr__(self) -> str:
        return f"TolerantPlanner({self.planner!r})"

    def plan(self, problem: GroundProblem, state: frozenset[str] | None = None) -> TimedPlan | None:
        """Plan as :meth:`Planner.plan` with ``in_trial=True``."""
        return self.planner.plan(problem, state, in_trial=True)

    @property
    def last_failure(self) -> str | None:
        """Why the last call gave no plan (None after a plan)."""
        return self.planner.last_failure

    @property
    def last_error(self) -> str | None:
        """The error behind the last "no plan" (None when the planner simply found none)."""
        return self.planner.last_error


def sort_simultaneous_steps(plan: TimedPlan) -> TimedPlan:
    """Return ``plan`` with its steps sorted by (exact start time, action).

    Simultaneous steps have no order in PDDL 2.1, but the order of
    :attr:`TimedPlan.steps` breaks ties in :meth:`TimedPlan.happenings`; some
    engines (tamer) list them in an order that follows memory addresses, so
    sorting them makes plans, and every result built on them, reproducible.

    >>> p = TimedPlan((PlanStep(1.0, "(b)", None), PlanStep(0.0, "(c)", None),
    ...                PlanStep(1.0, "(a)", None)), "x")
    >>> [s.action for s in sort_simultaneous_steps(p).steps]
    ['(c)', '(a)', '(b)']
    """
    steps = sorted(plan.steps, key=lambda st: (_exact(st.time), st.action))
    return TimedPlan(tuple(steps), plan.source)


# ------------------------------------------------------------------------------------------------
# Adapters
# ------------------------------------------------------------------------------------------------


def available_engines() -> list[str]:
    """Names of the installed planners that :func:`make_planner` accepts as ``name``.

    The registered planners that are installed (:func:`installed_planners`),
    and any other unified-planning oneshot engine installed on this machine.
    """
    out = list(installed_planners())
    try:
        from unified_planning.engines.mixins.oneshot_planner import OneshotPlannerMixin
        from unified_planning.shortcuts import get_environment

        factory = get_environment().factory
        for name in factory.engines:
            if "[" in name or name.startswith("lpg") or name in PLANNERS:
                continue
            if issubclass(factory.engine(name), OneshotPlannerMixin):
                out.append(name)
    except ImportError:  # pragma: no cover - unified-planning is a dependency
        pass
    return sorted(set(out))


def lpg_binary() -> str | None:
    """Path of the LPG-td binary shipped by up-lpg, or None when up-lpg is not installed."""
    spec = importlib.util.find_spec("up_lpg")
    if spec is None or not spec.submodule_search_locations:
        return None
    for loc in spec.submodule_search_locations:
        p = Path(loc) / ("winlpg.exe" if os.name == "nt" else "lpg")
        if p.is_file():
            return str(p)
    return None


def _up_engine_installed(name: str) -> bool:
    """Whether unified-planning's factory knows the engine ``name`` on this machine."""
    try:
        from unified_planning.shortcuts import get_environment
    except ImportError:  # pragma: no cover - unified-planning is a dependency
        return False
    _quiet_up()
    return name in get_environment().factory.engines


def _module_installed(module: str) -> bool:
    """Whether ``module`` can be imported (found without importing it: listing planners stays fast)."""
    return importlib.util.find_spec(module) is not None


def _first_line(text: str, default: str) -> str:
    text = str(text).strip()
    return text.splitlines()[0] if text else default


# ------------------------------------------------------------------------------------------------
# Planner processes: a memory limit inside the child, a wall-clock limit enforced by the parent
# ------------------------------------------------------------------------------------------------

_MIB = 1 << 20

#: What a planner that could not allocate memory tends to print (Python, C++, C and glibc).
_OUT_OF_MEMORY = re.compile(r"MemoryError|bad_alloc|out of memory|cannot allocate memory|memory exhausted",
                            re.IGNORECASE)


def _set_address_limit(limit: int) -> None:
    """Limit this process's address space to ``limit`` bytes (``RLIMIT_AS``), never above the hard limit."""
    import resource

    _, hard = resource.getrlimit(resource.RLIMIT_AS)
    if hard != resource.RLIM_INFINITY:
        limit = min(limit, hard)
    resource.setrlimit(resource.RLIMIT_AS, (limit, hard))


def _memory_preexec(memory_mib: float | None) -> Callable[[], None] | None:
    """The ``preexec_fn`` of a planner command: its address space limited to ``memory_mib`` MiB.

    The limit is absolute here: ``exec`` gives the planner a fresh address space.
    """
    if memory_mib is None:
        return None
    import resource  # noqa: F401 - imported here, in the parent: the forked child only finds it loaded

    limit = int(memory_mib * _MIB)
    return lambda: _set_address_limit(limit)


def _address_space() -> int:
    """The size of this process's address space in bytes (Linux ``/proc/self/statm``), 0 where unknown."""
    try:
        with open("/proc/self/statm") as fh:
            return int(fh.read().split()[0]) * os.sysconf("SC_PAGE_SIZE")
    except (OSError, ValueError, IndexError):
        return 0


def _die_with_parent(parent: int) -> None:
    """In a planner's child: be killed when the forking thread ends (Linux ``PR_SET_PDEATHSIG``).

    The parent enforces the timeout; a parent killed mid-call (SIGKILL, a worker
    stopped) would otherwise leave the child planning on, with nobody waiting.
    Elsewhere a no-op; a parent already gone ends the child at once.
    """
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGKILL, 0, 0, 0)   # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        return
    if os.getppid() != parent:   # it died before the request took effect
        os._exit(70)


#: The exit status of a planner process that ran out of memory before it could answer.
_EXIT_OUT_OF_MEMORY = 71


def _memory_reason(who: str, memory_mib: float | None) -> str:
    """``planner tamer: ran out of memory (limit 2048 MiB)``."""
    limit = "" if memory_mib is None else f" (limit {memory_mib:g} MiB)"
    return f"{who}: ran out of memory{limit}"


def _died_reason(who: str, returncode: int, memory_mib: float | None, output: str = "") -> str:
    """Why a planner process that died on a signal gave no plan."""
    sig = _signal_name(returncode)
    memory = ("" if memory_mib is None or -returncode not in (signal.SIGABRT, signal.SIGSEGV, signal.SIGKILL,
                                                               signal.SIGBUS)
              else f"; perhaps out of memory, limit {memory_mib:g} MiB")
    last = f" (last output: {output}{memory})" if output else (f" ({memory[2:]})" if memory else "")
    return f"{who} died on {sig} without a plan{last}"


#: Planner processes that were closed and may still be exiting; reaped by :func:`_reap_children`.
_CHILDREN: list[int] = []

_HEADER = 8   # bytes of a message's length, big-endian


def _reap_children() -> None:
    """Wait for the planner processes that have exited since they were closed (no zombies are kept)."""
    for pid in list(_CHILDREN):
        try:
            done, _ = os.waitpid(pid, os.WNOHANG)
        except ChildProcessError:
            done = pid
        if done:
            with contextlib.suppress(ValueError):   # another thread reaped it first
                _CHILDREN.remove(pid)


def _close_descriptors_except(keep: tuple[int, ...]) -> None:
    """Close every file descriptor of this process but those in ``keep``."""
    try:
        fds = [int(name) for name in os.listdir("/proc/self/fd")]
    except OSError:   # not Linux
        fds = list(range(3, 256))
    for fd in fds:
        if fd not in keep:
            with contextlib.suppress(OSError):
                os.close(fd)


def _write_message(fd: int, data: bytes) -> None:
    view = memoryview(len(data).to_bytes(_HEADER, "big") + data)
    while view:
        view = view[os.write(fd, view):]


def _read_message(fd: int, deadline: float | None) -> tuple[bytes | None, bool]:
    """Read one message; return ``(data, timed_out)`` (data None at the end of the pipe or a timeout)."""
    buf = bytearray()
    want = _HEADER
    header = True
    poller = select.poll()   # not select.select, which refuses descriptors numbered 1024 and above
    poller.register(fd, select.POLLIN)
    while len(buf) < want:
        wait = None if deadline is None else max(0.0, deadline - time.monotonic())
        if not poller.poll(None if wait is None else max(0, math.ceil(wait * 1000))):
            return None, True
        chunk = os.read(fd, min(1 << 20, want - len(buf)))
        if not chunk:
            return None, False
        buf += chunk
        if header and len(buf) == _HEADER:
            want = _HEADER + int.from_bytes(buf, "big")
            header = False
    return bytes(buf[_HEADER:]), False


class _PlannerProcess:
    """A forked child process that runs one planner's calls on one problem, one call at a time.

    The child is forked at the first call, so it shares this process's
    address space as it was then (the problem, the imported engine); a call
    sends it the state to plan from (pickled) and reads back the answer (a
    plan, a :class:`NoPlan`, or an error's message).  It keeps serving calls,
    so a call costs a pipe's round trip, not a fork.  Its address space is
    limited (``RLIMIT_AS``) to the one at the fork plus ``memory_mib``; it
    ends itself after running out of memory, or when it has grown past half
    the limit.  The parent kills it when a call runs past its timeout.  A
    call that finds it gone (killed, dead, ended) forks a new one.

    Parameters
    ----------
    solve : callable
        ``solve(state) -> TimedPlan | NoPlan``, run in the child.
    who : str
        ``planner tamer``, for the reasons.
    memory_mib : float or None
    """

    def __init__(self, solve: Callable[[frozenset[str] | None], TimedPlan | NoPlan], who: str,
                 memory_mib: float | None):
        import threading

        self.solve = solve
        self.who = who
        self.memory_mib = memory_mib
        self.lock = threading.Lock()    # one call at a time (the plus executor plans from threads)
        self.pid: int | None = None
        self.owner: int | None = None   # the process that forked it (a fork of ours must not use it)
        self.requests = self.answers = -1
        self.forks = 0

    def call(self, state: frozenset[str] | None, timeout: float | None) -> TimedPlan | NoPlan:
        """Plan from ``state`` in the child; a timeout, running out of memory or a death is a NoPlan."""
        with self.lock:
            _reap_children()
            if self.pid is not None and self.owner == os.getpid() and self._exited():
                self._close_pipes()   # it died between calls (killed from outside): reaped, replaced
                self.pid = None
            if self.pid is None or self.owner != os.getpid():
                self._fork()
            deadline = None if timeout is None else time.monotonic() + timeout
            try:
                _write_message(self.requests, pickle.dumps(state, protocol=pickle.HIGHEST_PROTOCOL))
                data, timed_out = _read_message(self.answers, deadline)
            except OSError:   # the child is gone (a broken pipe): said below
                data, timed_out = None, False
            except BaseException:   # interrupted while it works: it is not left running
                self.close(kill=True)
                raise
            if timed_out:
                self.close(kill=True)
                return NoPlan(f"{self.who}: timed out after {timeout:g} s")
            if data is None:
                returncode = self.close(wait=True)
                if returncode is not None and returncode < 0:
                    return NoPlan(_died_reason(self.who, returncode, self.memory_mib))
                if returncode == _EXIT_OUT_OF_MEMORY:
                    return NoPlan(_memory_reason(self.who, self.memory_mib))
                return NoPlan(f"{self.who}: its process ended (status {returncode}) without an answer")
            (kind, value), retire = pickle.loads(data)
            if retire:
                self.close()
        if kind == "ok":
            return value
        if kind == "memory" or (_OUT_OF_MEMORY.search(value) and self.memory_mib is not None):
            return NoPlan(_memory_reason(self.who, self.memory_mib))
        raise PlannerError(value)

    def close(self, kill: bool = False, wait: bool = False) -> int | None:
        """End the child (its requests' pipe closed; ``kill``: SIGKILL); with ``wait``, its return code."""
        if self.pid is None or self.owner != os.getpid():
            self.pid = None
            return None
        self._close_pipes()
        pid, self.pid = self.pid, None
        if kill:
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)
        if wait or kill:
            try:
                return os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1])
            except ChildProcessError:
                return None
        _CHILDREN.append(pid)   # it exits on the end of its requests; reaped at a later call
        return None

    def _exited(self) -> bool:
        """Whether the child has exited (reaping it)."""
        try:
            return os.waitpid(self.pid, os.WNOHANG)[0] != 0
        except ChildProcessError:   # reaped by someone else
            return True

    def _close_pipes(self) -> None:
        for fd in (self.requests, self.answers):
            with contextlib.suppress(OSError):
                os.close(fd)
        self.requests = self.answers = -1

    def __del__(self):
        with contextlib.suppress(Exception):
            self.close()

    def _fork(self) -> None:
        limit = None if self.memory_mib is None else _address_space() + int(self.memory_mib * _MIB)
        for stream in (sys.stdout, sys.stderr):   # what is buffered would be written twice
            with contextlib.suppress(Exception):
                stream.flush()
        req_r, req_w = os.pipe()
        ans_r, ans_w = os.pipe()
        parent = os.getpid()
        pid = os.fork()
        if pid == 0:   # the child: serves calls until its requests end, then exits, whatever happens
            code = 0
            try:
                # every descriptor but the standard streams and its own two pipe ends: another
                # process's pipes, and a results folder's lock (an flock held while any copy of its
                # descriptor is open: the next run on that folder would be refused)
                _close_descriptors_except((0, 1, 2, req_r, ans_w))
                # the parent's objects are left out of every collection: a collection would touch,
                # hence copy, every page they are on
                gc.freeze()
                for sig in (signal.SIGINT, signal.SIGTERM):   # not the parent's handlers
                    signal.signal(sig, signal.SIG_DFL)
                _die_with_parent(parent)
                if limit is not None:
                    _set_address_limit(limit)
                self._serve(req_r, ans_w, limit)
            except MemoryError:   # out of memory where no answer could be built or sent
                code = _EXIT_OUT_OF_MEMORY
            except BaseException:   # noqa: BLE001 - the parent reports the missing answer
                code = 70
            finally:
                os._exit(code)
        os.close(req_r)
        os.close(ans_w)
        self.pid, self.owner, self.requests, self.answers = pid, os.getpid(), req_w, ans_r
        self.forks += 1

    def _serve(self, requests: int, answers: int, limit: int | None) -> None:
        """The child's loop: read a state, plan, answer; return at the end of the requests."""
        while True:
            data, _ = _read_message(requests, None)
            if data is None:
                return
            try:
                answer = ("ok", self.solve(pickle.loads(data)))
            except MemoryError:
                answer = ("memory", "")
            except (PlannerError, PlanError) as exc:
                answer = ("error", str(exc))
            except Exception as exc:   # noqa: BLE001 - reported to the parent as one line
                answer = ("error", f"{self.who} crashed: {type(exc).__name__}: {_first_line(str(exc), '')}")
            retire = answer[0] == "memory" or (
                limit is not None and _address_space() > limit - int(self.memory_mib * _MIB) // 2)
            try:
                out = pickle.dumps((answer, retire), protocol=pickle.HIGHEST_PROTOCOL)
            except MemoryError:
                out, retire = pickle.dumps((("memory", ""), True)), True
            _write_message(answers, out)
            if retire:
                return


class UPPlanner(Planner):
    """A unified-planning ``OneshotPlanner`` engine by name (``tamer``, ``aries``, ...).

    Parameters
    ----------
    engine : str
        The engine's name in unified-planning's factory.
    timeout : float, optional
        Passed to the engine, and enforced: the engine runs in a child process,
        killed when the time is up (tamer itself ignores timeouts).
    memory_mib : float, optional
        What the engine's process may add to this one's address space, in MiB
        (default :data:`DEFAULT_PLANNER_MEMORY`; None: no limit).

    Every call runs the engine in a child process forked from this one
    (:class:`_PlannerProcess`, one per problem, kept for the next calls on it):
    running out of memory or time, or dying, is "no plan" with the reason, and
    this process keeps nothing of the engine's run.
    """

    #: Problems whose planner process is kept (the oldest one's process ends beyond this).
    processes_kept = 4

    sort_simultaneous = True   # tamer lists simultaneous steps in an order that follows memory addresses

    def __init__(self, engine: str = "tamer", timeout: float | None = None,
                 memory_mib: float | None = DEFAULT_PLANNER_MEMORY):
        super().__init__(timeout, memory_mib)
        self.name = engine
        self._processes: dict[int, tuple[GroundProblem, _PlannerProcess]] = {}

    def _plan(self, request: PlanRequest) -> TimedPlan | NoPlan:
        return self.process(request.problem).call(request.state, self.timeout)

    def process(self, problem: GroundProblem) -> _PlannerProcess:
        """The process that plans ``problem`` (forked at its first call)."""
        hit = self._processes.pop(id(problem), None)
        if hit is None or hit[0] is not problem:
            _quiet_up()
            from unified_planning.shortcuts import get_environment

            get_environment().factory.engine(self.name)   # imported here, once, not in every child

            planner = weakref.ref(self)   # no cycle: a planner dropped ends its processes at once

            def solve(state, problem=problem):
                return planner()._solve(PlanRequest(problem, state))

            hit = (problem, _PlannerProcess(solve, f"planner {self.name}", self.memory_mib))
        self._processes[id(problem)] = hit   # most recent last; the problem is kept so its id is not reused
        while len(self._processes) > self.processes_kept:
            oldest = next(iter(self._processes))
            self._processes.pop(oldest)[1].close()
        return hit[1]

    def __del__(self):
        with contextlib.suppress(Exception):
            self.close()

    def close(self) -> None:
        """End every planner process of this planner (they also end with this process)."""
        for _, proc in self._processes.values():
            proc.close()
        self._processes.clear()

    def _solve(self, request: PlanRequest) -> TimedPlan | NoPlan:
        """Solve ``request`` with the engine in this process (what the child of :meth:`_plan` runs)."""
        from unified_planning.engines import PlanGenerationResultStatus as S
        from unified_planning.plans import PlanKind
        from unified_planning.shortcuts import OneshotPlanner

        problem = request.problem
        _quiet_up()
        upp = request.up_problem
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                with OneshotPlanner(name=self.name) as engine:
                    kwargs = {} if self.timeout is None else {"timeout": self.timeout}
                    result = engine.solve(upp, **kwargs)
        except Exception as exc:  # noqa: BLE001 - engines raise many kinds; all mean "cannot run"
            msg = _first_line(str(exc), type(exc).__name__)
            limit = _engine_limit(self.name, upp, problem)
            if limit is not None:
                for user_name, internal in problem.up_names.items():   # the user's names, not ours
                    msg = re.sub(rf"(?<![\w-]){re.escape(internal)}(?![\w-])", user_name, msg)
                raise PlannerError(f"planner {self.name} cannot solve {problem.problem_path}: {limit};"
                                   f" use another planner, e.g. --planner lpg ({msg})") from None
            raise PlannerError(f"planner {self.name} cannot solve {problem.problem_path}: {msg}") from None
        if result.status in (S.SOLVED_SATISFICING, S.SOLVED_OPTIMALLY) and result.plan is not None:
            if result.plan.kind is not PlanKind.TIME_TRIGGERED_PLAN:
                raise PlannerError(f"planner {self.name} returned a {result.plan.kind.name} plan, expected"
                                   " a time-triggered plan")
            steps = []
            for start, ai, dur in result.plan.timed_actions:
                name = canonical_fact(ai.action.name, (str(p) for p in ai.actual_parameters))
                act = problem.actions.get(name)
                if act is None:
                    raise PlannerError(f"planner {self.name} returned unknown action {name}")
                steps.append(PlanStep(float(start), name, float(dur) if act.durative and dur is not None
                                      else (act.duration[0] if act.durative else None)))
            return TimedPlan(tuple(steps), self.name)
        if result.status in (S.TIMEOUT, S.MEMOUT):
            return NoPlan(f"planner {self.name}: {result.status.name.lower()}"
                          + ("" if self.timeout is None or result.status is S.MEMOUT
                             else f" after {self.timeout:g} s"))
        if result.status in (S.UNSOLVABLE_PROVEN, S.UNSOLVABLE_INCOMPLETELY):
            return NoPlan(f"planner {self.name}: {result.status.name.lower().replace('_', ' ')}")
        logs = [_first_line(m.message, "") for m in (result.log_messages or []) if m.message.strip()]
        why = f" ({logs[-1]})" if logs else ""
        raise PlannerError(f"planner {self.name} failed on {problem.problem_path}: {result.status.name}{why}")


def _engine_limit(engine: str, upp, problem: GroundProblem | None = None) -> str | None:
    """Say which feature of the problem the engine declares it does not support, if one does.

    up-tamer declares flat typing only (its ``supported_kind``); the
    unified-planning factory only warns when a named engine is given a problem
    beyond it, and tamer then fails with ``TypeCheckingError: Found a fluent
    reference having non-compatible children`` or ``RedefinitionError``
    (it declares each object once per type and supertype).  That is the
    engine's limit, not the domain's nor our translation's.
    """
    try:
        from unified_planning.shortcuts import get_environment

        cls = get_environment().factory.engine(engine)
        kind = upp.kind
        if cls.supports(kind):
            return None
        supported = cls.supported_kind()
    except Exception:  # noqa: BLE001 - only a better message is at stake
        return None
    if kind.has_hierarchical_typing() and not supported.has_hierarchical_typing():
        user = {} if problem is None else {v: k for k, v in problem.up_names.items()}
        sub = next((t for t in upp.user_types if t.father is not None), None)
        where = ""
        if sub is not None:
            dad = sub.father.name.lower()
            if dad in user and user[dad].startswith("(either"):
                # the reader put (either a b) above a and b: a hierarchy tamer cannot read either
                where = f" ({sub.name} in {user[dad]})"
            else:
                where = f" ({user.get(sub.name.lower(), sub.name)} - {user.get(dad, sub.father.name)})"
        return (f"the engine does not support type hierarchies{where}, a limit of {engine}, not of the"
                " domain")
    return "the engine does not support every feature of this problem (unified-planning's check)"


@contextlib.contextmanager
def _pddl_files(request: PlanRequest):
    """Yield ``(domain, problem, rename)``: the original files as absolute paths, or files written for the state."""
    problem = request.problem
    if request.state is None:
        yield os.path.abspath(problem.domain_path), os.path.abspath(problem.problem_path), None
        return
    from unified_planning.io import PDDLWriter

    writer = PDDLWriter(request.up_problem)
    with tempfile.TemporaryDirectory(prefix="olisipo-") as tmp:
        d, p = os.path.join(tmp, "domain.pddl"), os.path.join(tmp, "problem.pddl")
        writer.write_domain(d)
        writer.write_problem(p)

        def rename(token: str) -> str:
            return writer.get_item_named(token.lower()).name

        yield d, p, rename


def _signal_name(returncode: int) -> str:
    """``SIGSEGV`` for a process killed by signal 11 (a negative return code)."""
    import signal

    try:
        return signal.Signals(-returncode).name
    except ValueError:
        return f"signal {-returncode}"


def _tail(proc: subprocess.CompletedProcess) -> str:
    """The last line the process wrote (stderr first), for an error message."""
    return ((proc.stderr or "").strip() or (proc.stdout or "").strip() or "no output").splitlines()[-1].strip()


#: What LPG-td 1.4 writes in its plan file (after the ``;`` header) when it finds no plan.
_LPG_NO_SOLUTION = re.compile(r"^\s*no solution\s*$", re.IGNORECASE | re.MULTILINE)


class LPGPlanner(Planner):
    """LPG-td, run from the binary that up-lpg ships.

    up-lpg 0.1.3's own reader rejects the plans of the binary it bundles (LPG-td
    1.4 prints ``[1.0000])``, a stray parenthesis), so this class runs the
    binary itself and reads the plan file with :func:`parse_plan_text`.

    LPG-td ends in three ways without a plan, each "no plan" with its reason in
    :attr:`Planner.last_failure`: a plan file reading ``no solution``; no plan
    file, having printed that the goals cannot be reached; and death on a
    signal (a segmentation fault on some unsolvable problems, e.g. a replan from
    a state where an abandoned move left a robot nowhere).  An exit with a
    positive status and no plan is a failure (:class:`PlannerError`).

    Parameters
    ----------
    seed : int
        LPG's random seed (LPG is a local-search planner): a fixed seed makes runs repeatable.
    timeout : float, optional
        CPU time limit passed to LPG (``-cputime``), and a wall-clock limit on the process.
    memory_mib : float, optional
        Address-space limit of the LPG process in MiB (default :data:`DEFAULT_PLANNER_MEMORY`;
        None: none); running out of it is "no plan".
    """

    name = "lpg"

    def __init__(self, seed: int = 1, timeout: float | None = None,
                 memory_mib: float | None = DEFAULT_PLANNER_MEMORY):
        super().__init__(timeout, memory_mib)
        self.seed = seed

    def __repr__(self) -> str:
        return "LPGPlanner()"

    def _plan(self, request: PlanRequest) -> TimedPlan | NoPlan:
        binary = lpg_binary()
        if binary is None:
            raise PlannerError("planner lpg is not installed: pip install 'olisipo_pgm[lpg]' (up-lpg)")
        problem = request.problem
        with _pddl_files(request) as (dom, prob, rename), \
                tempfile.TemporaryDirectory(prefix="olisipo-lpg-") as tmp:
            cmd = [binary, "-o", dom, "-f", prob, "-n", "1", "-out", "plan", "-seed", str(self.seed)]
            if self.timeout is not None:
                cmd += ["-cputime", str(int(max(1, self.timeout)))]
            try:
                proc = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True,
                                      timeout=None if self.timeout is None else self.timeout + 5,
                                      preexec_fn=_memory_preexec(self.memory_mib))
            except subprocess.TimeoutExpired:
                return NoPlan(f"planner lpg: timed out after {self.timeout:g} s")
            except OSError as exc:
                raise PlannerError(f"planner lpg cannot run: {exc.strerror}") from None
            out = os.path.join(tmp, "plan")
            text = Path(out).read_text(errors="replace") if os.path.isfile(out) else None
        if text is not None and _LPG_NO_SOLUTION.search(text):
            return NoPlan("planner lpg: no solution")
        if text is None:
            if self.memory_mib is not None and _OUT_OF_MEMORY.search(proc.stdout + proc.stderr):
                return NoPlan(_memory_reason("planner lpg", self.memory_mib))
            if proc.returncode < 0:
                return NoPlan(f"planner lpg died on {_signal_name(proc.returncode)} without a plan"
                              f" (last output: {_tail(proc)})")
            if proc.returncode > 0 and "no solution" not in proc.stdout.lower() \
                    and "can not be reached" not in proc.stdout.lower():
                raise PlannerError(f"planner lpg failed on {problem.problem_path} (status"
                                   f" {proc.returncode}): {_tail(proc)}")
            return NoPlan(f"planner lpg: no solution ({_tail(proc)})")
        return parse_plan_text(text, problem, "lpg", rename)


class PlanFilePlanner(Planner):
    """A fixed plan read from a file; it cannot replan from another state.

    Parameters
    ----------
    path : str or Path
    timeout, memory_mib : float, optional
        Ignored (reading a file takes no time or memory worth limiting).
    """

    def __init__(self, path: str | Path, timeout: float | None = None,
                 memory_mib: float | None = DEFAULT_PLANNER_MEMORY):
        super().__init__(timeout, memory_mib)
        self.path = str(path)
        self.name = self.path

    def _plan(self, request: PlanRequest) -> TimedPlan:
        if request.state is not None:
            raise PlannerError(f"plan file {self.path} cannot replan from an observed state: use a planner"
                               " (--planner NAME or --planner-cmd CMD) for runs that may replan")
        return read_plan_file(self.path, request.problem)


class CommandPlanner(Planner):
    """An external planner command such as ``"popf {domain} {problem}"``.

    The template's ``{domain}`` and ``{problem}`` are replaced by (quoted)
    absolute file paths, since the command runs in a temporary directory;
    with a ``{plan}`` field the planner is expected to write its plan to that
    file, otherwise its standard output is read, keeping the last block of
    plan lines.  Replanning writes the re-initialised problem with
    unified-planning's PDDL writer.

    Parameters
    ----------
    template : str
    timeout : float, optional
        Wall-clock limit; a planner that runs out of time found no plan.
    memory_mib : float, optional
        Address-space limit of the command's processes in MiB (``RLIMIT_AS``, inherited by
        what the shell starts; default :data:`DEFAULT_PLANNER_MEMORY`; None: none).  A
        command that runs out of it (it prints ``MemoryError``, ``bad_alloc``, ``out of
        memory``...) found no plan.
    """

    def __init__(self, template: str, timeout: float | None = None,
                 memory_mib: float | None = DEFAULT_PLANNER_MEMORY):
        for key in ("{domain}", "{problem}"):
            if key not in template:
                raise PlannerError(f"planner command {template!r}: expected a {key} field, e.g."
                                   " 'popf {domain} {problem}'")
        try:
            template.format(domain="d", problem="p", plan="o")
        except (KeyError, IndexError, ValueError) as exc:
            raise PlannerError(f"planner command {template!r}: bad template ({exc}); the fields are"
                               " {domain}, {problem} and {plan}") from None
        super().__init__(timeout, memory_mib)
        self.template = template
        self.name = template

    def _plan(self, request: PlanRequest) -> TimedPlan | NoPlan:
        problem = request.problem
        with _pddl_files(request) as (dom, prob, rename), \
                tempfile.TemporaryDirectory(prefix="olisipo-cmd-") as tmp:
            plan_path = os.path.join(tmp, "plan.txt")
            cmd = self.template.format(domain=shlex.quote(dom), problem=shlex.quote(prob),
                                       plan=shlex.quote(plan_path))
            try:
                proc = subprocess.run(cmd, shell=True, cwd=tmp, capture_output=True, text=True,
                                      timeout=self.timeout, preexec_fn=_memory_preexec(self.memory_mib))
            except subprocess.TimeoutExpired:
                return NoPlan(f"planner command {self.template!r}: timed out after {self.timeout:g} s")
            if "{plan}" in self.template:
                if not os.path.isfile(plan_path):
                    return self._no_plan(proc)
                text = Path(plan_path).read_text(errors="replace")
                plan = parse_plan_text(text, problem, self.template, rename)
            else:
                plan = parse_plan_text(proc.stdout, problem, self.template, rename, lenient=True)
        if not plan.steps and not problem.goal_holds(request.init):
            return self._no_plan(proc)
        return plan

    def _no_plan(self, proc: subprocess.CompletedProcess) -> NoPlan:
        if self.memory_mib is not None and proc.returncode != 0 and _OUT_OF_MEMORY.search(
                (proc.stdout or "") + (proc.stderr or "")):
            return NoPlan(_memory_reason(f"planner command {self.template!r}", self.memory_mib))
        if proc.returncode < 0:
            return NoPlan(f"planner command {self.template!r} died on {_signal_name(proc.returncode)}"
                          f" without a plan (last output: {_tail(proc)})")
        if proc.returncode != 0:
            raise PlannerError(f"planner command {self.template!r} failed with status {proc.returncode}:"
                               f" {_tail(proc)}")
        return NoPlan(f"planner command {self.template!r} printed no plan (last output: {_tail(proc)})")


class CachedPlanner:
    """Cache a planner's plans by (problem identity, state).

    Parameters
    ----------
    planner : Planner or SupportsPlan
        A planner, or a wrapper such as :class:`TolerantPlanner`.

    Attributes
    ----------
    planner : Planner
    calls, hits, misses : int
        Calls to :meth:`plan`, answered from the cache, and passed on.
    last_failure : str or None
        Why the last call (cached or not) gave no plan.
    last_error : str or None
        The error behind it, for a tolerant planner (see :attr:`Planner.last_error`).
    """

    def __init__(self, planner: SupportsPlan):
        self.planner = planner
        self.name = planner.name
        self.calls = 0
        self.hits = 0
        self.misses = 0
        self.last_failure: str | None = None
        self.last_error: str | None = None
        self._cache: dict[tuple[int, frozenset[str] | None],
                          tuple[GroundProblem, TimedPlan | None, str | None, str | None]] = {}

    def __repr__(self) -> str:
        return f"CachedPlanner({self.planner!r})"

    def plan(self, problem: GroundProblem, state: frozenset[str] | None = None) -> TimedPlan | None:
        """Return the cached plan for ``(problem, state)``, planning it on the first call."""
        self.calls += 1
        key = (id(problem), None if state is None else frozenset(state))
        hit = self._cache.get(key)
        if hit is not None and hit[0] is problem:
            self.hits += 1
            self.last_failure, self.last_error = hit[2], hit[3]
            return hit[1]
        self.misses += 1
        plan = self.planner.plan(problem, state)
        self.last_failure = None if plan is not None else (
            getattr(self.planner, "last_failure", None) or f"planner {self.name} found no plan")
        self.last_error = None if plan is not None else getattr(self.planner, "last_error", None)
        # the problem is kept so that its id is not reused
        self._cache[key] = (problem, plan, self.last_failure, self.last_error)
        return plan

    def clear(self) -> None:
        """Forget every cached plan."""
        self._cache.clear()


# ------------------------------------------------------------------------------------------------
# The registry
# ------------------------------------------------------------------------------------------------


def _always() -> bool:
    """A plan source that is always installed (a plan file, a command)."""
    return True


@dataclass(frozen=True, slots=True)
class PlannerSpec(Entry):
    """A plan source's registry entry: where its factory lives, and how to tell it is installed.

    The target (``module:attribute``) is imported on first use, as in
    unified-planning's engine factory, so that listing the planners imports
    none of them.  The factory is called as ``factory(timeout=..., memory_mib=...)``
    for a planner by name, or ``factory(argument, timeout=..., memory_mib=...)``
    for a source that takes one (a plan file, a command).

    Attributes
    ----------
    argument : str or None
        None for a planner chosen by name; ``"plan_file"`` or ``"command"``
        for a source that needs that argument of :func:`make_planner`.
    kwargs : tuple of (str, object)
        Extra keyword arguments of the factory (e.g. the engine's name).
    installed : callable
        ``installed() -> bool``: whether it can run on this machine.
    install : str
        What to install when it cannot.
    """

    argument: str | None = None
    kwargs: tuple[tuple[str, object], ...] = ()
    installed: Callable[[], bool] = field(default=_always, compare=False)
    install: str = ""

    def conflicts(self, other: Entry) -> bool:
        """Another target, or the same factory with other arguments (``tamer`` and ``aries``)."""
        return self.target != other.target or self.kwargs != getattr(other, "kwargs", ())

    def create(self, *args, timeout: float | None = None,
               memory_mib: float | None = DEFAULT_PLANNER_MEMORY) -> Planner:
        """Return a fresh planner from this entry."""
        if not self.installed():
            raise PlannerError(f"planner {self.name} is not installed: {self.install}; installed:"
                               f" {', '.join(installed_planners()) or 'none'}")
        return self.resolve()(*args, timeout=timeout, memory_mib=memory_mib, **dict(self.kwargs))


#: Every registered plan source by name (a live, read-only mapping to :class:`PlannerSpec`).
PLANNERS: Registry[PlannerSpec] = Registry("planner", "olisipo_pgm.planning:PLANNERS", conflict=PlannerError,
                                           unknown=PlannerError)


def register_planner(name: str, target: str, summary: str, *, argument: str | None = None,
                     kwargs: Mapping[str, object] | None = None,
                     installed: Callable[[], bool] | None = None, install: str = "") -> PlannerSpec:
    """Register a plan source under ``name`` (``target`` is ``"package.module:callable"``).

    Parameters
    ----------
    name : str
        Lower-case name, as given to ``--planner``.
    target : str
        The factory, imported on first use; it returns a :class:`Planner`.
    summary : str
        One line saying what it is.
    argument : {None, "plan_file", "command"}
        For sources that take an argument rather than a name.
    kwargs : mapping, optional
        Extra keyword arguments of the factory.
    installed : callable, optional
        ``installed() -> bool``; by default always installed.  A module-level
        function (not a lambda) lets the entry travel to the workers of a run.
    install : str
        What to install when it is not.

    Raises
    ------
    PlannerError
        If ``name`` is taken by another target.
    """
    return PLANNERS.register(PlannerSpec(name, target, summary, argument, tuple(sorted((kwargs or {}).items())),
                                         installed or _always, install))


def installed_planners() -> tuple[str, ...]:
    """The registered planners chosen by name (not plan files or commands) that can run here."""
    return tuple(n for n, s in PLANNERS.items() if s.argument is None and s.installed())


def describe_planners() -> str:
    """One phrase for help texts: every planner by name, and which are installed.

    >>> "tamer" in describe_planners()
    True
    """
    names = [n for n, s in PLANNERS.items() if s.argument is None]
    have = set(installed_planners())
    return ", ".join(n if n in have else f"{n} (not installed: {PLANNERS[n].install})" for n in names)


def make_planner(name: str | None = None, plan_file: str | Path | None = None,
                 command: str | None = None, timeout: float | None = None,
                 memory_mib: float | None = DEFAULT_PLANNER_MEMORY) -> Planner:
    """Return the planner asked for: an engine by name (default ``tamer``), a plan file, or a command.

    The front door to the registry (:data:`PLANNERS`).

    Parameters
    ----------
    name : str, optional
        A registered planner (``tamer``, ``aries``, ``lpg``) or any other
        unified-planning oneshot engine installed.
    plan_file : str or Path, optional
    command : str, optional
        A command template with ``{domain}`` and ``{problem}`` (and optionally ``{plan}``).
    timeout : float, optional
        Wall-clock limit of one call, in seconds (None: none).
    memory_mib : float, optional
        Memory limit of one call, in MiB (default :data:`DEFAULT_PLANNER_MEMORY`; None: none);
        see :class:`Planner`.

    Raises
    ------
    PlannerError
        More than one source, an unknown planner, or one that is not installed.

    >>> make_planner().name
    'tamer'
    >>> make_planner(plan_file="p.plan").name
    'p.plan'
    """
    given = [x for x in (name, plan_file, command) if x is not None]
    if len(given) > 1:
        raise PlannerError("expected one plan source: a planner name, a plan file or a planner command")
    if plan_file is not None:
        return PLANNERS["file"].create(plan_file, timeout=timeout, memory_mib=memory_mib)
    if command is not None:
        return PLANNERS["command"].create(command, timeout=timeout, memory_mib=memory_mib)
    engine = (name or "tamer").strip().lower()
    spec = PLANNERS.get(engine)
    if spec is not None and spec.argument is None:
        return spec.create(timeout=timeout, memory_mib=memory_mib)
    if spec is None and engine not in ("file", "command") and _up_engine_installed(engine):
        return UPPlanner(engine, timeout, memory_mib)
    raise PlannerError(f"unknown planner {engine!r}: expected one of {describe_planners()}")


def default_planner(problem: GroundProblem) -> tuple[str, str | None]:
    """Name the planner to use on ``problem`` when the user names none, and why if not ``tamer``.

    ``tamer`` is the default; where it declares that it does not support a
    feature of the problem (:func:`_engine_limit`: a type hierarchy, for
    up-tamer) and LPG is installed, ``lpg`` is used instead (docs/MODEL.md,
    section 9).  The choice depends on the problem's features only, never on
    a planner run, so it is the same on every machine that has both planners.

    Returns
    -------
    (str, str or None)
        The planner's name, and the one-line reason when it is not ``tamer``.

    >>> from olisipo_pgm.data import bundled
    >>> from olisipo_pgm.pddl import load_problem
    >>> default_planner(load_problem(*bundled("sf3").pddl_paths()))
    ('tamer', None)
    """
    limit = _engine_limit("tamer", problem.up_problem, problem)
    if limit is None or lpg_binary() is None:
        return "tamer", None
    return "lpg", f"tamer, the default planner, cannot solve this problem: {limit}"


def _tamer_installed() -> bool:
    return _module_installed("up_tamer")


def _aries_installed() -> bool:
    return _module_installed("up_aries")


def _lpg_installed() -> bool:
    return lpg_binary() is not None


# The project's own plan sources, peers in one table.
register_planner("tamer", "olisipo_pgm.planning:UPPlanner",
                 "unified-planning's Tamer engine (up-tamer, a dependency), run in a child process",
                 kwargs={"engine": "tamer"}, installed=_tamer_installed, install="pip install up-tamer")
register_planner("aries", "olisipo_pgm.planning:UPPlanner",
                 "unified-planning's Aries engine", kwargs={"engine": "aries"},
                 installed=_aries_installed, install="pip install up-aries")
register_planner("lpg", "olisipo_pgm.planning:LPGPlanner",
                 "LPG-td 1.4, the binary up-lpg ships, run directly (seed 1)",
                 installed=_lpg_installed, install="pip install 'olisipo_pgm[lpg]'")
register_planner("file", "olisipo_pgm.planning:PlanFilePlanner",
                 "a plan file in the POPF/OPTIC/LPG format (cannot replan)", argument="plan_file")
register_planner("command", "olisipo_pgm.planning:CommandPlanner",
                 "an external planner command with {domain} {problem} [{plan}] fields", argument="command")
