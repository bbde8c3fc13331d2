"""The dispatcher protocol and the registry of dispatchers.

Every dispatcher of the project (the paper's Olisipo and Esterel, the plain
sequential one, and anything added later) is a step-wise object: a runtime
(the simulator of :mod:`olisipo_pgm.world`, a ROS node, a test) shows it an
:class:`Observation` after each happening and gets back a :class:`Decision`.
It holds no world.  The experiment, the CLI and the documentation find
dispatchers by name in one registry, :data:`DISPATCHERS`; adding one is a
call to :func:`register_dispatcher` in the module that defines it (docs/MODEL.md
section 8 says what a new dispatcher may choose and what it may not change).

This module sits below every policy: :mod:`olisipo_pgm.executor`,
:mod:`olisipo_pgm.baselines` and :mod:`olisipo_pgm.world` import it, never
each other, for the protocol.

Examples
--------
>>> list(DISPATCHERS)[:3]
['olisipo', 'esterel', 'sequential']
>>> describe_dispatcher("esterel")
"ROSPlan's Esterel dispatcher as the paper ran it (docs/MODEL.md section 5)"
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

from .errors import InputError

__all__ = ["Observation", "Decision", "Dispatcher", "DispatcherSpec", "DISPATCHERS", "DEFAULT_MAX_REPLANS",
           "DEFAULT_MAX_HAPPENINGS", "register_dispatcher", "make_dispatcher", "describe_dispatcher",
           "dispatcher_names", "no_plan_reason"]

#: Replans a trial may make (docs/MODEL.md section 5); needing one more is a failure.
DEFAULT_MAX_REPLANS = 10
#: Happenings a trial may dispatch, failed attempts included (docs/MODEL.md section 5).
DEFAULT_MAX_HAPPENINGS = 200


@dataclass(frozen=True, slots=True)
class Observation:
    """What a dispatcher sees after a happening (or at the start).

    Attributes
    ----------
    state : frozenset of str
        The true facts.
    executing : frozenset of str
        The executing actions (canonical names).
    last : Happening or None
        The happening just dispatched (None at the start).
    succeeded : bool or None
        Its outcome.
    """

    state: frozenset[str]
    executing: frozenset[str]
    last: Any = None
    succeeded: bool | None = None


@dataclass(frozen=True, slots=True)
class Decision:
    """What to do next.

    Attributes
    ----------
    kind : str
        ``"dispatch"``, ``"success"`` or ``"failure"``.
    happening : Happening or None
        The happening to dispatch.
    reason : str or None
        Why a run failed.
    abandon : bool
        True right after a replan: the runtime must abandon the executing
        actions (``World.abandon()``) before dispatching.
    """

    kind: str
    happening: Any = None
    reason: str | None = None
    abandon: bool = False


@runtime_checkable
class Dispatcher(Protocol):
    """The step-wise interface of every dispatcher.

    ``happenings`` counts the happenings it dispatched (M3), ``replans`` the
    planner calls after the first plan (M2).
    """

    name: str
    happenings: int
    replans: int

    def next(self, observation: Observation) -> Decision:
        ...


@dataclass(frozen=True, slots=True)
class DispatcherSpec:
    """A registry entry: where the factory lives, and one line that says what it is.

    The target (``module:attribute``) is imported on first use, so that the
    registry can list every dispatcher without importing search engines or
    solvers a run does not need.  It is a dispatcher class with a classmethod
    ``create(problem, model, planner, *, max_replans, max_happenings, **options)``
    (or any callable of that signature) returning a fresh :class:`Dispatcher`;
    the options it understands are listed in its ``OPTIONS`` attribute.
    """

    name: str
    target: str
    summary: str

    def resolve(self) -> Any:
        """Import and return the target (a dispatcher class or a factory function)."""
        module, _, attr = self.target.partition(":")
        return getattr(importlib.import_module(module), attr)

    def factory(self) -> Callable[..., Dispatcher]:
        """The callable that makes a fresh dispatcher (the target's ``create``, or the target)."""
        obj = self.resolve()
        return getattr(obj, "create", obj)

    def options(self) -> tuple[str, ...]:
        """The keyword options the factory understands beyond the budgets."""
        return tuple(getattr(self.resolve(), "OPTIONS", ()))


_REGISTRY: dict[str, DispatcherSpec] = {}


def register_dispatcher(name: str, target: str, summary: str) -> None:
    """Register a dispatcher factory under ``name`` (``target`` is ``"package.module:callable"``).

    Raises
    ------
    ValueError
        If ``name`` is taken by another target.
    """
    old = _REGISTRY.get(name)
    if old is not None and old.target != target:
        raise ValueError(f"dispatcher name {name!r} is taken by {old.target}")
    _REGISTRY[name] = DispatcherSpec(name, target, summary)


class _Names(Mapping):
    """A read-only view of the registry, in registration order."""

    def __getitem__(self, name: str) -> DispatcherSpec:
        return _REGISTRY[name]

    def __iter__(self):
        return iter(_REGISTRY)

    def __len__(self) -> int:
        return len(_REGISTRY)

    def __repr__(self) -> str:
        return f"DISPATCHERS({', '.join(_REGISTRY)})"


#: Every registered dispatcher by name (a live, read-only mapping to :class:`DispatcherSpec`).
DISPATCHERS: Mapping[str, DispatcherSpec] = _Names()


def no_plan_reason(planner, reason: str) -> str:
    """The reason of a failed trial whose planner gave no plan (docs/MODEL.md section 8).

    A planner that simply found no plan leaves ``reason`` as it is; one whose
    "no plan" stands for an error inside the trial (an invalid plan, a crash, a
    timeout: the tolerant planners of :mod:`olisipo_pgm.planning` record it in
    ``last_error``) has the error appended, so that the outcome says why.

    >>> class P:
    ...     last_error = "planner lpg died on SIGSEGV"
    >>> no_plan_reason(P(), "the planner found no plan")
    'the planner found no plan: planner lpg died on SIGSEGV'
    """
    err = getattr(planner, "last_error", None)
    return reason if not err else f"{reason}: {err}"


def dispatcher_names() -> tuple[str, ...]:
    """The registered names, in registration order."""
    return tuple(_REGISTRY)


def describe_dispatcher(name: str) -> str:
    """The registry's one-line summary of ``name``."""
    return _spec(name).summary


def _spec(name: str) -> DispatcherSpec:
    spec = _REGISTRY.get(name)
    if spec is None:
        raise InputError(f"unknown dispatcher {name!r}: expected one of {', '.join(_REGISTRY)}")
    return spec


def make_dispatcher(name: str, problem, model, planner, max_replans: int = DEFAULT_MAX_REPLANS,
                    max_happenings: int = DEFAULT_MAX_HAPPENINGS, **options) -> Dispatcher:
    """Return a fresh dispatcher ``name`` with the given planner and budgets.

    Every dispatcher of an experiment gets the same problem, model, planner and
    budgets (docs/MODEL.md section 8); ``options`` are passed to the factories
    that name them in their ``OPTIONS`` (e.g. ``budget``, seconds per PGen call)
    and dropped for the others.

    Raises
    ------
    InputError
        If no dispatcher is registered under ``name``.
    """
    spec = _spec(name)
    accepted = spec.options()
    known = {o for n in _REGISTRY for o in _REGISTRY[n].options()}
    unknown = sorted(set(options) - known)
    if unknown:
        raise InputError(f"unknown dispatcher option {', '.join(unknown)}: expected one of {', '.join(sorted(known))}")
    kept = {k: v for k, v in options.items() if k in accepted}
    return spec.factory()(problem, model, planner, max_replans=max_replans, max_happenings=max_happenings, **kept)


# The project's own dispatchers, peers in one table.
register_dispatcher("olisipo", "olisipo_pgm.executor:OlisipoExecutor",
                    "the paper's Olisipo: PExec over PGen's best order, replanning last (docs/MODEL.md section 5)")
register_dispatcher("esterel", "olisipo_pgm.baselines:EsterelDispatcher",
                    "ROSPlan's Esterel dispatcher as the paper ran it (docs/MODEL.md section 5)")
register_dispatcher("sequential", "olisipo_pgm.baselines:SequentialDispatcher",
                    "the plan's happenings in time order, no checks, a replan on any failure")
register_dispatcher("olisipo-plus", "olisipo_pgm.plus:OlisipoPlusExecutor",
                    "Olisipo choosing its plan among goal orders and finishing executing actions before a"
                    " replan (olisipo_pgm.plus)")
register_dispatcher("optimal", "olisipo_pgm.optimal:OptimalDispatcher",
                    "the ceiling: the optimal closed-loop give-up policy of the world (docs/MODEL.md section 7)")
