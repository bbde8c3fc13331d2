"""Time-triggered plans as values: steps, their happenings in time order, and simultaneous steps sorted.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

from ..errors import PlanError
from ..pddl import GroundProblem, Happening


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
