"""Olisipo-plus: the paper's executor with two decisions refined (docs/MODEL.md section 8).

The paper's Olisipo orders the happenings of *one* plan and, when no order
of that plan can reach the goal, replans at once, abandoning whatever is
executing.  Measured against the optimal policy of the same world
(:mod:`olisipo_pgm.optimal`), both choices cost successes:

1. **A plan is a route, and PGen cannot change it.**  Π^f keeps the plan's
   interference edges, so the order in which the plan visits its goals is
   fixed (on AF3 the planner's m1 → m2 → m3; the optimum visits m2, whose
   maintenance decays fast and reappears on its own, last).  At every
   planning episode (the first plan and every replan) olisipo-plus asks the
   planner for the plan of the whole goal *and* for plans that reach the
   goals in other orders -- stage by stage, each stage planning for the goals
   reached so far plus the next one, from the deterministic end state of the
   previous stage.  Each plan gives up to two candidate orders Γ: PGen's best
   (open-loop) order, and the plan's own time order (a staged plan's goal
   order, which PGen's open-loop value may undo where Π^f allows it).
   The candidate kept is the one best *closed-loop*
   (:func:`olisipo_pgm.rollout.pexec_value`, Monte Carlo in the believed
   world with common random numbers across the candidates): the probability
   that PExec following Γ reaches the goal, plus, for the places where runs
   leave Γ (the most frequent ``leave_states`` of them), the probability of
   being there times what the executor can still expect there one level
   deep -- end what is executing (its outcomes enumerated), ask the planner,
   and follow the new plan's best order by PExec alone.  Ties go to the
   higher open-loop ``P(A ∩ G)``, then to the planner's own plan.
   Evidence for the criterion (AF3, 1000 trials per forced first route, the
   rest of the executor unchanged): on p4 the closed-loop successes of the
   routes rank as the PExec value ranks them and not as ``P(A ∩ G)`` does;
   on p2 the route m1 → m3 → m2 succeeds 0.421 and m3 → m1 → m2 0.368,
   which PExec alone ranks the wrong way round (0.234 against 0.289: it
   counts a decayed early maintenance as lost) and the one-level value
   of the places left ranks right (0.341 against 0.330).
2. **Finish before replanning.**  A replan abandons the executing actions
   (docs/MODEL.md section 4): an abandoned move has already deleted the robot's
   position, which no later plan can restore.  When PGen finds no order,
   olisipo-plus first dispatches the end of an executing action whose end can
   still succeed (no over-all violation observed since it started, at-end
   conditions holding now), and replans only once nothing useful is left to
   end; what is left is abandoned, as the paper does.

Everything else -- PExec's lattermost compatible layer, PGen and its bounds,
the budgets, the world -- is the paper's Olisipo (:class:`OlisipoExecutor`).

Counting (a decision where docs/MODEL.md section 5 is silent about planners that
are asked several questions at once): a *replan* (M2) is a planning episode
after the first, whatever number of planner queries it makes; the budget
``max_replans`` bounds episodes, and :attr:`OlisipoPlusExecutor.planner_queries`
counts the queries.

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem
>>> from olisipo_pgm.model import load_model
>>> from olisipo_pgm.planning import make_planner
>>> b = bundled("af3/p4")
>>> problem = load_problem(*b.pddl_paths())
>>> ex = OlisipoPlusExecutor(problem, load_model(b.model, problem), make_planner("tamer"), leave_states=8)
>>> d = ex.next(Observation(problem.init, frozenset()))
>>> [str(h) for h in ex.gammas[0].order if str(h).startswith("start (maintain")]
['start (maintain_machine m3)', 'start (maintain_machine m1)', 'start (maintain_machine m2)']
"""

from __future__ import annotations

import dataclasses
import itertools
import math
import threading
import time
from collections.abc import Sequence
from dataclasses import dataclass

from .compiled import compile_model
from .dispatch import DEFAULT_MAX_HAPPENINGS, DEFAULT_MAX_REPLANS, DEFAULT_PGEN_NODES, Observation
from .errors import OlisipoError
from .evaluator import MIN_NORMAL, evaluate_order
from .identity import IdentityCache
from .executor import OlisipoExecutor
from .model import ProbabilityModel, belief_from_state
from .partial_order import build_plan_graph, relax
from .pddl import GroundProblem, Happening, HappeningKind, Literal
from .planning import PlanStep, TimedPlan, validate_plan
from .rollout import pexec_value
from .search import PGen, SearchResult

__all__ = ["OlisipoPlusExecutor", "PlanChoice", "goal_problem", "goal_orders", "staged_plan",
           "DEFAULT_MAX_ORDERS", "DEFAULT_ROLLOUTS", "ROLLOUT_HORIZON"]

#: Every order of the unmet goals is tried when there are at most this many orders (3! = 6: three
#: goals); with more goals, each goal first (one order per goal: not a cap), see :func:`goal_orders`.
DEFAULT_MAX_ORDERS = 6
#: Time between two stages of a staged plan (the separation tamer itself uses).
STAGE_SEPARATION = 0.01
#: Decimal digits of the times of a staged plan.
TIME_DIGITS = 6
#: Monte Carlo runs per candidate plan.
DEFAULT_ROLLOUTS = 512
#: Happenings a run may use at most (the remaining budget, when smaller): runs that have not
#: reached the goal by then rarely do, and a fixed cap lets choices be reused across steps.
ROLLOUT_HORIZON = 100
#: Places where runs leave Γ valued per candidate (the most frequent ones; the others count as failures).
DEFAULT_LEAVE_STATES = 64
#: Monte Carlo runs of the order searched again at a place where a run left Γ.
LEAVE_RUNS = 128
#: Candidates whose first-round value is within this of the best get a second, larger round ...
RACE_MARGIN = 0.03
#: ... with this many times the runs.
RACE_FACTOR = 8


# ------------------------------------------------------------------------------------------------
# Goal orders and staged plans
# ------------------------------------------------------------------------------------------------

_GOAL_PROBLEMS = IdentityCache(256)


def goal_problem(problem: GroundProblem, goal: Sequence[Literal]) -> GroundProblem:
    """Return ``problem`` with its goal replaced by the conjunction ``goal``.

    The unified-planning problem is cloned with the new goals, so every
    planner (engines, LPG's files, commands) plans for them.  The result is
    cached per process (by the problem's identity and the goal), so that a
    :class:`~olisipo_pgm.planning.CachedPlanner` recognises it across trials.
    """
    goal = tuple(sorted(set(goal), key=str))
    hit = _GOAL_PROBLEMS.get((problem,), goal)
    if hit is not None:
        return hit
    upp = problem.up_problem.clone()
    em = upp.environment.expression_manager
    fluents = {f.name.lower(): f for f in upp.fluents}
    objects = {o.name.lower(): o for o in upp.all_objects}
    upp.clear_goals()
    for lit in goal:
        tokens = lit.fact.strip("()").split()
        # the reader may have renamed a predicate that shares its name with an action or object
        fluent = fluents[problem.up_fluent_name(tokens[0]).lower()]
        exp = em.FluentExp(fluent, [em.ObjectExp(objects[t]) for t in tokens[1:]])
        upp.add_goal(exp if lit.positive else em.Not(exp))
    sub = dataclasses.replace(problem, goal=goal, up_problem=upp)
    _GOAL_PROBLEMS.put((problem,), goal, sub)
    return sub


def goal_orders(unmet: Sequence[Literal], max_orders: int = DEFAULT_MAX_ORDERS) -> list[tuple[Literal, ...]]:
    """Return the goal orders to try: each a sequence of unmet goals to reach first, one by one.

    Every order of the unmet goals when there are at most ``max_orders`` of
    them; otherwise each goal first, the rest left to the planner.  The last
    stage of a staged plan always plans for the whole goal, so an order lists
    only the goals reached before it.

    >>> from olisipo_pgm.pddl import parse_literal
    >>> g = [parse_literal(f"(done {x})") for x in "abc"]
    >>> len(goal_orders(g)), len(goal_orders(g[:2])), goal_orders(g[:1])
    (6, 2, [])
    >>> [tuple(map(str, o)) for o in goal_orders(g, max_orders=3)]
    [('(done a)',), ('(done b)',), ('(done c)',)]
    """
    unmet = list(unmet)
    if len(unmet) < 2:
        return []
    if math.factorial(len(unmet)) <= max_orders:
        return [order[:-1] for order in itertools.permutations(unmet)]
    return [(g,) for g in unmet]


def staged_plan(problem: GroundProblem, planner, state: frozenset[str],
                order: Sequence[Literal]) -> TimedPlan | None:
    """Plan stage by stage: the goals met in ``state`` plus ``order[0]``, then ``order[1]``, ..., then the goal.

    Each stage plans from the deterministic end state of the previous one; the
    stages are concatenated, each shifted to start :data:`STAGE_SEPARATION`
    after the previous stage's last happening, and the whole is validated
    against ``problem`` from ``state``.  None when a stage has no plan or the
    concatenation is not a valid plan.
    """
    kept = [lit for lit in problem.goal if lit.holds(state)]
    stages = [goal_problem(problem, kept + list(order[:j + 1])) for j in range(len(order))] + [problem]
    steps: list[PlanStep] = []
    s = frozenset(state)
    offset = 0.0
    for sub in stages:
        part = planner.plan(sub, s)
        if part is None:
            return None
        # Times are rounded to the planners' printed precision, so that a stage's times keep the
        # relations the planner gave them (a sum of floats such as 3.03 + 1.0 can land a hair off).
        for st in part.steps:
            steps.append(PlanStep(round(st.time + offset, TIME_DIGITS), st.action, st.duration))
        if part.steps:
            run = problem.run(part.order(problem), state=s, require_goal=False)
            s = run.state
            offset = round(offset + part.makespan(problem) + STAGE_SEPARATION, TIME_DIGITS)
    plan = TimedPlan(tuple(steps), f"{planner.name} (goals in order: {' '.join(map(str, order))})")
    try:
        return validate_plan(plan, problem, frozenset(state))
    except OlisipoError:
        return None


# ------------------------------------------------------------------------------------------------
# The executor
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class PlanChoice:
    """One planning episode: the candidates and the one kept.

    Attributes
    ----------
    step : int
        The executor's step (call of ``next``) the episode happened at.
    candidates : tuple of (str, float, float)
        Each candidate: its plan's source (the planner, or the goal order) and
        which of its orders (PGen's, or the plan's own time order), the
        closed-loop value of that order (:func:`~olisipo_pgm.rollout.pexec_value`)
        and its ``P(A ∩ G)``.
    chosen : int
        Index of the candidate kept (the best closed-loop value, then the best
        ``P(A ∩ G)``, then the first); its order is the new Γ.
    """

    step: int
    candidates: tuple[tuple[str, float], ...]
    chosen: int


class _Prepared:
    """A plan with its Π, Π^f and PGen, shared by every executor of a process."""

    __slots__ = ("plan", "graph", "relaxed", "pgen")

    def __init__(self, problem: GroundProblem, model: ProbabilityModel, plan: TimedPlan):
        self.plan = plan
        self.graph = build_plan_graph(problem, plan)
        self.relaxed = relax(self.graph)
        self.pgen = PGen(problem, model, self.relaxed)


_CACHE_SIZE = 512
_PREPARED = IdentityCache(_CACHE_SIZE)
#: Held around every use of the shared PGens (an STN and caches of their own) and every change of
#: the caches below: trials of one process may run in threads (the dask backend does).
_LOCK = threading.RLock()
_CHOICES = IdentityCache(4 * _CACHE_SIZE)
_LEAVES = IdentityCache(64 * _CACHE_SIZE)


def _prepared(problem: GroundProblem, model: ProbabilityModel, plan: TimedPlan) -> _Prepared:
    # PGen keeps only static data across searches (its results do not depend on what it searched
    # before), so one per plan serves every trial of a process.
    prep = _PREPARED.get((problem, model), plan.steps)
    if prep is None:
        prep = _Prepared(problem, model, plan)
        _PREPARED.put((problem, model), plan.steps, prep)
    return prep


class OlisipoPlusExecutor(OlisipoExecutor):
    """Olisipo with the plan chosen among goal orders and executing actions finished before a replan.

    Parameters
    ----------
    problem, model, planner, max_replans, max_happenings, budget, max_nodes
        As :class:`~olisipo_pgm.executor.OlisipoExecutor` (``budget``: seconds,
        ``max_nodes``: nodes per PGen call, also for each candidate plan of an
        episode).
    max_orders : int
        Every order of the unmet goals is tried when their number's factorial is at most this;
        otherwise one order per goal, that goal first (:func:`goal_orders`; 0 or 1 with at least
        two goals still gives one order per goal).
    rollouts : int
        Monte Carlo runs per candidate plan (0: rank candidates by ``P(A ∩ G)`` alone).
    leave_states : int
        Places where a candidate's runs leave Γ that are valued by a new
        order from there (the most frequent ones; 0: leaving Γ counts as failure).
    episode_budget : float, optional
        Seconds a planning episode may spend on alternatives: once spent, no
        further goal order is planned and the second Monte Carlo round is
        skipped (the planner's own plan is always a candidate).  None, the
        default, bounds an episode by ``max_orders`` alone, so that results do
        not depend on the machine's speed.

    Attributes
    ----------
    choices : list of PlanChoice
        Every planning episode.
    planner_queries : int
        Questions asked of the planner (a planning episode asks several).
    finished : int
        Executing actions ended instead of abandoned before a replan.
    """

    name = "olisipo-plus"
    @classmethod
    def create(cls, problem: GroundProblem, model: ProbabilityModel, planner, *,
               max_replans: int = DEFAULT_MAX_REPLANS, max_happenings: int = DEFAULT_MAX_HAPPENINGS,
               budget: float | None = None, max_nodes: int | None = DEFAULT_PGEN_NODES,
               max_orders: int = DEFAULT_MAX_ORDERS, rollouts: int = DEFAULT_ROLLOUTS,
               episode_budget: float | None = None,
               leave_states: int = DEFAULT_LEAVE_STATES) -> OlisipoPlusExecutor:
        """The registry's factory (:mod:`olisipo_pgm.dispatch`)."""
        return cls(problem, model, planner, max_replans=max_replans, max_happenings=max_happenings,
                   budget=budget, max_nodes=max_nodes, max_orders=max_orders, rollouts=rollouts,
                   episode_budget=episode_budget, leave_states=leave_states)

    def __init__(self, problem: GroundProblem, model: ProbabilityModel, planner,
                 max_replans: int = DEFAULT_MAX_REPLANS, max_happenings: int = DEFAULT_MAX_HAPPENINGS,
                 budget: float | None = None, max_nodes: int | None = DEFAULT_PGEN_NODES,
                 max_orders: int = DEFAULT_MAX_ORDERS, rollouts: int = DEFAULT_ROLLOUTS,
                 episode_budget: float | None = None, leave_states: int = DEFAULT_LEAVE_STATES):
        super().__init__(problem, model, planner, max_replans=max_replans, max_happenings=max_happenings,
                         budget=budget, max_nodes=max_nodes)
        self.max_orders = int(max_orders)
        self.rollouts = int(rollouts)
        self.episode_budget = None if episode_budget is None else float(episode_budget)
        self.leave_states = int(leave_states)
        self.choices: list[PlanChoice] = []
        self.planner_queries = 0
        self.finished = 0
        self._violated: set[str] = set()
        self._pending: tuple | None = None
        self._no_plan_error: str | None = None

    # -- the observation: over-all violations the world has recorded --------------------------------

    def next(self, observation: Observation):
        executing = frozenset(observation.executing)
        # An action's end fails once one of its over-all literals failed in an observed state since
        # it started (docs/MODEL.md section 4, step 4); keep track, so as not to end it in vain.
        # A violation belongs to one execution: it goes when the action leaves the executing set
        # (an end, an abandonment) and a successful start begins afresh.
        self._violated &= executing
        last = observation.last
        if last is not None and observation.succeeded and last.kind is HappeningKind.START:
            self._violated.discard(last.action)
        state = frozenset(observation.state)
        for a in executing:
            if a not in self._violated and not all(lit.holds(state) for lit in self.problem.invariants(a)):
                self._violated.add(a)
        with _LOCK:
            decision = super().next(observation)
        if decision.abandon:
            self._violated.clear()   # the runtime abandons every executing action before dispatching
        return decision

    # -- hooks ----------------------------------------------------------------------------------------

    def _use_plan(self, plan) -> None:
        prep = _prepared(self.problem, self.model, plan)
        self.plan = plan
        self.plan_graph = prep.graph
        self.relaxed_graph = prep.relaxed
        self._pgen = prep.pgen

    def _instead_of_replanning(self, state: frozenset[str], executing: frozenset[str]) -> Happening | None:
        for a in sorted(executing):
            if a in self._violated:
                continue
            end = self.problem.actions[a].end
            if all(lit.holds(state) for lit in self.problem.conditions(end)):
                return end
        return None

    def _dispatch_aside(self, step, obs, h):
        decision = super()._dispatch_aside(step, obs, h)
        if decision.kind == "dispatch":
            self.finished += 1
        return decision

    def _obtain_plan(self, state: frozenset[str], executing: frozenset[str], first: bool):
        # The choice is a function of the problem, model, planner and observation (the planners are
        # deterministic), so it is made once per process and observation.
        horizon = min(self.max_happenings - self.happenings, ROLLOUT_HORIZON)
        violated = frozenset(self._violated & executing)
        refs = (self.problem, self.model, self.planner)
        key = (state, executing, violated, first, horizon, self.max_orders, self.rollouts, self.budget,
               self.max_nodes, self.episode_budget, self.leave_states)
        hit = _CHOICES.get(refs, key)
        if hit is not None:
            candidates, chosen, queries, error = hit
        else:
            candidates, chosen, queries = self._choose(state, executing, violated, first, horizon)
            error = getattr(self.planner, "last_error", None) if chosen is None else None
            _CHOICES.put(refs, key, (candidates, chosen, queries, error))
        # the questions this episode needs (the same whether or not a cache answered them)
        self.planner_queries += queries
        self._no_plan_error = error
        if chosen is None:
            return None
        self.choices.append(PlanChoice(len(self.trace),
                                       tuple((f"{c[0].source}, {c[4]}", c[1], c[2]) for c in candidates), chosen))
        # the order chosen with the plan is Γ: the executor's next search from this observation returns it
        self._pending = (state, executing, candidates[chosen][3])
        return candidates[chosen][0]

    def _no_plan_reason(self, text: str) -> str:
        # the planner's error as of the episode's own question, not of the process's last one
        return text if not self._no_plan_error else f"{text}: {self._no_plan_error}"

    def _search(self, state: frozenset[str], executing: frozenset[str], hints, floors=()) -> SearchResult:
        pending, self._pending = self._pending, None
        if pending is not None and pending[0] == state and pending[1] == executing:
            return pending[2]
        return super()._search(state, executing, hints, floors)

    def _choose(self, state: frozenset[str], executing: frozenset[str], violated: frozenset[str], first: bool,
                horizon: int):
        """Return ``(candidates, chosen index or None, planner queries)`` for one planning episode."""
        t0 = time.perf_counter()

        def spent() -> bool:
            return self.episode_budget is not None and time.perf_counter() - t0 > self.episode_budget

        counter = _CountingPlanner(self.planner)
        own = counter.plan(self.problem, None if first and state == self.problem.init else state)
        if own is None:
            return (), None, counter.calls
        plans = [own]
        unmet = [lit for lit in self.problem.goal if not lit.holds(state)]
        for order in goal_orders(unmet, self.max_orders):
            if spent():
                break
            try:
                alt = staged_plan(self.problem, counter, state, order)
            except OlisipoError:
                alt = None   # a stage the planner cannot solve: that goal order is not a candidate
            if alt is not None and all(alt.steps != p.steps for p in plans):
                plans.append(alt)
        # The candidates: each plan with PGen's best order (open-loop) and with the plan's own time
        # order, when that differs and can succeed -- a staged plan's time order is its goal order,
        # which PGen's open-loop value may undo where Π^f lets it (SF3: nothing ties the machines).
        cands: list[tuple[TimedPlan, SearchResult, str]] = []
        for plan in plans:
            prep = _prepared(self.problem, self.model, plan)
            best_order = prep.pgen.search(state, executing, budget=self.budget, max_nodes=self.max_nodes)
            cands.append((plan, best_order, "PGen's order"))
            own_order = _own_order(self.problem, self.model, prep, state, executing)
            if own_order is not None and own_order.order != best_order.order:
                cands.append((plan, own_order, "the plan's time order"))
        closed = [0.0] * len(cands)
        if self.rollouts > 0 and len(cands) > 1:
            # Two rounds, each with one seed for every candidate (common random numbers: the
            # comparison is between candidates, not between draws): every candidate, then
            # RACE_FACTOR times as many runs for those within RACE_MARGIN of the best, whose order
            # the first round cannot tell apart reliably.
            def value(i: int, runs: int, seed: int) -> float:
                r = pexec_value(self.problem, self.model, cands[i][1].order, state, executing, violated,
                                horizon=horizon, runs=runs, seed=seed, leaves=self.leave_states > 0)
                # Runs that leave Γ are not lost: the executor searches again there.  Value the most
                # frequent places they leave at by what a new order would give (one level deep).
                v = r.p_success
                for s_leave, e_leave, k in r.leaves[:self.leave_states]:
                    v += k / runs * self._leave_value(s_leave, e_leave, horizon, counter)
                return v

            live = [i for i, c in enumerate(cands) if c[1].found]
            for i in live:
                closed[i] = value(i, self.rollouts, 0)
            if live:
                top = max(closed[i] for i in live)
                close = [i for i in live if closed[i] >= top - RACE_MARGIN]
                if len(close) > 1 and not spent():
                    for i in close:
                        closed[i] = value(i, RACE_FACTOR * self.rollouts, 1)
        scored = tuple((plan, closed[i], result.p_success, result, label)
                       for i, (plan, result, label) in enumerate(cands))
        best = max(range(len(scored)), key=lambda i: (scored[i][1], scored[i][2], -i))
        return scored, best, counter.calls

    def _leave_value(self, state: frozenset[str], executing: frozenset[str], horizon: int,
                     counter: _CountingPlanner) -> float:
        """A heuristic estimate of what the executor can still expect where a run leaves Γ.

        It models a simplified recovery, one level deep: end every executing
        action whose over-all literals hold now (the ends' effect outcomes
        enumerated with their probabilities, the spontaneous change of that
        layer neglected), ask the planner from each outcome, and follow its
        best order by PExec alone (leaving again counts as failure).  The
        executor itself first tries a new order of the same plan, ends only
        actions with no recorded violation, one at a time, and is bounded by
        the happenings and replans it has left: none of that is modelled.  A
        function of the observation only, computed once per process.
        """
        refs = (self.problem, self.model, self.planner)
        key = (state, executing, horizon, self.budget, self.max_nodes)
        hit = _LEAVES.get(refs, key)
        if hit is not None:
            counter.calls += hit[1]   # the questions this value needed, asked or cached
            return hit[0]
        value = 0.0
        calls0 = counter.calls
        for p_out, s_out in _finish_outcomes(self.problem, self.model, state, executing):
            plan = counter.plan(self.problem, s_out)
            if plan is None:
                continue
            r = _prepared(self.problem, self.model, plan).pgen.search(s_out, frozenset(), budget=self.budget,
                                                                      max_nodes=self.max_nodes)
            if r.found:
                value += p_out * pexec_value(self.problem, self.model, r.order, s_out, (), (), horizon=horizon,
                                             runs=LEAVE_RUNS, seed=2).p_success
        _LEAVES.put(refs, key, (value, counter.calls - calls0))
        return value

    def explain(self) -> str:
        """The trace (see :meth:`OlisipoExecutor.explain`), with each planning episode's candidates."""
        lines = [super().explain()]
        for c in self.choices:
            cands = "; ".join(f"{src}: closed-loop {v:.3f}, P(A∩G) {p:.4g}" for src, v, p in c.candidates)
            lines.append(f"planning at step {c.step}: kept {c.candidates[c.chosen][0]} among {cands}")
        return "\n".join(lines)


def _own_order(problem: GroundProblem, model: ProbabilityModel, prep: _Prepared, state: frozenset[str],
               executing: frozenset[str]) -> SearchResult | None:
    """The plan's own time order as a Γ from the observation (None when it cannot run or succeed)."""
    nodes = prep.relaxed.nodes()
    order = tuple(prep.relaxed.happening(n) for n in nodes)
    if not problem.run(order, state=state, executing=executing).valid:
        return None
    ev = evaluate_order(problem, model, order, belief=belief_from_state(state, problem.facts), executing=executing)
    if not ev.log10_p_success > -math.inf:   # (a value below the smallest float is still a value)
        return None
    if ev.p_success < MIN_NORMAL:
        return SearchResult(order, tuple(nodes), ev.p_success, ev.p_actions, optimal=False,
                            log10_p_success=ev.log10_p_success, log10_p_actions=ev.log10_p_actions)
    return SearchResult(order, tuple(nodes), ev.p_success, ev.p_actions, optimal=False)


#: Effect facts of the ends enumerated by :func:`_finish_outcomes` (beyond: every effect takes place).
FINISH_FACTS = 6


def _finish_outcomes(problem: GroundProblem, model: ProbabilityModel, state: frozenset[str],
                     executing: frozenset[str]) -> list[tuple[float, frozenset[str]]]:
    """The states after ending every executing action (sorted by name), with their probabilities.

    An end succeeds when its at-end conditions hold and its over-all literals
    hold now; then each effect fact is drawn as docs/MODEL.md section 3 says (add →
    effect(a, f), delete → 1 − effect(a, f), from :mod:`olisipo_pgm.compiled`).  Spontaneous change
    is neglected.
    """
    cm = compile_model(problem, model)
    outs = [(1.0, frozenset(state))]
    n_facts = 0
    for a in sorted(executing):
        end = problem.actions[a].end
        effects = cm.effect_probabilities(end)
        n_facts += len(effects)
        enumerate_effects = n_facts <= FINISH_FACTS
        nxt = []
        for p, s in outs:
            ok = (all(lit.holds(s) for lit in problem.conditions(end))
                  and all(lit.holds(s) for lit in problem.invariants(a)))
            if not ok:
                nxt.append((p, s))
                continue
            if not enumerate_effects:
                nxt.append((p, problem.successor(s, end)))
                continue
            combos = [(p, set(s))]
            for f, p_true in effects:
                fact = problem.facts[f]
                grown = []
                for q, st in combos:
                    if p_true > 0.0:
                        grown.append((q * p_true, st | {fact}))
                    if p_true < 1.0:
                        grown.append((q * (1.0 - p_true), st - {fact}))
                combos = grown
            nxt.extend((q, frozenset(st)) for q, st in combos)
        outs = nxt
    return outs


class _CountingPlanner:
    """Count the questions asked of a planner during one planning episode."""

    def __init__(self, planner):
        self.inner = planner
        self.name = getattr(planner, "name", "planner")
        self.calls = 0

    def plan(self, problem, state=None):
        self.calls += 1
        return self.inner.plan(problem, state)
