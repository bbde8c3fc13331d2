"""The first-plan disk cache: a deterministic planner's plan from ``:init``, kept by the problem files' contents.

A command's first plan (``plan``, ``evaluate``, ``search``, ``graph``,
``simulate``, ``check --planner``) costs unified-planning's import (1.5 to 2.5
s, most of it ConfigSpace importing scipy.stats) and the planner's run, on
every call, although a deterministic planner gives the same plan every time
(issue 19's start-up target, 2 s to the first output).  This module keeps
that plan, as JSON, under a key made of:

* the domain and problem files' bytes;
* the planner: its name and every option that can change its answer
  (timeout, memory limit; LPG's seed and the binary's path, size and time);
* the versions of olisipo_pgm, unified-planning, the planner's package and Python.

Only deterministic planners are cached: ``tamer`` (its simultaneous steps
sorted by :class:`~olisipo_pgm.planning.base.Planner`) and ``lpg`` (a fixed
seed).  Only plans from ``:init`` that were found are kept: a failure is
planned again, so a planner given more time may still succeed.  A plan read
back is validated again by the project's own validator
(:func:`~olisipo_pgm.planning.validation.validate_plan` without
unified-planning's opinion, which the plan had when it was kept); an entry
that cannot be read or no longer validates is a miss and is removed, never
an error.

The folder is ``plans/`` under the ground-problem cache's
(:func:`olisipo_pgm.pddl.cache.cache_dir`): ``$OLISIPO_CACHE_DIR/plans``, by
default ``~/.cache/olisipo_pgm/ground/plans``; ``OLISIPO_CACHE_DIR=off``
turns both off.  It holds at most :data:`MAX_ENTRIES` entries, the least
recently used dropped first.  The default planner's choice for files
(:func:`cached_default_planner`) is kept there too: it needs
unified-planning's parse of the problem.
"""

from __future__ import annotations

import hashlib
import json
import os
import stat
import sys
from pathlib import Path

from ..errors import PlanError
from ..pddl.cache import cache_dir, write_entry
from .plans import PlanStep, TimedPlan

__all__ = ["MAX_ENTRIES", "plan_cache_dir", "plan_cache_key", "first_plan", "cached_default_planner",
           "remember_default_planner", "fallback_first_plan"]

#: Plans kept at most; the least recently used go first.
MAX_ENTRIES = 256
#: The entries' format (a new one is a new key).
_FORMAT = 1
#: The planners whose plan from ``:init`` is kept, with the package whose version is in the key.
_CACHED = {"tamer": "up_tamer", "lpg": "up_lpg"}


def plan_cache_dir() -> Path | None:
    """The plan cache's folder, or None when the cache is off."""
    folder = cache_dir()
    return None if folder is None else folder / "plans"


def _version(package: str) -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version(package)
    except PackageNotFoundError:
        return "?"


def _planner_identity(planner) -> list[str] | None:
    """What of ``planner`` the key holds, or None for a planner whose plans are not kept."""
    from .lpg import LPGPlanner, lpg_binary
    from .up_engine import UPPlanner

    if type(planner) is UPPlanner and planner.name == "tamer":
        extra: list[str] = []
    elif type(planner) is LPGPlanner:
        binary = lpg_binary()
        if binary is None:
            return None
        st = os.stat(binary)
        extra = [f"seed={planner.seed}", binary, str(st.st_size), str(st.st_mtime_ns)]
    else:
        return None
    from .. import __version__

    return [f"format={_FORMAT}", __version__, sys.version, planner.name, _version(_CACHED[planner.name]),
            _version("unified_planning"), f"timeout={planner.timeout!r}", f"memory={planner.memory_mib!r}",
            *extra]


def _regular_bytes(path: str) -> bytes:
    """The bytes of a regular file (a FIFO or a device would hang or never end: refused by OSError)."""
    with open(path, "rb", opener=lambda p, flags: os.open(p, flags | os.O_NONBLOCK)) as fh:
        if not stat.S_ISREG(os.fstat(fh.fileno()).st_mode):
            raise OSError(f"not a regular file: {path}")
        return fh.read()


def _key(identity: list[str], problem) -> str | None:
    """The hash of ``identity`` and ``problem``'s two files (None: a file that cannot be read)."""
    try:
        parts = [_regular_bytes(problem.domain_path), _regular_bytes(problem.problem_path)]
    except OSError:
        return None
    h = hashlib.sha256()
    for part in [p.encode() for p in identity] + parts:
        h.update(len(part).to_bytes(8, "little"))
        h.update(part)
    return h.hexdigest()


def plan_cache_key(planner, problem) -> str | None:
    """The key of ``planner``'s plan of ``problem`` from ``:init``, or None when it is not kept."""
    identity = _planner_identity(planner)
    return None if identity is None else _key(identity, problem)


def _default_entry(problem) -> Path | None:
    """Where the default planner's choice for ``problem`` is kept (None: the cache is off or a file unreadable)."""
    from .lpg import lpg_binary

    folder = plan_cache_dir()
    if folder is None:
        return None
    from .. import __version__

    key = _key([f"default-planner format={_FORMAT}", __version__, sys.version, _version("unified_planning"),
                _version("up_tamer"), _version("up_lpg"), str(lpg_binary())], problem)
    return None if key is None else folder / f"default-{key}.json"


def cached_default_planner(problem) -> tuple[str, str | None]:
    """:func:`~olisipo_pgm.planning.default_planner`, its answer kept with the plans.

    The choice reads unified-planning's kind check of the problem, which costs
    unified-planning's import and parse (5 s and more on peg solitaire p01)
    even when the plan itself is kept.  It depends on the files, the versions
    and whether LPG is installed only, so it is kept under those; an entry
    that cannot be read is a miss.  Where the chosen planner found no plan
    from ``:init`` and another one did (:func:`remember_default_planner`),
    that one is kept instead.
    """
    from .registry import default_planner

    path = _default_entry(problem)
    if path is not None:
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
            name, because = data["planner"], data["because"]
            from .registry import installed_planners

            # a planner kept after a fallback and uninstalled since is chosen again from the features
            if isinstance(name, str) and (because is None or isinstance(because, str)) \
                    and name in installed_planners():
                return name, because
        except FileNotFoundError:
            pass
        except (OSError, ValueError, KeyError, TypeError):
            path.unlink(missing_ok=True)
    name, because = default_planner(problem)
    remember_default_planner(problem, name, because)
    return name, because


def remember_default_planner(problem, name: str, because: str | None) -> None:
    """Keep ``name`` as the default planner of ``problem`` (after a fallback, :func:`fallback_first_plan`)."""
    path = _default_entry(problem)
    if path is not None:
        _write_text(path.parent, path.name, json.dumps({"planner": name, "because": because}))


def fallback_first_plan(planner, problem, make, first_plan_or_none, asking=None):
    """Where the default planner found no plan from ``:init``, the first other installed planner that does.

    Parameters
    ----------
    planner : Planner
        The default planner, which found no plan (``planner.last_failure`` says why).
    make : callable
        ``make(name)`` -> a planner of that name with the command's limits.
    first_plan_or_none : callable
        ``first_plan_or_none(planner, problem)`` -> its plan from ``:init`` or None.
    asking : callable, optional
        ``asking(name, why)`` before each other planner is asked (a command says so: the wait is
        that planner's time limit).

    Returns
    -------
    (TimedPlan or None, Planner, str or None)
        The plan, the planner that made it, and the one-line reason for it; ``(None,
        planner, None)`` when no other planner plans it either (``planner.last_failure`` then
        gives every planner's reason, the default's first).  A planner that plans it is kept
        as the problem's default (:func:`remember_default_planner`), so the next command asks it
        first.  The other planners run under the same time and memory limits as the first.
    """
    from .registry import installed_planners

    why = getattr(planner, "last_failure", None) or "no plan"
    tried = []
    for name in installed_planners():
        if name == planner.name:
            continue
        if asking is not None:
            asking(name, "; ".join([why, *tried]))
        other = make(name)
        plan = first_plan_or_none(other, problem)
        if plan is not None:
            because = f"{planner.name}, the default planner, found no plan from :init ({why}); {name} did"
            remember_default_planner(problem, name, because)
            return plan, other, because
        tried.append(f"then {getattr(other, 'last_failure', None) or f'{name} found no plan'}")
        close = getattr(other, "close", None)
        if callable(close):
            close()
    if tried:    # every planner's reason, the default's first
        planner.last_failure = "; ".join([why, *tried])
    return None, planner, None


def _read(path: Path) -> TimedPlan | None:
    """The plan kept in ``path``, or None (missing, or unreadable: then removed)."""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        return None
    except (OSError, ValueError):
        path.unlink(missing_ok=True)
        return None
    try:
        if data["format"] != _FORMAT:
            raise ValueError
        steps = []
        for time, action, duration, line in data["steps"]:
            if not (isinstance(time, (int, float)) and isinstance(action, str)
                    and (duration is None or isinstance(duration, (int, float)))
                    and (line is None or isinstance(line, int))):
                raise ValueError
            steps.append(PlanStep(float(time), action, None if duration is None else float(duration), line))
        source = data["source"]
        if not isinstance(source, str):
            raise ValueError
    except (KeyError, TypeError, ValueError):
        path.unlink(missing_ok=True)
        return None
    try:
        os.utime(path)   # recently used
    except OSError:
        pass
    return TimedPlan(tuple(steps), source)


def _write(folder: Path, key: str, plan: TimedPlan) -> bool:
    """Keep ``plan`` under ``key`` (atomically); return whether it was kept. Never raises on I/O."""
    text = json.dumps({"format": _FORMAT, "source": plan.source,
                       "steps": [[s.time, s.action, s.duration, s.line] for s in plan.steps]})
    return _write_text(folder, f"{key}.json", text)


def _write_text(folder: Path, name: str, text: str) -> bool:
    """Write ``folder/name`` atomically, dropping the least recently used entries; never raises on I/O."""
    return write_entry(folder, name, text.encode("utf-8"), MAX_ENTRIES)


def first_plan(planner, problem, state: frozenset[str] | None = None) -> TimedPlan | None:
    """Return ``planner.plan(problem, state)``, from the disk cache where it holds the plan.

    Parameters
    ----------
    planner : Planner
        A planner from :func:`~olisipo_pgm.planning.make_planner`; only
        ``tamer`` and ``lpg`` plans from ``:init`` are cached, any other call
        is passed on.
    problem : GroundProblem
    state : frozenset of str, optional
        A state to plan from: never cached (passed on).

    Returns
    -------
    TimedPlan or None
        The validated plan, or None (the planner's ``last_failure`` says why).
        A plan from the cache sets ``last_failure`` to None and counts no call.

    Raises
    ------
    PlanError, PlannerError
        As :meth:`Planner.plan` (a cached plan that no longer validates is
        planned again instead).
    """
    folder = plan_cache_dir()
    key = None if folder is None or state is not None else plan_cache_key(planner, problem)
    if key is None:
        return planner.plan(problem, state)
    from .validation import validate_plan

    path = folder / f"{key}.json"
    kept = _read(path)
    if kept is not None:
        try:
            # the project's own validator: unified-planning's opinion was had when the plan was kept
            plan = validate_plan(kept, problem, None, up_check=False)
        except (PlanError, KeyError, ValueError):   # an unknown action, a bad duration: a stale entry
            path.unlink(missing_ok=True)
        else:
            planner.last_failure = planner.last_error = None
            return plan
    plan = planner.plan(problem, state)
    if plan is not None:
        _write(folder, key, plan)
    return plan
