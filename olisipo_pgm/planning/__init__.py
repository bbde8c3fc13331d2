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
the action's bounds, and, outside a trial, unified-planning's time-triggered
validator gives a second opinion on the PDDL 2.1 timing of plans of at most
200 steps (:attr:`Planner.up_validate`).  An invalid plan is refused with a :class:`PlanError` that names
the plan's source and the first failing happening or the unmet goal.  Inside a
trial (docs/MODEL.md section 8) ``plan(..., in_trial=True)`` or
:meth:`Planner.tolerant` turn that, a crash or a timeout into "no plan" with the
reason in :attr:`Planner.last_failure`.

The package, module by module
-----------------------------
* :mod:`~olisipo_pgm.planning.plans`: the values (:class:`PlanStep`, :class:`TimedPlan`, its happenings);
* :mod:`~olisipo_pgm.planning.text`: the plan text format (:func:`parse_plan_text`, :func:`read_plan_file`);
* :mod:`~olisipo_pgm.planning.validation`: :func:`validate_plan` and :func:`check_timed_happenings`;
* :mod:`~olisipo_pgm.planning.state`: the unified-planning problem and PDDL of an observed state, from a
  :class:`~olisipo_pgm.planning.state.ReplanTemplate` built once per problem;
* :mod:`~olisipo_pgm.planning.base`: the :class:`Planner` base, :class:`TolerantPlanner`, :class:`CachedPlanner`;
* :mod:`~olisipo_pgm.planning.sandbox`: planner processes (fork, ``RLIMIT_AS``, deadlines);
* one module per adapter: :mod:`~olisipo_pgm.planning.up_engine`, :mod:`~olisipo_pgm.planning.lpg`,
  :mod:`~olisipo_pgm.planning.plan_file`, :mod:`~olisipo_pgm.planning.command`;
* :mod:`~olisipo_pgm.planning.registry`: :data:`PLANNERS`, :func:`register_planner`, :func:`make_planner`.

Every public name is importable from ``olisipo_pgm.planning`` itself.

Where things go
---------------
A new planner adapter is a module of its own with a subclass of
:class:`Planner` that implements only ``_plan(request) -> TimedPlan | NoPlan``:
run the planner on ``request.problem`` from ``request.state`` (None:
``:init``; the re-initialised unified-planning problem is
``request.up_problem``) and return its plan as printed, or :class:`NoPlan`
with the reason.  The base class validates, orders simultaneous steps and
times the call, so the adapter does not.  Register it at the end of
:mod:`~olisipo_pgm.planning.registry` (or from your own package) with
``register_planner(name, "package.module:Factory", summary, installed=...,
install=...)``; ``--planner NAME``, :func:`make_planner`, the help texts and
every worker of an experiment then know it.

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

from .plans import DURATION_TOLERANCE as DURATION_TOLERANCE
from .plans import PlanStep, PlannedHappening, TimedPlan, sort_simultaneous_steps
from .text import parse_plan_text, read_plan_file
from .validation import UP_VALIDATION_MAX_STEPS, check_timed_happenings, up_verdict, validate_plan
from .state import problem_from_state
from .base import (CachedPlanner, DEFAULT_PLANNER_MEMORY, DEFAULT_PLANNER_TIMEOUT, NoPlan, PlanRequest,
                   Planner, SupportsPlan, TolerantPlanner)
from .sandbox import _PlannerProcess as _PlannerProcess   # the tests drive a planner process
from .up_engine import UPPlanner
from .lpg import LPGPlanner, lpg_binary
from .plan_file import PlanFilePlanner
from .command import CommandPlanner
from .registry import (PLANNERS, PlannerSpec, available_engines, default_planner, describe_planners,
                       installed_planners, make_planner, register_planner)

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
