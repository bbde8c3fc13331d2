"""Baseline dispatchers: ROSPlan's Esterel dispatcher and a plain sequential one.

Both implement the step-wise :class:`~olisipo_pgm.dispatch.Dispatcher`
protocol (``next(observation) -> Decision``, the
counters ``happenings`` and ``replans``, the budgets ``max_replans`` and
``max_happenings``), so the experiment runs every dispatcher through the same
loop, with the same planner and the same world.

* :class:`EsterelDispatcher` (docs/MODEL.md §5, as the paper ran it): dispatches the
  plan graph Π, causal edges included, in time order as its edges allow; before
  each happening checks its conditions in the observed state and replans if one
  is false; retries a failed start at once; replans after a failed end; replans
  when every happening was dispatched and the goal does not hold.
* :class:`SequentialDispatcher`: dispatches the plan's happenings in time order
  without looking at the state, and replans on any failure (and when the plan is
  done but the goal does not hold).

A replan abandons the executing actions: the decision that follows a replan
carries ``abandon=True`` when anything is executing, and the runtime must then
call :meth:`World.abandon() <olisipo_pgm.world.World.abandon>` before dispatching.
"""

from __future__ import annotations

from dataclasses import dataclass

from .dispatch import DEFAULT_MAX_HAPPENINGS, DEFAULT_MAX_REPLANS, Decision, Observation, no_plan_reason
from .partial_order import PlanGraph, build_plan_graph
from .pddl import GroundProblem, Happening, HappeningKind

__all__ = ["EsterelDispatcher", "SequentialDispatcher", "DEFAULT_MAX_REPLANS", "DEFAULT_MAX_HAPPENINGS"]


@dataclass(frozen=True, slots=True)
class _Schedule:
    """A plan prepared for dispatch: happenings in time order and, per node, its predecessors in Π."""

    happenings: tuple[Happening, ...]
    predecessors: tuple[frozenset[int], ...]   # indices into ``happenings``


class _PlanningDispatcher:
    """Shared plan / replan / budget bookkeeping of the baselines."""

    name = "baseline"

    @classmethod
    def create(cls, problem: GroundProblem, model, planner, *, max_replans: int = DEFAULT_MAX_REPLANS,
               max_happenings: int = DEFAULT_MAX_HAPPENINGS):
        """The registry's factory (:mod:`olisipo_pgm.dispatch`); the baselines do not use the model."""
        return cls(problem, planner, max_replans=max_replans, max_happenings=max_happenings)

    def __init__(self, problem: GroundProblem, planner, max_replans: int = DEFAULT_MAX_REPLANS,
                 max_happenings: int = DEFAULT_MAX_HAPPENINGS):
        self.problem = problem
        self.planner = planner
        self.max_replans = max_replans
        self.max_happenings = max_happenings
        self.happenings = 0
        self.replans = 0
        self.plans = 0              # planner calls, the first plan included
        self._schedule: _Schedule | None = None
        self._done: list[bool] = []
        self._pending: int | None = None     # index of the happening last dispatched
        self._abandon = False
        self._cache: dict[object, _Schedule] = {}

    # -- plans --------------------------------------------------------------------------------

    def _prepare(self, plan) -> _Schedule:
        raise NotImplementedError

    def _plan(self, obs: Observation) -> Decision | None:
        """Call the planner from the observed state; return a failure decision if that is not possible."""
        if self.plans > 0:
            if self.replans >= self.max_replans:
                return Decision("failure", reason=f"more than {self.max_replans} replans needed")
            self.replans += 1
        self.plans += 1
        plan = self.planner.plan(self.problem, obs.state)
        if plan is None:
            return Decision("failure", reason=no_plan_reason(self.planner, "the planner found no plan from the"
                                                                            " observed state"))
        key = plan.steps
        sched = self._cache.get(key)
        if sched is None:
            sched = self._cache[key] = self._prepare(plan)
        self._schedule = sched
        self._done = [False] * len(sched.happenings)
        self._pending = None
        # Executing actions are not part of the new plan: they are abandoned.
        self._abandon = bool(obs.executing)
        return None

    def _dispatch(self, index: int) -> Decision:
        if self.happenings >= self.max_happenings:
            return Decision("failure", reason=f"more than {self.max_happenings} happenings needed")
        self.happenings += 1
        self._pending = index
        abandon, self._abandon = self._abandon, False
        return Decision("dispatch", self._schedule.happenings[index], abandon=abandon)

    def _finished(self, obs: Observation) -> bool:
        # Executing actions about to be abandoned (after a replan) no longer count.
        return self.problem.goal_holds(obs.state) and (not obs.executing or self._abandon)

    def _success(self) -> Decision:
        abandon, self._abandon = self._abandon, False
        return Decision("success", abandon=abandon)


class EsterelDispatcher(_PlanningDispatcher):
    """ROSPlan's Esterel plan dispatcher, as the paper ran it (docs/MODEL.md §5).

    Parameters
    ----------
    problem : GroundProblem
    planner : Planner
        Called from the observed state for the first plan and every replan.
    max_replans, max_happenings : int
        Budgets (docs/MODEL.md §5): the trial fails when one would be exceeded.
    """

    name = "esterel"

    def _prepare(self, plan) -> _Schedule:
        graph: PlanGraph = build_plan_graph(self.problem, plan)
        nodes = graph.nodes()
        pos = {n: i for i, n in enumerate(nodes)}
        g = graph.graph
        preds = tuple(frozenset(pos[u] for u in g.predecessors(n) if u in pos) for n in nodes)
        return _Schedule(tuple(graph.happening(n) for n in nodes), preds)

    def _ready(self) -> int | None:
        """The first undispatched happening (in time order) whose predecessors in Π are all dispatched."""
        done = self._done
        for i, d in enumerate(done):
            if not d and all(done[j] for j in self._schedule.predecessors[i]):
                return i
        return None

    def next(self, observation: Observation) -> Decision:
        """Return the next decision given what the world shows after the last dispatch."""
        obs = observation
        if self._schedule is None:
            fail = self._plan(obs)
            if fail is not None:
                return fail
        elif self._pending is not None:
            i, self._pending = self._pending, None
            h = self._schedule.happenings[i]
            if obs.succeeded:
                self._done[i] = True
            elif h.kind is HappeningKind.END:
                fail = self._plan(obs)          # a failed end triggers a replan
                if fail is not None:
                    return fail
            else:
                return self._checked(obs, i)    # a failed start is retried at once
        while True:
            i = self._ready()
            if i is None:
                if self._finished(obs):
                    return self._success()
                fail = self._plan(obs)          # everything dispatched, goal false: replan
                if fail is not None:
                    return fail
                continue
            return self._checked(obs, i)

    def _checked(self, obs: Observation, i: int) -> Decision:
        """Dispatch happening ``i`` if its conditions hold in the observed state, else replan."""
        while True:
            h = self._schedule.happenings[i]
            if all(lit.holds(obs.state) for lit in self.problem.conditions(h)):
                return self._dispatch(i)
            fail = self._plan(obs)
            if fail is not None:
                return fail
            i = self._ready()
            if i is None:
                if self._finished(obs):
                    return self._success()
                # An empty plan whose goal does not hold cannot come from a sound planner;
                # replan again (the budget bounds this).
                continue


class SequentialDispatcher(_PlanningDispatcher):
    """Dispatch the plan's happenings in time order; replan on any failure.

    It does not look at the state before dispatching: a happening whose
    conditions are false is dispatched, fails in the world, and triggers a
    replan.  Same planner and budgets as the other dispatchers.
    """

    name = "sequential"

    def _prepare(self, plan) -> _Schedule:
        hs = tuple(plan.order(self.problem))
        return _Schedule(hs, tuple(frozenset() for _ in hs))

    def next(self, observation: Observation) -> Decision:
        """Return the next decision given what the world shows after the last dispatch."""
        obs = observation
        if self._schedule is None:
            fail = self._plan(obs)
            if fail is not None:
                return fail
        elif self._pending is not None:
            i, self._pending = self._pending, None
            if obs.succeeded:
                self._done[i] = True
            else:
                fail = self._plan(obs)
                if fail is not None:
                    return fail
        while True:
            i = next((k for k, d in enumerate(self._done) if not d), None)
            if i is not None:
                return self._dispatch(i)
            if self._finished(obs):
                return self._success()
            fail = self._plan(obs)
            if fail is not None:
                return fail
