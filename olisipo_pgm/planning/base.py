"""The planner base: the shared work around each adapter's ``_plan`` (validation, timing, tolerance, caching).
"""

from __future__ import annotations

import abc
import math
import time
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

from ..errors import PlanError, PlannerError
from ..pddl import GroundProblem
from .plans import TimedPlan, sort_simultaneous_steps
from .state import problem_from_state
from .validation import validate_plan


#: Default wall-clock limit of one planner call in the command line, in seconds.
DEFAULT_PLANNER_TIMEOUT = 60.0

#: Default memory limit of one planner call, in MiB (``--planner-memory``): the address space the
#: planner's process may use (for a unified-planning engine, what it may add to the forked process).
DEFAULT_PLANNER_MEMORY = 2048

#: Default limit of what is read of a planner command's output (stdout and stderr together), in MiB: a
#: plan is small, and a planner printing in a loop must not fill this process's memory.
DEFAULT_PLANNER_OUTPUT_LIMIT = 64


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

    __slots__ = ("problem", "state", "attempt", "_up")

    def __init__(self, problem: GroundProblem, state: frozenset[str] | None):
        self.problem = problem
        self.state = state
        #: 0 for the first run; ``k`` for the ``k``-th rerun of a stochastic planner (:attr:`Planner.seed_retries`)
        self.attempt = 0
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
       unified-planning's second opinion is asked as :attr:`up_validate` says
       (by default on plans of at most 200 steps, and never inside a trial);
    4. reruns a stochastic adapter (:attr:`seed_retries` > 0, such as LPG) whose
       plan was invalid or whose run failed, with ``request.attempt`` counting
       the reruns (the adapter picks another seed from it), at most
       :attr:`seed_retries` times, each one counted in :attr:`retries`;
    5. times the call and records why it gave no plan (:attr:`last_failure`).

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
    retries : int
        Reruns with another seed after an invalid plan or a failed run (:attr:`seed_retries`).
    rejected : int
        Calls whose answer, after any reruns, was an invalid plan or a failed planner
        (raised, or with ``in_trial`` "no plan" with :attr:`last_error` set).
    """

    name: str = "planner"
    #: Sort steps that start at the same time by action name: for adapters whose order of
    #: simultaneous steps varies from process to process (PDDL 2.1 gives it no meaning).
    sort_simultaneous: bool = False
    #: Reruns of a stochastic adapter after an invalid plan or a failed run (0: a deterministic one).
    seed_retries: int = 0
    #: unified-planning's second opinion on a plan (:func:`validate_plan`): None asks for it on plans of
    #: at most :data:`~olisipo_pgm.planning.validation.UP_VALIDATION_MAX_STEPS` steps outside trials and
    #: never inside one (the project's own validator decides there); True always; False never.
    up_validate: bool | None = None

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
        self.retries = 0
        self.rejected = 0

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
        up_check = self.up_validate if self.up_validate is not None or not in_trial else False
        t0 = time.perf_counter()
        try:
            # a goal no plan can reach, seen on the goal alone, costs no planner call (a runaway one on
            # g and (not g)); from :init the loader has refused it already
            unreachable = problem.unreachable_goal(request.state)
            if unreachable is not None:
                self.last_failure = unreachable
                return None
            while True:
                try:
                    out = self._plan(request)
                    if out is None or isinstance(out, NoPlan):
                        self.last_failure = out.reason if out is not None else f"planner {self.name} found no plan"
                        return None
                    if self.sort_simultaneous:
                        out = sort_simultaneous_steps(out)
                    return validate_plan(out, problem, request.state, request._up, up_check=up_check)
                except (PlanError, PlannerError) as exc:
                    if request.attempt >= self.seed_retries or not _may_retry(exc):
                        raise
                    request.attempt += 1
                    self.retries += 1
        except (PlanError, PlannerError) as exc:
            self.rejected += 1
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

    def close(self) -> None:
        """End the planner's child processes, if it keeps any; the next call starts them again."""

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.name!r})"


def _may_retry(exc: Exception) -> bool:
    """Whether a rerun with another seed may do better: an invalid plan, or a run that failed."""
    return isinstance(exc, PlanError) or bool(getattr(exc, "retryable", False))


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

    def close(self) -> None:
        """End the wrapped planner's child processes (:meth:`Planner.close`)."""
        self.planner.close()

    @property
    def last_failure(self) -> str | None:
        """Why the last call gave no plan (None after a plan)."""
        return self.planner.last_failure

    @property
    def last_error(self) -> str | None:
        """The error behind the last "no plan" (None when the planner simply found none)."""
        return self.planner.last_error

    @property
    def retries(self) -> int:
        """The planner's reruns with another seed (:attr:`Planner.retries`)."""
        return self.planner.retries

    @property
    def rejected(self) -> int:
        """The planner's calls answered by an invalid plan or a failure (:attr:`Planner.rejected`)."""
        return self.planner.rejected


class CachedPlanner:
    """Cache a planner's plans by (problem identity, state): the per-worker plan cache of an experiment.

    The key needs no executing actions: a replan abandons them (docs/MODEL.md
    section 4), so a planner is asked for a plan from facts alone.  Every
    planner here is deterministic given the state: tamer and aries, a plan
    file, and LPG with its fixed seed and its fixed sequence of reruns
    (:attr:`Planner.seed_retries`).  A cached answer is therefore the answer
    the planner would give again, and trials run the same with and without
    the cache (tests/test_replans.py runs them both ways).  A command the
    user names is assumed deterministic too.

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

    def close(self) -> None:
        """End the wrapped planner's child processes; the cached plans are kept."""
        close = getattr(self.planner, "close", None)
        if callable(close):
            close()

    @property
    def retries(self) -> int:
        """The wrapped planner's reruns with another seed (0 for one that does not count them)."""
        return getattr(self.planner, "retries", 0)

    @property
    def rejected(self) -> int:
        """The wrapped planner's calls answered by an invalid plan or a failure (cache hits not counted)."""
        return getattr(self.planner, "rejected", 0)
