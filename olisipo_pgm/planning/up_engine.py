"""The adapter of unified-planning's ``OneshotPlanner`` engines (``tamer``, ``aries``), run in a forked child.
"""

from __future__ import annotations

import contextlib
import re
import warnings
import weakref

from ..errors import PlannerError
from ..pddl import GroundProblem, canonical_fact
from .base import DEFAULT_PLANNER_MEMORY, NoPlan, Planner, PlanRequest
from .plans import PlanStep, TimedPlan
from .sandbox import _first_line, _PlannerProcess
from .state import _quiet_up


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
        self._ground: dict[int, tuple[GroundProblem, bool]] = {}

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

    def __del__(self, _suppress=contextlib.suppress):
        # contextlib is bound here: at interpreter exit the module's globals may be gone already
        with _suppress(Exception):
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
        upp, names = self._engine_problem(request)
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
                name = (canonical_fact(ai.action.name, (str(p) for p in ai.actual_parameters)) if names is None
                        else names.get(ai.action.name, ai.action.name))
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


    def _engine_problem(self, request: PlanRequest):
        """The problem the engine is given, and the map of its action names (None: the problem's own).

        The problem as written where the engine supports it; else its ground encoding
        (:mod:`~olisipo_pgm.planning.ground_encoding`: no types, no parameters) where the engine
        supports that; else the problem as written, for the engine to refuse with its reason.
        Decided once per problem.
        """
        problem = request.problem
        hit = self._ground.get(id(problem))
        if hit is None or hit[0] is not problem:
            ground = False
            if _engine_limit(self.name, problem.up_problem, problem) is not None:
                from .ground_encoding import ground_up_problem

                try:
                    ground = _engine_limit(self.name, ground_up_problem(problem)[0]) is None
                except Exception:  # noqa: BLE001 - no encoding: the engine says why on the problem as written
                    ground = False
            hit = self._ground[id(problem)] = (problem, ground)
        if hit[1]:
            from .ground_encoding import ground_up_problem

            return ground_up_problem(problem, request.state)
        return request.up_problem, None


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
        from unified_planning.model import ProblemKind
        from unified_planning.model.problem_kind import FEATURES
        from unified_planning.shortcuts import get_environment

        cls = get_environment().factory.engine(engine)
        # a plan metric ((:metric minimize (total-time)), unified-planning's MAKESPAN) asks for optimal
        # plans, which Olisipo never needs: it does not block an engine (issue 19)
        metrics = set(FEATURES.get("QUALITY_METRICS", ()))
        kind = ProblemKind(set(upp.kind.features) - metrics, upp.kind.version)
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
            elif user.get(dad, dad) == "object":
                # (:types room object ...) declares a type named object: to unified-planning it is a
                # user type above the others, so a flat list reads as a hierarchy
                where = (f" (the domain declares a type named object, so {user.get(sub.name.lower(), sub.name)}"
                         " - object is one to unified-planning)")
            else:
                where = f" ({user.get(sub.name.lower(), sub.name)} - {user.get(dad, sub.father.name)})"
        return (f"the engine does not support type hierarchies{where}, a limit of {engine}, not of the"
                " domain")
    missing = sorted(set(kind.features) - set(supported.features))
    if missing:
        names = ", ".join(f.lower().replace("_", " ") for f in missing)
        return (f"the engine does not support {names} (unified-planning's features "
                f"{', '.join(missing)}), a limit of {engine}")
    return "the engine does not support every feature of this problem (unified-planning's check)"
