"""The dispatcher protocol and the registry of dispatchers.

Every dispatcher of the project (the paper's Olisipo and Esterel, the plain
sequential one, and anything added later) is a step-wise object: a runtime
(the simulator of :mod:`olisipo_pgm.world`, a ROS node, a test) shows it an
:class:`Observation` after each happening and gets back a :class:`Decision`.
It holds no world.  The experiment, the CLI, the report and the documentation
find dispatchers by name in one registry, :data:`DISPATCHERS` (a
:class:`olisipo_pgm.registry.Registry`); adding one is a call to
:func:`register_dispatcher` in the module that defines it, with the role and
colour the report gives it; its options are its factory's keyword parameters
(docs/MODEL.md section 8 says what a new dispatcher may choose and what it may
not change).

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

import functools
import inspect
import math
import typing
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any, Protocol, runtime_checkable

from .errors import InputError
from .registry import Entry, Registry

__all__ = ["Observation", "Decision", "Dispatcher", "DispatcherSpec", "DispatcherOption", "DISPATCHERS",
           "DEFAULT_MAX_REPLANS", "DEFAULT_MAX_HAPPENINGS", "DEFAULT_PGEN_NODES", "ROLES", "DEFAULT_COLOUR",
           "register_dispatcher", "make_dispatcher", "describe_dispatcher", "dispatcher_names", "dispatcher_role",
           "dispatcher_colour", "parse_dispatcher_option", "options_for", "check_options", "no_plan_reason",
           "ORACLE", "oracle_label", "oracle_base", "trial_options"]

#: Replans a trial may make (docs/MODEL.md section 5); needing one more is a failure.
DEFAULT_MAX_REPLANS = 10
#: Happenings a trial may dispatch, failed attempts included (docs/MODEL.md section 5).
DEFAULT_MAX_HAPPENINGS = 200
#: The budget in nodes of every PGen call a searching dispatcher makes unless told otherwise
#: (``max_nodes``; docs/MODEL.md section 9.4): deterministic, so that results do not depend on the
#: machine's speed.  The paper's searches expand at most a few hundred nodes, far below it.
DEFAULT_PGEN_NODES = 10_000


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


#: The roles a dispatcher plays in the report (:mod:`olisipo_pgm.report`), in its column order:
#: a ``baseline`` (Esterel), the ``paper``'s Olisipo, a ``refined`` Olisipo (olisipo-plus), the
#: ``ceiling``'s policy.  The paper's and the refined ones get improvement columns against every
#: baseline; the ceiling gets none.
ROLES = ("baseline", "paper", "refined", "ceiling")

#: The grey of a dispatcher registered without a colour (matplotlib's grey level "0.5").
DEFAULT_COLOUR = "0.5"

#: The budgets every factory takes (docs/MODEL.md section 8); they are not options.
_BUDGETS = ("max_replans", "max_happenings")


@dataclass(frozen=True, slots=True)
class DispatcherOption:
    """One option of a dispatcher's factory, read from its signature.

    Attributes
    ----------
    name : str
    kind : type
        ``bool``, ``int``, ``float`` or ``str`` (from the annotation, else the default's type).
    default : object
    optional : bool
        Whether ``None`` is a value (``float | None``; written ``none`` on the command line).
    """

    name: str
    kind: type
    default: Any
    optional: bool

    def parse(self, text: str, where: str = "--dispatcher-option") -> Any:
        """Return the value that ``text`` (from the command line) stands for.

        Raises
        ------
        InputError
            If ``text`` is not a value of this option (a number that is not
            finite, ``none`` for an option that needs a value, ...).

        >>> DispatcherOption("rollouts", int, 512, False).parse("64")
        64
        >>> DispatcherOption("budget", float, None, True).parse("none") is None
        True
        """
        t = text.strip()
        if self.optional and t.lower() == "none":
            return None
        expected = {bool: "true or false", int: "an integer", float: "a finite number"}.get(self.kind, "a value")
        if self.optional:
            expected += " or none"
        try:
            if self.kind is bool:
                value: Any = {"true": True, "yes": True, "1": True, "false": False, "no": False, "0": False}[t.lower()]
            elif self.kind is int:
                value = int(t)
            elif self.kind is float:
                value = float(t)
                if not math.isfinite(value):
                    raise ValueError(t)
            else:
                value = self.kind(t)
        except (KeyError, ValueError, TypeError):
            raise InputError(f"{where} {self.name}={text}: expected {expected}, found {text!r}") from None
        return value


def _kind_of(annotation: Any, default: Any) -> tuple[type, bool]:
    """The value type of an option and whether None is allowed, from its annotation and default."""
    args = typing.get_args(annotation) if annotation is not inspect.Parameter.empty else ()
    if args and type(None) in args:
        rest = [a for a in args if a is not type(None)]
        return (rest[0] if len(rest) == 1 and isinstance(rest[0], type) else str), True
    if isinstance(annotation, type) and annotation is not inspect.Parameter.empty:
        return annotation, default is None
    if default is None:
        return str, True
    return type(default), False


@functools.lru_cache(maxsize=None)
def _options_of(factory: Callable[..., Any]) -> Mapping[str, DispatcherOption]:
    """The options of a factory: its parameters after (problem, model, planner), the budgets excepted."""
    try:
        hints = typing.get_type_hints(factory)
    except Exception:   # noqa: BLE001 - an annotation that does not evaluate: fall back on defaults
        hints = {}
    params = list(inspect.signature(factory).parameters.values())
    positional = [p for p in params if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
    skip = {p.name for p in positional[:3]} | set(_BUDGETS)
    out = {}
    for p in params:
        if p.name in skip or p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD):
            continue
        default = None if p.default is inspect.Parameter.empty else p.default
        kind, optional = _kind_of(hints.get(p.name, p.annotation), default)
        out[p.name] = DispatcherOption(p.name, kind, default, optional)
    return MappingProxyType(out)


@dataclass(frozen=True, slots=True)
class DispatcherSpec(Entry):
    """A dispatcher's registry entry: where its factory lives, its role and colour in the report.

    The target (``module:attribute``) is imported on first use, so that the
    registry can list every dispatcher without importing search engines or
    solvers a run does not need.  It is a dispatcher class with a classmethod
    ``create(problem, model, planner, *, max_replans, max_happenings, **options)``
    (or any callable of that signature) returning a fresh :class:`Dispatcher`;
    the options are the factory's own keyword parameters (:meth:`options`),
    read from its signature.

    Attributes
    ----------
    role : str
        One of :data:`ROLES`: where the report puts the dispatcher and what it
        compares it with.
    colour : str
        Its colour in the figures (any matplotlib colour).
    """

    role: str = "baseline"
    colour: str = DEFAULT_COLOUR

    def factory(self) -> Callable[..., Dispatcher]:
        """The callable that makes a fresh dispatcher (the target's ``create``, or the target)."""
        obj = self.resolve()
        return getattr(obj, "create", obj)

    def options(self) -> Mapping[str, DispatcherOption]:
        """The keyword options the factory takes beyond the budgets, by name (from its signature)."""
        return _options_of(self.factory())


#: Every registered dispatcher by name (a live, read-only mapping to :class:`DispatcherSpec`).
DISPATCHERS: Registry[DispatcherSpec] = Registry("dispatcher", "olisipo_pgm.dispatch:DISPATCHERS")


def register_dispatcher(name: str, target: str, summary: str, *, role: str = "baseline",
                        colour: str = DEFAULT_COLOUR) -> DispatcherSpec:
    """Register a dispatcher factory under ``name`` (``target`` is ``"package.module:callable"``).

    One line, in the module that defines the dispatcher or in any module the
    run imports, makes the dispatcher work everywhere the built-in ones do:
    ``run_experiment`` (with any number of workers, or Dask: the entry travels
    with the tasks), ``--dispatchers``, ``simulate --dispatcher``, its options
    on the command line and its place in the report.

    Parameters
    ----------
    name : str
    target : str
        ``"package.module:Class"`` (a class with ``create``) or a factory function;
        not in ``__main__``, which workers cannot import.
    summary : str
        One line for help texts.
    role : str
        One of :data:`ROLES` (default ``"baseline"``).
    colour : str
        Its colour in the figures (default grey).

    Raises
    ------
    ValueError
        If ``name`` is taken by another target, the target is malformed or
        in ``__main__``, or the role is unknown.
    """
    if role not in ROLES:
        raise ValueError(f"dispatcher {name!r}: unknown role {role!r}: expected one of {', '.join(ROLES)}")
    return DISPATCHERS.register(DispatcherSpec(name, target, summary, role, colour))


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


#: The suffix of an oracle run's label (docs/MODEL.md section 10): ``olisipo@oracle`` is olisipo believing
#: the world's own model, run beside olisipo believing ``--model`` when the world follows ``--world-model``.
ORACLE = "@oracle"


def oracle_label(name: str) -> str:
    """The label of ``name``'s oracle run.

    >>> oracle_label("olisipo")
    'olisipo@oracle'
    """
    return name + ORACLE


def oracle_base(label: str) -> str | None:
    """The dispatcher of an oracle run's label, None for any other label.

    >>> oracle_base("olisipo@oracle"), oracle_base("olisipo")
    ('olisipo', None)
    """
    return label[:-len(ORACLE)] if label.endswith(ORACLE) and len(label) > len(ORACLE) else None


def dispatcher_names() -> tuple[str, ...]:
    """The registered names, in registration order."""
    return tuple(DISPATCHERS)


def describe_dispatcher(name: str) -> str:
    """The registry's one-line summary of ``name``."""
    return DISPATCHERS.lookup(name).summary


def dispatcher_role(name: str) -> str:
    """The role of ``name`` in the report; a name the registry does not know is a baseline.

    (A results folder may hold trials of a plug-in this process has not imported.)

    An oracle run's label (``olisipo@oracle``) has its dispatcher's role.

    >>> dispatcher_role("olisipo-plus"), dispatcher_role("not-registered"), dispatcher_role("olisipo@oracle")
    ('refined', 'baseline', 'paper')
    """
    spec = DISPATCHERS.get(oracle_base(name) or name)
    return "baseline" if spec is None else spec.role


def dispatcher_colour(name: str) -> str:
    """The colour of ``name`` in the figures (grey for a name the registry does not know; an oracle's is its own)."""
    spec = DISPATCHERS.get(oracle_base(name) or name)
    return DEFAULT_COLOUR if spec is None else spec.colour


def _known_options() -> dict[str, DispatcherOption]:
    known: dict[str, DispatcherOption] = {}
    for n in DISPATCHERS:
        for o, opt in DISPATCHERS[n].options().items():
            known.setdefault(o, opt)
    return known


def make_dispatcher(name: str, problem, model, planner, max_replans: int = DEFAULT_MAX_REPLANS,
                    max_happenings: int = DEFAULT_MAX_HAPPENINGS, **options) -> Dispatcher:
    """Return a fresh dispatcher ``name`` with the given planner and budgets.

    Every dispatcher of an experiment gets the same problem, model, planner and
    budgets (docs/MODEL.md section 8); ``options`` are passed to the factories
    that take them (e.g. ``budget``, seconds per PGen call) and dropped for the
    others.

    Raises
    ------
    InputError
        If no dispatcher is registered under ``name``, or an option is taken
        by no registered dispatcher.
    """
    spec = DISPATCHERS.lookup(name)
    accepted = spec.options()
    unknown = sorted(o for o in options if o not in accepted)
    if unknown:
        known = _known_options()
        unknown = [o for o in unknown if o not in known]
        if unknown:
            raise InputError(f"unknown dispatcher option {', '.join(unknown)}: expected one of"
                             f" {', '.join(sorted(known))}")
    kept = {k: v for k, v in options.items() if k in accepted}
    return spec.factory()(problem, model, planner, max_replans=max_replans, max_happenings=max_happenings, **kept)


def trial_options(name: str, options: Mapping[str, Any], seed: int, stream: str, trial: int) -> dict[str, Any]:
    """The options of dispatcher ``name`` for trial ``trial``: a ``seed`` of its own for a randomised dispatcher.

    A dispatcher whose factory takes a ``seed`` (olisipo-learn's Thompson
    draws) gets, in every trial, a seed drawn from a stream of its own:
    derived from the master ``seed`` (or the user's ``seed`` option, which
    then seeds every trial's stream instead), the problem's ``stream`` name and
    the trial, and independent of the world's stream (:func:`~olisipo_pgm.experiment.trial_seed`).
    Without it every trial of a run drew the same numbers.  Other dispatchers'
    options are returned unchanged.

    >>> trial_options("olisipo", {"budget": 1.0}, 0, "sf3/p1", 4)
    {'budget': 1.0}
    >>> a = trial_options("olisipo-learn", {"thompson": True}, 0, "sf3/p1", 4)
    >>> b = trial_options("olisipo-learn", {"thompson": True}, 0, "sf3/p1", 5)
    >>> a == trial_options("olisipo-learn", {"thompson": True}, 0, "sf3/p1", 4), a["seed"] == b["seed"]
    (True, False)
    """
    if "seed" not in DISPATCHERS.lookup(name).options():
        return dict(options)
    import zlib

    import numpy as np

    base = int(options.get("seed", seed))
    ss = np.random.SeedSequence(base, spawn_key=(zlib.crc32(stream.encode()), int(trial), _DISPATCHER_STREAM))
    return {**options, "seed": int(ss.generate_state(1)[0])}


#: The last spawn key of a dispatcher's own stream (a trial's world stream has two keys, a chain's three).
_DISPATCHER_STREAM = 0x0D15

def parse_dispatcher_option(text: str) -> tuple[str, Any]:
    """Read ``[DISPATCHER.]OPTION=VALUE`` (``--dispatcher-option``) into a key and a typed value.

    The value's type is the option's own (from the factory's signature); the
    key keeps the dispatcher's name when one is given, as
    :func:`options_for` reads it.

    Raises
    ------
    InputError
        On a malformed text, an unknown dispatcher or option, or a bad value.

    >>> parse_dispatcher_option("olisipo-plus.rollouts=64")
    ('olisipo-plus.rollouts', 64)
    >>> parse_dispatcher_option("budget=0.5")
    ('budget', 0.5)
    """
    key, eq, value = text.partition("=")
    key = key.strip()
    dispatcher, _, option = key.rpartition(".")
    if not eq or not option.isidentifier():
        raise InputError(f"--dispatcher-option: expected [DISPATCHER.]OPTION=VALUE, found {text!r}")
    if dispatcher:
        spec = DISPATCHERS.get(dispatcher)
        if spec is None:
            raise InputError(f"--dispatcher-option {text}: unknown dispatcher {dispatcher!r}: expected one of"
                             f" {', '.join(DISPATCHERS)}")
        opts = spec.options()
        if option not in opts:
            raise InputError(f"--dispatcher-option {text}: {dispatcher} takes no option {option!r}: expected"
                             f" one of {', '.join(opts) or 'none (it takes no options)'}")
        return key, opts[option].parse(value)
    known = _known_options()
    if option not in known:
        raise InputError(f"--dispatcher-option {text}: no dispatcher takes an option {option!r}: expected one"
                         f" of {', '.join(sorted(known))}")
    return key, known[option].parse(value)


def options_for(name: str, options: Mapping[str, Any]) -> dict[str, Any]:
    """The options of dispatcher ``name`` among ``options``: plain keys it takes, then its own ``name.key``.

    A key ``"olisipo-plus.rollouts"`` is for olisipo-plus alone (and wins over a
    plain ``"rollouts"``); a plain key goes to every dispatcher that takes it.

    >>> options_for("olisipo", {"budget": 1.0, "olisipo-plus.rollouts": 64})
    {'budget': 1.0}
    >>> options_for("olisipo-plus", {"budget": 1.0, "olisipo-plus.rollouts": 64})
    {'budget': 1.0, 'rollouts': 64}
    """
    accepted = DISPATCHERS.lookup(name).options()
    out = {k: v for k, v in options.items() if "." not in k and k in accepted}
    prefix = name + "."
    out.update({k[len(prefix):]: v for k, v in options.items() if k.startswith(prefix)})
    return out


def check_options(dispatchers: Sequence[str], options: Mapping[str, Any]) -> None:
    """Refuse, in one line, options that no dispatcher of a run would take.

    A plain key goes to the dispatchers that take it and is dropped for the
    others (``budget`` with Esterel), as :func:`make_dispatcher` does.

    Raises
    ------
    InputError
        A plain key that no registered dispatcher takes, or a ``name.key`` whose
        dispatcher is not in the run or does not take ``key``.
    """
    for key in options:
        d, _, option = key.rpartition(".")
        if d:
            if d not in dispatchers:
                raise InputError(f"dispatcher option {key}: {d} is not among the run's dispatchers"
                                 f" ({', '.join(dispatchers)})")
            opts = DISPATCHERS.lookup(d).options()
            if option not in opts:
                raise InputError(f"dispatcher option {key}: {d} takes no option {option!r}: expected one of"
                                 f" {', '.join(opts) or 'none (it takes no options)'}")
        elif option not in _known_options():
            raise InputError(f"unknown dispatcher option {key}: expected one of {', '.join(sorted(_known_options()))}")


# The project's own dispatchers, peers in one table (colours: the figures' Dark2 palette).
register_dispatcher("olisipo", "olisipo_pgm.executor:OlisipoExecutor",
                    "the paper's Olisipo: PExec over PGen's best order, replanning last (docs/MODEL.md section 5)",
                    role="paper", colour="#1b9e77")
register_dispatcher("esterel", "olisipo_pgm.baselines:EsterelDispatcher",
                    "ROSPlan's Esterel dispatcher as the paper ran it (docs/MODEL.md section 5)",
                    role="baseline", colour="#d95f02")
register_dispatcher("sequential", "olisipo_pgm.baselines:SequentialDispatcher",
                    "the plan's happenings in time order, no checks, a replan on any failure",
                    role="baseline", colour="#7570b3")
register_dispatcher("olisipo-plus", "olisipo_pgm.plus:OlisipoPlusExecutor",
                    "Olisipo choosing its plan among goal orders and finishing executing actions before a"
                    " replan (olisipo_pgm.plus)", role="refined")
register_dispatcher("optimal", "olisipo_pgm.optimal:OptimalDispatcher",
                    "the ceiling: the optimal closed-loop give-up policy of the world (docs/MODEL.md section 7)",
                    role="ceiling")
register_dispatcher("olisipo-once", "olisipo_pgm.once:OlisipoOnceExecutor",
                    "an ablation of Olisipo: PGen only when a plan is made, a replan when Γ no longer fits"
                    " (olisipo_pgm.once)", role="refined", colour="#66a61e")
register_dispatcher("olisipo-learn", "olisipo_pgm.learn:LearningExecutor",
                    "Olisipo whose model is a Beta posterior updated from every observation (olisipo_pgm.learn)",
                    role="refined", colour="#e6ab02")
