"""A problem for a unified-planning engine written from its ground actions: no types, no parameters.

An engine may refuse a domain for how it is written rather than for what it
asks: up-tamer declares flat typing only, so a domain with a type hierarchy
(``car - vehicle``), an ``either`` type or a re-declared ``object`` is beyond
it, although its ground actions are plain STRIPS with durations.
:func:`ground_up_problem` writes the problem the project already grounded
(:class:`~olisipo_pgm.pddl.GroundProblem`, its reachable actions) as a
unified-planning problem of 0-ary boolean fluents, one per fact, and one
action without parameters per ground action, with the same conditions,
effects and duration bounds:

- a durative action's ``at start`` and ``at end`` conditions and effects at
  its start and end; its ``over all`` conditions on the closed interval from
  its start to its end, so also at its start, except one its own start
  effect makes true (on the open interval, as unified-planning's PDDL reader
  reads ``over all``).  Requiring an over-all condition at the start only
  removes plans -- every plan of the encoding is a plan of the problem -- and
  it keeps up-tamer from starting an action whose over-all condition another
  happening makes true only later (up-tamer gave such invalid plans on the
  open interval: depots and rovers p01 of the test bed);
- an instantaneous action's precondition and effect;
- the goal's literals; the state's facts true, every other fact false.

Its plans are the original problem's plans, with the ground actions' names
mapped back (:attr:`GroundEncoding.names`); they are validated against the
original problem as every plan is.  :class:`~olisipo_pgm.planning.up_engine.UPPlanner`
uses it only where the engine does not support the problem as written, so
every problem an engine already plans is planned as before.

>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem
>>> problem = load_problem(*bundled("sf3").pddl_paths())
>>> enc = ground_encoding(problem)
>>> len(enc.template.actions) == len(problem.actions), enc.template.kind.has_hierarchical_typing()
(True, False)
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

from ..identity import IdentityCache
from ..pddl import GroundProblem

__all__ = ["GroundEncoding", "ground_encoding", "ground_up_problem"]


def _number(x: float) -> Fraction:
    """A duration bound as the exact decimal it was written as (``repr``), not its binary float."""
    return Fraction(repr(float(x)))


@dataclass(frozen=True)
class GroundEncoding:
    """The ground problem written once for unified-planning (see the module docstring).

    Attributes
    ----------
    template : unified_planning.model.Problem
        Every fact false initially; :meth:`problem` clones it and sets a state.
    names : dict
        The ground action's canonical name by the encoding's action name.
    fluents : dict
        The 0-ary fluent of each fact.
    """

    template: Any
    names: dict[str, str]
    fluents: dict[str, Any]

    def problem(self, state: frozenset[str]):
        """A clone of :attr:`template` whose true facts are ``state`` (facts without a fluent are ignored)."""
        upp = self.template.clone()
        true = upp.environment.expression_manager.TRUE()
        for fact in sorted(state):
            f = self.fluents.get(fact)
            if f is not None:
                upp.set_initial_value(f(), true)
        return upp


def _build(problem: GroundProblem, actions=None) -> GroundEncoding:
    from unified_planning.shortcuts import (BoolType, ClosedTimeInterval, DurativeAction, EndTiming, Fluent,
                                            InstantaneousAction, Not, OpenTimeInterval, Problem, StartTiming)

    upp = Problem(f"{problem.name}-ground")
    fluents: dict[str, Any] = {}

    def fluent(fact: str):
        f = fluents.get(fact)
        if f is None:
            f = fluents[fact] = Fluent(f"fact{len(fluents)}", BoolType())
            upp.add_fluent(f, default_initial_value=False)
        return f

    def condition(lit):
        x = fluent(lit.fact)()
        return x if lit.positive else Not(x)

    names: dict[str, str] = {}
    for a in (problem.actions.values() if actions is None else actions):
        name = f"action{len(names)}"
        names[name] = a.name
        if a.durative:
            act = DurativeAction(name)
            lo, hi = a.duration
            if lo == hi:
                act.set_fixed_duration(_number(lo))
            else:
                act.set_closed_duration_interval(_number(lo), _number(hi))
            for lit in a.start_conditions:
                act.add_condition(StartTiming(), condition(lit))
            own = set(a.start_effects)
            for lit in a.overall_conditions:
                # required from the start on, unless the action's own start effect makes it (see above)
                interval = (OpenTimeInterval if lit in own else ClosedTimeInterval)(StartTiming(), EndTiming())
                act.add_condition(interval, condition(lit))
            for lit in a.end_conditions:
                act.add_condition(EndTiming(), condition(lit))
            for lit in a.start_effects:
                act.add_effect(StartTiming(), fluent(lit.fact)(), lit.positive)
            for lit in a.end_effects:
                act.add_effect(EndTiming(), fluent(lit.fact)(), lit.positive)
        else:
            act = InstantaneousAction(name)
            for lit in a.start_conditions:
                act.add_precondition(condition(lit))
            for lit in a.start_effects:
                act.add_effect(fluent(lit.fact)(), lit.positive)
        upp.add_action(act)
    for lit in problem.goal:
        upp.add_goal(condition(lit))
    return GroundEncoding(upp, names, fluents)


_KEPT = IdentityCache(4)
_LOCK = threading.Lock()


def ground_encoding(problem: GroundProblem, beyond: frozenset[str] = frozenset()) -> GroundEncoding:
    """The :class:`GroundEncoding` of ``problem``, built on the first call and kept (the last four).

    ``beyond``: facts outside those grounding reached from ``:init`` (``problem.reachable_facts``)
    that a state holds; the encoding then has the actions reachable with them too
    (``problem.actions.widen``), as a replan from a state the world perturbed needs.
    """
    beyond = frozenset(beyond)

    def make() -> GroundEncoding:
        actions = problem.actions.widen(beyond) if beyond and hasattr(problem.actions, "widen") else None
        return _build(problem, actions)

    with _LOCK:
        return _KEPT.get_or_make((problem,), beyond, make)


def ground_up_problem(problem: GroundProblem, state: frozenset[str] | None = None):
    """The ground encoding of ``problem`` from ``state`` (default ``:init``), and the action names' map.

    From a state with facts grounding did not reach from ``:init``, the encoding also has the
    actions those facts make reachable, so it plans what the problem as written would.
    """
    state = problem.init if state is None else frozenset(state)
    reached = problem.reachable_facts
    beyond = frozenset() if reached is None else frozenset(state - reached)
    enc = ground_encoding(problem, beyond)
    return enc.problem(state), enc.names
