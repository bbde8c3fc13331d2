"""The Olisipo executor: PExec over the best order Γ, PGen when Γ no longer fits, replanning last.

The executor is step-wise and holds no world: a runtime (a ROS node, a test,
the simulator of :mod:`olisipo_pgm.world`) shows it an :class:`Observation`
after each happening and gets back a :class:`~olisipo_pgm.dispatch.Decision`:
dispatch one happening, success, or failure with a reason (the
:class:`~olisipo_pgm.dispatch.Dispatcher` protocol of :mod:`olisipo_pgm.dispatch`,
which every dispatcher of the project implements).

Inside, as docs/MODEL.md section 5 (paper section 2.2, Algorithm 1):

1. The first call plans from ``:init`` (``planner.plan(problem)``); the plan
   becomes Π and its relaxation Π^f (:mod:`olisipo_pgm.partial_order`).
2. Success whenever every goal literal holds and nothing is executing.
3. PExec: with Γ = ``h1 … hN`` and ``R_0 … R_N`` its required literals
   (:func:`olisipo_pgm.evaluator.required_literals`), the largest layer ``i``
   such that every literal of ``R_i`` holds in the observed state and the
   actions open after ``h1 … hi`` (from those executing when Γ was made) are
   exactly the executing ones; dispatch ``h(i+1)``.  A layer beyond the
   expected one skips happenings whose work is already done (the door found
   open); an earlier one repeats happenings whose work was undone or failed.
4. No compatible layer (or no Γ yet): PGen (:mod:`olisipo_pgm.search`) from
   the observed state and executing actions.
5. PGen finds nothing: replan with ``planner.plan(problem, state)`` from the
   observed state, abandoning the executing actions (docs/MODEL.md section 4: the
   next decision carries ``abandon=True`` and the runtime must abandon them
   before dispatching), rebuild Π and Π^f, and run PGen with nothing
   executing.  The planner finding no plan, more than ``max_replans`` replans,
   or ``max_happenings`` happenings already dispatched is a failure.

Examples
--------
Drive it by hand (here the world is a dictionary; any runtime works the same way):

>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem
>>> from olisipo_pgm.model import load_model
>>> from olisipo_pgm.planning import make_planner
>>> b = bundled("sf3/p1")
>>> problem = load_problem(*b.pddl_paths())
>>> ex = OlisipoExecutor(problem, load_model(b.model, problem), make_planner("tamer"))
>>> state, executing = problem.init, frozenset()
>>> d = ex.next(Observation(state, executing))
>>> d.kind, str(d.happening)
('dispatch', 'start (go_maintain_machine m3)')
>>> executing = frozenset({d.happening.action})            # the start succeeded
>>> d = ex.next(Observation(state, executing, d.happening, True))
>>> str(d.happening), ex.happenings, ex.replans, ex.pgen_calls
('end (go_maintain_machine m3)', 2, 0, 1)
"""

from __future__ import annotations

import time
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from .dispatch import (DEFAULT_MAX_HAPPENINGS, DEFAULT_MAX_REPLANS, DEFAULT_PGEN_NODES, Decision, Dispatcher,
                       Observation, no_plan_reason)
from .errors import ExecutionError, InputError
from .evaluator import required_literals
from .model import ProbabilityModel
from .partial_order import PlanGraph, build_plan_graph, relax
from .pddl import GroundProblem, Happening, HappeningKind, open_sets
from .search import PGen, SearchResult, SearchStats

__all__ = ["Observation", "Decision", "Dispatcher", "TraceStep", "OlisipoExecutor", "ExecutorBug",
           "DEFAULT_MAX_REPLANS", "DEFAULT_MAX_HAPPENINGS"]

class ExecutorBug(RuntimeError):
    """The executor's logic would do something impossible (a bug, never bad input)."""


@dataclass(frozen=True, slots=True)
class TraceStep:
    """Why the executor decided what it did at one call of :meth:`OlisipoExecutor.next`.

    Attributes
    ----------
    step : int
        Index of the call.
    observation : Observation
    decision : Decision
    gamma : int or None
        Index in :attr:`OlisipoExecutor.gammas` of the Γ in use (None before any Γ).
    layer : int or None
        The compatible layer of Γ chosen by PExec (the decision dispatches ``h(layer+1)``).
    new_gamma : bool
        Whether PGen made a new Γ in this step.
    replanned : bool
        Whether the planner was called again in this step.
    skipped : tuple of Happening
        Happenings left out relative to the previous step's plan of action: those
        between the expected layer and the chosen one of the same Γ, or those of
        the previous Γ's remainder that the new Γ drops.
    repeated : tuple of Happening
        Happenings to be done again: those between the chosen layer and the
        expected one of the same Γ (a failed start is retried, an undone effect
        redone), or those of a new Γ that were not in the previous remainder.
    reordered : tuple of Happening
        For a new Γ: happenings of both the previous remainder and the new Γ
        whose relative order changed (those off a longest common subsequence).
    p_success, p_actions : float or None
        ``P(A ∩ G)`` and ``P(A)`` of the new Γ, when one was made.
    """

    step: int
    observation: Observation
    decision: Decision
    gamma: int | None = None
    layer: int | None = None
    new_gamma: bool = False
    replanned: bool = False
    skipped: tuple[Happening, ...] = ()
    repeated: tuple[Happening, ...] = ()
    reordered: tuple[Happening, ...] = ()
    p_success: float | None = None
    p_actions: float | None = None

    def describe(self) -> str:
        """Return one line of text explaining the step."""
        d = self.decision
        parts = [f"step {self.step}:"]
        if d.kind == "dispatch":
            parts.append(f"dispatch {d.happening}")
        else:
            parts.append(d.kind + (f" ({d.reason})" if d.reason else ""))
        if self.replanned:
            parts.append("after replanning")
        if self.new_gamma:
            parts.append(f"new Γ{self.gamma} P(A∩G)={self.p_success:.4g} P(A)={self.p_actions:.4g}")
        if self.layer is not None:
            parts.append(f"layer {self.layer}")
        for label, hs in (("skipped", self.skipped), ("repeated", self.repeated),
                          ("reordered", self.reordered)):
            if hs:
                parts.append(f"{label}: " + ", ".join(map(str, hs)))
        if d.abandon:
            parts.append("abandoning the executing actions")
        return " ".join(parts)

    def to_json(self) -> dict:
        d = self.decision
        return {"step": self.step, "decision": d.kind,
                "happening": None if d.happening is None else str(d.happening), "reason": d.reason,
                "abandon": d.abandon, "gamma": self.gamma, "layer": self.layer, "new_gamma": self.new_gamma,
                "replanned": self.replanned, "skipped": [str(h) for h in self.skipped],
                "repeated": [str(h) for h in self.repeated], "reordered": [str(h) for h in self.reordered],
                "p_success": self.p_success, "p_actions": self.p_actions}


def _lcs_mask(a: Sequence[Happening], b: Sequence[Happening]) -> list[bool]:
    """For each element of ``b``, whether it belongs to a longest common subsequence with ``a``."""
    n, m = len(a), len(b)
    t = [[0] * (m + 1) for _ in range(n + 1)]
    for i in range(n - 1, -1, -1):
        for j in range(m - 1, -1, -1):
            t[i][j] = t[i + 1][j + 1] + 1 if a[i] == b[j] else max(t[i + 1][j], t[i][j + 1])
    keep = [False] * m
    i = j = 0
    while i < n and j < m:
        if a[i] == b[j]:
            keep[j] = True
            i += 1
            j += 1
        elif t[i + 1][j] >= t[i][j + 1]:
            i += 1
        else:
            j += 1
    return keep


def _multiset_minus(a: Sequence[Happening], b: Sequence[Happening]) -> tuple[Happening, ...]:
    left = Counter(b)
    out = []
    for h in a:
        if left[h]:
            left[h] -= 1
        else:
            out.append(h)
    return tuple(out)


class OlisipoExecutor:
    """Olisipo: PExec, PGen and replanning behind the step-wise :class:`Dispatcher` interface.

    Parameters
    ----------
    problem : GroundProblem
    model : ProbabilityModel
        What the executor believes (docs/MODEL.md sections 2 and 3).
    planner : Planner
        ``plan(problem)`` makes the first plan, ``plan(problem, state)`` each replan.
    max_replans : int
        Replans allowed; needing one more is a failure.
    max_happenings : int
        Happenings that may be dispatched (failed attempts included); needing one more is a failure.
    budget : float, optional
        Seconds per PGen call; when spent, PGen returns its best order so far.
    max_nodes : int, optional
        Nodes per PGen call (expanded prefixes and the incumbent rounds' work),
        likewise; :data:`~olisipo_pgm.dispatch.DEFAULT_PGEN_NODES` by default,
        None for none.  Deterministic, unlike ``budget``.
    warm_start : bool
        Whether a PGen call starts from what the previous ones left (the
        default): the same :class:`~olisipo_pgm.search.PGen` per plan, whose
        caches of applicable children and landmark bounds stay valid from any
        observation, and every suffix of the previous Γ as a strict lower
        bound (``floors``), which changes no decision of a search that
        completes.  Off, every call builds a fresh PGen with no floors (to
        measure the saving).

    Attributes
    ----------
    happenings, replans : int
        Happenings dispatched (M3) and planner calls after the first plan (M2).
    plans : int
        Planner calls, the first plan included.
    pgen_calls : int
    pgen_seconds : float
        Time spent in PGen, in total.
    pgen_nodes : int
        Prefixes PGen expanded, in total.
    pgen_stats : list of SearchStats
        One per PGen call, in order (nodes, seconds, time to the first solution).
    gammas : list of SearchResult
        Every Γ made, in order.
    trace : list of TraceStep
        One entry per call of :meth:`next`.
    plan : TimedPlan or None
        The plan in use; ``plan_graph`` and ``relaxed_graph`` are its Π and Π^f.
    """

    name = "olisipo"
    @classmethod
    def create(cls, problem: GroundProblem, model: ProbabilityModel, planner, *,
               max_replans: int = DEFAULT_MAX_REPLANS, max_happenings: int = DEFAULT_MAX_HAPPENINGS,
               budget: float | None = None, max_nodes: int | None = DEFAULT_PGEN_NODES,
               warm_start: bool = True) -> OlisipoExecutor:
        """The registry's factory (:mod:`olisipo_pgm.dispatch`)."""
        return cls(problem, model, planner, max_replans=max_replans, max_happenings=max_happenings,
                   budget=budget, max_nodes=max_nodes, warm_start=warm_start)

    def __init__(self, problem: GroundProblem, model: ProbabilityModel, planner,
                 max_replans: int = DEFAULT_MAX_REPLANS, max_happenings: int = DEFAULT_MAX_HAPPENINGS,
                 budget: float | None = None, max_nodes: int | None = DEFAULT_PGEN_NODES,
                 warm_start: bool = True):
        self.problem = problem
        self.model = model
        self.planner = planner
        self.max_replans = int(max_replans)
        self.max_happenings = int(max_happenings)
        self.budget = budget
        if max_nodes is not None and (int(max_nodes) != max_nodes or max_nodes < 1):
            raise InputError(f"max_nodes: expected a positive number of nodes or None, found {max_nodes!r}")
        self.max_nodes = None if max_nodes is None else int(max_nodes)
        self.warm_start = bool(warm_start)
        self.happenings = 0
        self.replans = 0
        self.plans = 0
        self.pgen_calls = 0
        self.pgen_seconds = 0.0
        self.pgen_nodes = 0
        self.pgen_stats: list[SearchStats] = []
        self.gammas: list[SearchResult] = []
        self.trace: list[TraceStep] = []
        self.plan = None
        self.plan_graph: PlanGraph | None = None
        self.relaxed_graph: PlanGraph | None = None
        self._pgen: PGen | None = None
        self._started = False
        self._finished: Decision | None = None
        self._abandon = False
        # the Γ in use
        self._gamma: tuple[Happening, ...] | None = None
        self._gamma_nodes: tuple[int, ...] = ()
        self._required: tuple[tuple[tuple[str, bool], ...], ...] = ()
        self._opens: tuple[frozenset[str], ...] = ()
        self._expect: int | None = None   # the layer the last dispatch should have led to

    # -- plans and Γ ----------------------------------------------------------------------------

    def _use_plan(self, plan) -> None:
        self.plan = plan
        self.plan_graph = build_plan_graph(self.problem, plan)
        self.relaxed_graph = relax(self.plan_graph)
        self._pgen = PGen(self.problem, self.model, self.relaxed_graph)

    def _search(self, state: frozenset[str], executing: frozenset[str],
                hints: Iterable[Sequence[int]], floors: Iterable[Sequence[int]] = ()) -> SearchResult:
        t0 = time.perf_counter()
        try:
            if self.warm_start:
                result = self._pgen.search(state, executing, budget=self.budget, max_nodes=self.max_nodes,
                                           hints=hints, floors=floors)
            else:
                pgen = PGen(self.problem, self.model, self.relaxed_graph)
                result = pgen.search(state, executing, budget=self.budget, max_nodes=self.max_nodes, hints=hints)
            self.pgen_nodes += result.stats.expanded
            self.pgen_stats.append(result.stats)
            return result
        finally:
            self.pgen_calls += 1
            self.pgen_seconds += time.perf_counter() - t0

    def _set_gamma(self, result: SearchResult, executing: frozenset[str]) -> None:
        order = result.order
        self._gamma = order
        self._gamma_nodes = result.nodes
        self._required = tuple(tuple((lit.fact, lit.positive) for lit in r)
                               for r in required_literals(self.problem, order, executing))
        self._opens = open_sets(order, executing)
        self.gammas.append(result)
        self._expect = None

    def _compatible(self, state: frozenset[str], executing: frozenset[str]) -> int | None:
        """The largest layer of Γ compatible with the observation (PExec), or None."""
        if self._gamma is None:
            return None
        for i in range(len(self._gamma), -1, -1):
            if self._opens[i] != executing:
                continue
            if all((f in state) == v for f, v in self._required[i]):
                return i
        return None

    # -- the step ---------------------------------------------------------------------------------

    def _check(self, obs: Observation) -> tuple[frozenset[str], frozenset[str]]:
        state = frozenset(obs.state)
        for f in state:
            if f not in self.problem.fact_index:
                raise ExecutionError(f"observation names unknown fact {f}: expected a fact of problem"
                                     f" {self.problem.name}")
        executing = frozenset(obs.executing)
        for a in executing:
            act = self.problem.actions.get(a)
            if act is None or not act.durative:
                raise ExecutionError(f"observation names {a} as executing: expected a durative action of"
                                     f" problem {self.problem.name}")
        return state, executing

    def _end(self, step: int, obs: Observation, decision: Decision, **info) -> Decision:
        if decision.kind != "dispatch":
            self._finished = decision
        self.trace.append(TraceStep(step, obs, decision, **info))
        return decision

    def next(self, observation: Observation) -> Decision:
        """Return the next decision given the observation after the last dispatch.

        Raises
        ------
        ExecutionError
            If the observation names unknown facts or actions, or the run is over
            (a success or failure was returned already).
        ExecutorBug
            If the logic would dispatch the start of an executing action or the end
            of one that is not executing.
        """
        if self._finished is not None:
            raise ExecutionError(f"the run is over ({self._finished.kind}); make a new executor")
        obs = observation
        state, executing = self._check(obs)
        step = len(self.trace)
        if self._abandon:
            executing = frozenset()   # abandoned by the runtime before the dispatch that follows
        prev_gamma = self._gamma
        prev_rest = () if prev_gamma is None else prev_gamma[self._expect or 0:]
        replanned = new_gamma = False

        if not self._started:
            self._started = True
            self.plans += 1
            plan = self._obtain_plan(state, executing, first=True)
            if plan is None:
                return self._end(step, obs, Decision(
                    "failure", reason=self._no_plan_reason("the planner found no plan")))
            self._use_plan(plan)

        if self.problem.goal_holds(state) and not executing:
            return self._end(step, obs, self._decide("success"), gamma=self._gamma_index())

        layer = self._compatible(state, executing)
        if layer is None:
            hints = [self.relaxed_graph.nodes()]
            floors = []
            if prev_gamma is not None and self._expect is not None:
                hints.append(self._gamma_nodes[self._expect:])
                # a warm start: the previous Γ from each earlier layer too (a happening redone
                # after a perturbation), as strict lower bounds that change no completed decision
                floors = [self._gamma_nodes[i:] for i in range(self._expect - 1, -1, -1)]
            result = self._search(state, executing, hints, floors)
            if not result.found:
                finish = self._instead_of_replanning(state, executing)
                if finish is not None:
                    return self._dispatch_aside(step, obs, finish)
            last_plan = None
            while not result.found:
                if self.replans >= self.max_replans:
                    return self._end(step, obs, Decision(
                        "failure", reason=f"more than {self.max_replans} replans needed"), replanned=replanned)
                self.replans += 1
                self.plans += 1
                replanned = True
                plan = self._obtain_plan(state, frozenset(), first=False)
                if plan is None:
                    return self._end(step, obs, Decision(
                        "failure", reason=self._no_plan_reason(
                            "the planner found no plan from the observed state")), replanned=True)
                if plan == last_plan:
                    # The planner gave this plan from this very state already and PGen found no
                    # order of it with P(A ∩ G) > 0: asking again would only spend the budget.
                    return self._end(step, obs, Decision(
                        "failure", reason="no order of the planner's plan from the observed state can"
                                          " succeed (P(A ∩ G) = 0)"), replanned=True)
                last_plan = plan
                self._use_plan(plan)
                if executing:
                    self._abandon = True
                    executing = frozenset()
                result = self._search(state, executing, [self.relaxed_graph.nodes()])
            self._set_gamma(result, executing)
            new_gamma = True
            if self.problem.goal_holds(state) and not executing:   # reachable after abandoning
                return self._end(step, obs, self._decide("success"), gamma=self._gamma_index(),
                                 new_gamma=True, replanned=replanned, p_success=result.p_success,
                                 p_actions=result.p_actions)
            layer = self._compatible(state, executing)
            if layer is None:
                raise ExecutorBug("a Γ made by PGen from the observed state is not compatible with it")

        gamma = self._gamma
        if layer == len(gamma):   # the goal holds and nothing executes: caught above
            raise ExecutorBug("the last layer of Γ is compatible but the goal check did not succeed")
        h = gamma[layer]
        if h.kind is HappeningKind.START and h.action in executing:
            raise ExecutorBug(f"would dispatch {h} while {h.action} is executing")
        if h.kind is HappeningKind.END and h.action not in executing:
            raise ExecutorBug(f"would dispatch {h} while {h.action} is not executing")

        # What changed relative to the previous plan of action (for the trace).
        if new_gamma and prev_gamma is None:
            skipped = repeated = reordered = ()   # the first Γ: nothing to compare with
        elif new_gamma:
            rest = gamma[layer:]
            skipped = _multiset_minus(prev_rest, rest)
            repeated = _multiset_minus(rest, prev_rest)
            common_new = list(_multiset_minus(rest, repeated))
            common_old = list(_multiset_minus(prev_rest, skipped))
            keep = _lcs_mask(common_old, common_new)
            reordered = tuple(x for x, k in zip(common_new, keep) if not k)
        else:
            expect = self._expect if self._expect is not None else layer
            skipped = gamma[expect:layer] if layer > expect else ()
            repeated = gamma[layer:expect] if layer < expect else ()
            reordered = ()

        if self.happenings >= self.max_happenings:
            return self._end(step, obs, Decision(
                "failure", reason=f"more than {self.max_happenings} happenings needed"),
                gamma=self._gamma_index(), layer=layer, new_gamma=new_gamma, replanned=replanned)
        self.happenings += 1
        self._expect = layer + 1
        decision = self._decide("dispatch", h)
        last = self.gammas[-1]
        return self._end(step, obs, decision, gamma=self._gamma_index(), layer=layer, new_gamma=new_gamma,
                         replanned=replanned, skipped=tuple(skipped), repeated=tuple(repeated),
                         reordered=reordered,
                         p_success=last.p_success if new_gamma else None,
                         p_actions=last.p_actions if new_gamma else None)

    # -- hooks a refined policy overrides (olisipo_pgm.plus) --------------------------------------

    def _obtain_plan(self, state: frozenset[str], executing: frozenset[str], first: bool):
        """Ask the planner for a plan from the observed state (None: no plan).

        The first plan is made from ``:init`` when the world starts there (the
        plan made offline), else from the observed state, as the baselines do;
        a replan from the observed state with nothing executing (a replan
        abandons the executing actions).
        """
        if first and state == self.problem.init:
            return self.planner.plan(self.problem, None)
        return self.planner.plan(self.problem, state)

    def _no_plan_reason(self, text: str) -> str:
        """The reason of a failure for want of a plan (docs/MODEL.md section 8: the planner's error, if any)."""
        return no_plan_reason(self.planner, text)

    def _instead_of_replanning(self, state: frozenset[str], executing: frozenset[str]) -> Happening | None:
        """A happening to dispatch instead of replanning when PGen finds no order (None: replan).

        The paper's Olisipo always replans at once, abandoning executing actions.
        """
        return None

    def _dispatch_aside(self, step: int, obs: Observation, h: Happening) -> Decision:
        """Dispatch ``h`` outside Γ (Γ is kept; the next observation is matched against it again)."""
        if self.happenings >= self.max_happenings:
            return self._end(step, obs, Decision(
                "failure", reason=f"more than {self.max_happenings} happenings needed"), gamma=self._gamma_index())
        self.happenings += 1
        self._expect = None
        return self._end(step, obs, self._decide("dispatch", h), gamma=self._gamma_index())

    def _decide(self, kind: str, h: Happening | None = None) -> Decision:
        abandon, self._abandon = self._abandon, False
        return Decision(kind, h, abandon=abandon)

    def _gamma_index(self) -> int | None:
        return len(self.gammas) - 1 if self.gammas else None

    def explain(self) -> str:
        """Return the trace as text, one line per step."""
        return "\n".join(step.describe() for step in self.trace)
