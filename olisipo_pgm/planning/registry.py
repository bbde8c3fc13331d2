"""The registry of plan sources: :data:`PLANNERS`, :func:`register_planner` and :func:`make_planner`.
"""

from __future__ import annotations

import importlib
import importlib.util
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import PlannerError
from ..pddl import GroundProblem
from ..registry import Entry, Registry
from .base import DEFAULT_PLANNER_MEMORY, Planner
from . import lpg as _lpg
from .state import _quiet_up
from .up_engine import UPPlanner, _engine_limit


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
PLANNERS: Registry[PlannerSpec] = Registry("planner", "olisipo_pgm.planning.registry:PLANNERS", conflict=PlannerError,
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
    feature of the problem as written (:func:`_engine_limit`: a type hierarchy,
    for up-tamer, which then plans the problem's ground encoding,
    :mod:`~olisipo_pgm.planning.ground_encoding`) and LPG is installed, ``lpg``
    is used instead (docs/MODEL.md, section 9).  The choice depends on the
    problem's features only, never on a planner run, so it is the same on every
    machine that has both planners; the commands that plan from ``:init`` then
    ask the other planner where this one finds no plan
    (:func:`~olisipo_pgm.planning.plan_cache.fallback_first_plan`).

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
    if limit is None or _lpg.lpg_binary() is None:
        return "tamer", None
    return "lpg", f"tamer, the default planner, does not read this problem as written: {limit}"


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


def _tamer_installed() -> bool:
    return _module_installed("up_tamer")


def _aries_installed() -> bool:
    return _module_installed("up_aries")


def _lpg_installed() -> bool:
    return _lpg.lpg_binary() is not None


# The project's own plan sources, peers in one table.
register_planner("tamer", "olisipo_pgm.planning.up_engine:UPPlanner",
                 "unified-planning's Tamer engine (up-tamer, a dependency), run in a child process",
                 kwargs={"engine": "tamer"}, installed=_tamer_installed, install="pip install up-tamer")
register_planner("aries", "olisipo_pgm.planning.up_engine:UPPlanner",
                 "unified-planning's Aries engine", kwargs={"engine": "aries"},
                 installed=_aries_installed, install="pip install up-aries")
register_planner("lpg", "olisipo_pgm.planning.lpg:LPGPlanner",
                 "LPG-td 1.4, the binary up-lpg ships, run directly (seed 1)",
                 installed=_lpg_installed, install="pip install 'olisipo_pgm[lpg]'")
register_planner("file", "olisipo_pgm.planning.plan_file:PlanFilePlanner",
                 "a plan file in the POPF/OPTIC/LPG format (cannot replan)", argument="plan_file")
register_planner("command", "olisipo_pgm.planning.command:CommandPlanner",
                 "an external planner command with {domain} {problem} [{plan}] fields", argument="command")
