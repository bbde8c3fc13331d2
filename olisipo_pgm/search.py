"""PGen: branch and bound over the happenings of Π^f (paper section 2.2, docs/MODEL.md section 5).

From an observed state and the set of executing actions, PGen looks for the
total order Γ of happenings of the relaxed plan graph Π^f that maximises
``P(A ∩ G)`` (every happening succeeds and the goal holds at the end) in the
plan DBN whose layer-0 belief is the observed state (0/1).

The candidates, exactly as docs/MODEL.md section 5 (with its fixes to the original):

* each node of Π^f at most once per candidate; nodes dispatched earlier in the
  run may be chosen again (they are nodes like any other);
* a start of an action that is open (executing, or started earlier in the
  prefix and not yet ended) is excluded; an end only while its action is open;
* a happening is applicable when its conditions hold in the deterministic
  successor state (every effect assumed to take place) and, after its effects,
  no over-all literal of an open action is broken (the semantics of
  :meth:`olisipo_pgm.pddl.GroundProblem.run`);
* the prefix must be temporally consistent with the bounds of Π^f's edges
  (:class:`olisipo_pgm.partial_order.IncrementalSTN`), not merely ordered;
* a candidate is a solution when the goal holds in its state and nothing is
  open; its value is ``P(A ∩ G)``, which must be positive.

The search is a depth-first branch and bound driving the incremental
evaluator with push / pop.  A prefix is pruned when the STN rejects it, when
nothing is applicable, or when its ``P(A)`` is at most the best solution found
so far: by propositions 2 and 3 of the paper, ``P(A)`` never increases as
happenings are appended and bounds ``P(A ∩ G)``, so no extension can do better.
The best solution is returned (the original code returned the last one).

Exact improvements over the paper's search:

* incumbents from cheap orders before the search: the plan's own order (and
  any order the caller hints, such as the rest of the previous Γ), kept when
  valid;
* a tighter bound than ``P(A)`` alone, still exact: ``P(A ∩ G)`` is a
  product of start successes and per-fact chain factors, so what the rest of
  an order can contribute is bounded fact by fact.  A literal the rest must
  make true (a goal, or a condition of a happening the rest must contain)
  whose probability is 0 now and cannot drift up needs an effect of an unused
  node (a *landmark*): its factor is at most the best such effect, and when
  those nodes all belong to one action, that action's start success (unless
  it is open) and conditions are needed too, recursively.  A literal the
  rest must read that may hold now (a *soft requirement*) gives at most the
  best of its probability now, drifting, and an unused effect.  Any other goal
  literal gives at most the best of drifting on its own and an effect (times
  the start's success when no other factor counts it).  Each fact and each
  start is counted once, so the product bounds every completion
  (:class:`olisipo_pgm.bounds.GoalBound`, tested on its own);
* children are expanded in decreasing ``P(A)``, so the first dive is the
  greedy order by ``P(A)`` and good incumbents come early; the STN is
  checked when a child is entered, so children cut by the bound cost no
  STN work;
* a solution found among the children raises the bound before their siblings
  are expanded;
* transposition detection: two prefixes with the same set of used nodes, the
  same deterministic state, the same open actions and the same evaluator key
  (per-fact chain states) are the same subproblem *when the temporal
  constraints of the rest do not depend on the prefix's order*.  That holds
  exactly when no unused node is tied to a used node by an edge with a finite
  upper bound (a used start whose end is pending) or by an edge pointing into
  the prefix that a later node could still satisfy: then every constraint
  from the prefix on the rest is a lower bound, which the rest satisfies by
  being scheduled late enough, so its feasibility is the same whatever the
  prefix's order.  Elsewhere (an action started in the prefix is still open)
  the STN's projection on the prefix depends on the order, and no
  transposition is claimed.  A subproblem met again with a ``P(A)`` no larger
  than when it was explored cannot improve the incumbent (its values scale
  with the prefix's ``P(A)``), so it is skipped;
* an optional budget (seconds or expanded nodes): the best order found so far
  is returned with ``optimal=False`` and ``p_bound``, the largest bound of the
  subtrees left unexplored, so that the gap to the optimum is known.

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem
>>> from olisipo_pgm.model import load_model
>>> from olisipo_pgm.planning import parse_plan_text
>>> from olisipo_pgm.partial_order import build_plan_graph, relax
>>> b = bundled("sf3/p1")
>>> problem = load_problem(*b.pddl_paths())
>>> model = load_model(b.model, problem)
>>> plan = parse_plan_text('''
... 0.0: (go_maintain_machine m1) [1.0]
... 1.01: (go_maintain_machine m2) [1.0]
... 2.02: (go_maintain_machine m3) [1.0]
... ''', problem, "sf3.plan")
>>> pif = relax(build_plan_graph(problem, plan))
>>> result = pgen(problem, model, pif)
>>> result.found, result.optimal, len(result.order)
(True, True, 6)
>>> [str(h) for h in result.order[:2]]
['start (go_maintain_machine m3)', 'end (go_maintain_machine m3)']
>>> round(result.p_success, 4) == round(exhaustive_search(problem, model, pif).p_success, 4)
True
"""

from __future__ import annotations

import gc
import math
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field, replace
from math import exp, log
from typing import NamedTuple

from .bounds import Bound
from .compiled import CompiledHappening, compile_model, drift
from .errors import InputError
from .layer_bound import default_bound
from .incumbents import Allowance, beam_order, improve_incumbent, move_improve, swap_improve
from .evaluator import (KEY_DIGITS, LOG_ZERO, MIN_NORMAL, IncrementalEvaluator, LogEvaluator, Underflow, evaluate_order,
                        log10_of_scaled)
from .model import ProbabilityModel, belief_from_state
from .partial_order import IncrementalSTN, PlanGraph, is_consistent
from .structure import NodeStructure
from .pddl import GroundProblem, Happening, HappeningKind

__all__ = ["SearchStats", "SearchResult", "SearchOptions", "SearchProgress", "PGen", "pgen", "enumerate_orders",
           "exhaustive_search"]

_START, _END, _INSTANT = 0, 1, 2
#: Expanded prefixes after which the greedy/floor incumbent is computed (a search that finishes
#: sooner never computes it: it would cost more than it saves).
LIFT_NODES = 128
#: The rounds of incumbents (:meth:`_Search.lift`): round ``r`` runs once the branch and bound has
#: expanded ``incumbent_after · LIFT_GROWTH ** r`` prefixes, or spent ``LIFT_SCHEDULE[r]`` of a
#: budget in seconds (a fifth of ``max_nodes`` for round 0), without finishing.
LIFT_SCHEDULE = (0.1, 0.3, 0.5, 0.7)
LIFT_GROWTH = 8
#: The share of what is left of a budget in seconds that a round of incumbents may take: the first
#: (which also prepares the bound) and the later ones.
LIFT_SHARE = (0.5, 0.25)
_INF = float("inf")
_MIN_NORMAL = MIN_NORMAL
_LN10 = log(10.0)


@dataclass(frozen=True, slots=True)
class SearchStats:
    """What one PGen call did.

    Attributes
    ----------
    expanded : int
        Prefixes whose children were generated.
    pruned_bound : int
        Children cut because their ``P(A)`` was at most the best solution.
    pruned_temporal : int
        Children rejected by the STN of Π^f.
    pruned_inapplicable : int
        Prefixes that are not solutions and have no applicable happening, and
        children cut as dead ends (no completion reaches the goal even in the
        delete relaxation, :meth:`PGen.dead_end`).
    solutions : int
        Solution candidates evaluated (``P(A ∩ G)`` computed), incumbents included.
    transpositions : int
        Subproblems skipped because they had been explored already.
    seconds : float
        Wall-clock time of the call.
    first_solution : float or None
        Seconds from the start of the call to the first order with a positive
        ``P(A ∩ G)`` (a hint, the greedy incumbent or the search's), None when none was found.
    incumbent : float
        ``P(A ∩ G)`` of the best incumbent the rounds of incumbents gave the
        search to prune against (0 when they found none or did not run).
    incumbent_nodes : int
        Units of work the rounds of incumbents spent (prefixes a beam extended,
        greedy steps, candidate orders evaluated): with ``expanded``, what a
        budget in nodes bounds.
    """

    expanded: int = 0
    pruned_bound: int = 0
    pruned_temporal: int = 0
    pruned_inapplicable: int = 0
    solutions: int = 0
    transpositions: int = 0
    seconds: float = 0.0
    first_solution: float | None = None
    incumbent: float = 0.0
    incumbent_nodes: int = 0

    def to_json(self) -> dict:
        return {k: getattr(self, k) for k in self.__slots__}


@dataclass(frozen=True, slots=True)
class SearchResult:
    """The best order PGen found.

    Attributes
    ----------
    order : tuple of Happening
        Γ; empty when nothing was found (see :attr:`found`) -- or when the
        goal already holds with nothing executing, which :attr:`found` tells apart.
    nodes : tuple of int
        The nodes of Π^f that make Γ, in order.
    p_success : float
        ``P(A ∩ G)`` of Γ (0 when nothing was found).
    p_actions : float
        ``P(A)`` of Γ (0 when nothing was found).
    optimal : bool
        Whether Γ is proven optimal (the search finished within its budget).
        With nothing found and ``optimal`` true, no valid order has a positive value.
    stats : SearchStats
    p_bound : float or None
        An upper bound on the optimal ``P(A ∩ G)``: ``p_success`` when proven
        optimal, otherwise the largest bound of the subtrees the budget left
        unexplored (None when not computed, e.g. by the exhaustive search).
    log10_p_success, log10_p_actions, log10_p_bound : float or None
        ``log10`` of the three, set when the search ran in log space because
        values fell below the smallest float (the plain floats are then 0 or
        subnormal); ``-inf`` for 0.  None otherwise.
    """

    order: tuple[Happening, ...]
    nodes: tuple[int, ...]
    p_success: float
    p_actions: float
    optimal: bool
    stats: SearchStats = field(default_factory=SearchStats)
    p_bound: float | None = None
    log10_p_success: float | None = None
    log10_p_actions: float | None = None
    log10_p_bound: float | None = None

    @property
    def gap(self) -> float:
        """``p_bound - p_success``: how much better than Γ the optimum may be (0 when proven)."""
        return 0.0 if self.p_bound is None else max(0.0, self.p_bound - self.p_success)

    @property
    def found(self) -> bool:
        """Whether a solution with a positive ``P(A ∩ G)`` was found (perhaps below the smallest float)."""
        return self.p_success > 0.0 or (self.log10_p_success is not None and self.log10_p_success > -_INF)

    def to_json(self) -> dict:
        """The JSON form printed by ``olisipo search --json``.

        A probability below the smallest normal float is ``null``, with its
        ``log10_*`` beside it (which a search in log space always gives).
        """
        out = {"order": [str(h) for h in self.order], "nodes": list(self.nodes),
               "p_success": self.p_success, "p_actions": self.p_actions, "optimal": self.optimal,
               "found": self.found, "p_bound": self.p_bound, "stats": self.stats.to_json()}
        for name in ("p_success", "p_actions", "p_bound"):
            lg = getattr(self, "log10_" + name)
            if lg is not None:
                out["log10_" + name] = lg if lg > -_INF else None
                if lg > -_INF and out[name] < MIN_NORMAL:
                    out[name] = None
        return out


class _Budget(Exception):
    """Raised inside the search when the budget is spent.

    ``fresh`` is true while the exception has only left the frame that raised
    it (that prefix is wholly unexplored, so its parent's bound for it stands
    in the frontier); the frames above see it false (the frame below has put
    the bounds of what it left unexplored in the frontier).
    """

    def __init__(self) -> None:
        super().__init__()
        self.fresh = True


class _Node(NamedTuple):
    """One node of Π^f as the child loop reads it (masks over fact indices, one action bit)."""

    index: int
    kind: int               #: _START, _END or _INSTANT
    action_bit: int
    cond_pos: int
    cond_neg: int
    keep: int               #: ``~delete``: the deterministic successor is ``(s & keep) | add``
    add: int
    success: float          #: the factor it adds to P(A): its start success, 1 for an end
    compiled: CompiledHappening


class _Child(NamedTuple):
    """An applicable child of a (state, open, used) triple (cached: nothing depends on the observation)."""

    node: int
    success: float
    compiled: CompiledHappening
    state: int
    open: int
    used: int
    solution: bool          #: the goal holds in ``state`` and nothing is open
    remaining: int          #: nodes left unused
    bound_key: tuple[int, int, int]   #: ``(used, open, state)``, the goal bound's cache key


class _Candidate(NamedTuple):
    """A child that survived the bound, to be descended into in decreasing ``P(A)``."""

    neg_p: float            #: ``-P(A)``: sorting the tuples puts the largest first (then by node)
    node: int
    state: int
    open: int
    solution: bool
    bound: float            #: ``P(A) · goal bound`` of the child


@dataclass(frozen=True, slots=True)
class SearchProgress:
    """What :meth:`PGen.search` has done so far (:meth:`PGen.progress`): for a progress bar, not a result.

    Attributes
    ----------
    expanded, work, solutions : int
        Prefixes expanded, units of the incumbents' work, solutions evaluated.
    p_incumbent : float or None
        The best ``P(A ∩ G)`` known so far (a solution's or an incumbent's);
        None before any, and in the log-space pass (``log_space``).
    log_space : bool
        Whether the search restarted in log space (docs/MODEL.md section 9).
    seconds : float
        Since the search started.
    budget : float or None
        Its budget in seconds; ``max_nodes`` its budget in nodes (``expanded + work``).
    """

    expanded: int
    work: int
    solutions: int
    p_incumbent: float | None
    log_space: bool
    seconds: float
    budget: float | None
    max_nodes: int | None


class _Counters:
    """The running counts of one search (what becomes its :class:`SearchStats`)."""

    __slots__ = ("expanded", "pruned_bound", "pruned_temporal", "pruned_inapplicable", "solutions",
                 "transpositions", "incumbent", "work")

    def __init__(self) -> None:
        self.expanded = self.pruned_bound = self.pruned_temporal = self.pruned_inapplicable = 0
        self.solutions = self.transpositions = self.work = 0
        self.incumbent = 0.0

    def stats(self, seconds: float, first_solution: float | None = None) -> SearchStats:
        return SearchStats(self.expanded, self.pruned_bound, self.pruned_temporal, self.pruned_inapplicable,
                           self.solutions, self.transpositions, seconds, first_solution, self.incumbent,
                           self.work)


def _log_space_goal_factor(factor):
    """The goal bound for the search in log space: a factor below the smallest float becomes 1.

    A subnormal factor has lost bits (it may be below the true bound) and
    :data:`~olisipo_pgm.bounds.SMALLEST` stands for an underflowed product:
    neither bounds reliably, and 1 always does.  0 (a literal that can never
    hold) and normal factors are kept.
    """
    def log_space_factor(key, remaining: int, layer: int) -> float:
        x = factor(key, remaining, layer)
        return x if x >= _MIN_NORMAL or x == 0.0 else 1.0

    return log_space_factor


class _Incumbent:
    """The best solution so far: ``P(A ∩ G)``, ``P(A)`` and its nodes, and the pruning threshold.

    Values start from ``zero``: 0.0, or ``LOG_ZERO`` in the search in log space.

    ``p`` is what the search prunes against (``bound <= p``); it is the value
    ``ps`` of the recorded solution ``nodes``, or just below a strict lower
    bound ``L`` from an order the search has not recorded (see
    :func:`_raise_floor`): then ``p = nextafter(L, 0)`` and ``ps < L``.
    """

    __slots__ = ("p", "ps", "pa", "nodes")

    def __init__(self, zero: float = 0.0) -> None:
        self.p = zero
        self.ps = zero
        self.pa = zero
        self.nodes: tuple[int, ...] | None = None


class _Transpositions:
    """The transposition table of one search and the switch that turns it off when it does not pay."""

    __slots__ = ("table", "met", "enabled", "tries")

    def __init__(self, enabled: bool) -> None:
        self.table: dict[tuple, object] = {}   # merge key -> the best value explored, or the timed entries
        self.met: set[tuple] = set()          # (used, state, open) met before: only then is a key built
        self.enabled = enabled
        self.tries = 0


@dataclass(frozen=True, slots=True)
class SearchOptions:
    """How one PGen call searches (every field has the default :meth:`PGen.search` uses).

    Attributes
    ----------
    budget : float or None
        Seconds; when spent, the best order so far is returned with ``optimal=False``.
        While it runs, Python's cyclic garbage collector is paused (and resumed on
        return, as it was), so that a collection cannot overrun the budget.
    max_nodes : int or None
        A budget in expanded prefixes, likewise (deterministic: the same answer on
        any machine).
    hints : tuple of tuples of int, or None
        Node orders tried first as incumbents (kept only when valid; they win ties).
        None means the plan's own order, ``graph.nodes()``.
    floors : tuple of tuples of int, or None
        Node orders whose value, when valid, is used as a strict lower bound only,
        so that, unlike ``hints``, they never change the result of a completed
        search (the executor passes the suffixes of the previous Γ: a warm start).
    transpositions : bool
        Whether to merge prefixes the future cannot tell apart (exact; off only to
        measure it).
    goal_bound : bool
        Whether to prune with the bound on top of ``P(A)`` (exact; off only to
        measure it, or to run the paper's bound alone).
    incumbent : bool
        Whether to build a greedy, locally improved order and prune against its
        value (:mod:`olisipo_pgm.incumbents`).  A completed search returns the
        same result either way; with a spent budget, that order is returned when
        the search recorded nothing better.
    incumbent_after : int
        The incumbent and the floors are computed once the branch and bound has
        expanded this many prefixes (or a fifth of ``budget`` or ``max_nodes``)
        without finishing; 1 computes them at the root.
    """

    budget: float | None = None
    max_nodes: int | None = None
    hints: tuple[tuple[int, ...], ...] | None = None
    floors: tuple[tuple[int, ...], ...] | None = None
    transpositions: bool = True
    goal_bound: bool = True
    incumbent: bool = True
    incumbent_after: int = LIFT_NODES

    def __post_init__(self) -> None:
        for name in ("hints", "floors"):
            orders = getattr(self, name)
            if orders is not None and not isinstance(orders, tuple):
                object.__setattr__(self, name, tuple(tuple(order) for order in orders))
            elif orders is not None:
                object.__setattr__(self, name, tuple(order if isinstance(order, tuple) else tuple(order)
                                                     for order in orders))


#: Merged states kept per key when their projections of the STN may differ (the highest values stay).
MERGE_ENTRIES = 16
_UNSET = object()   # a projection not computed yet


def _entry_value(entry: list) -> float:
    return entry[0]


class _Later:
    """The graph nodes not used by a prefix, as a container (``node in later``) for the STN."""

    __slots__ = ("position", "used")

    def __init__(self, position: dict[int, int], used: int):
        self.position, self.used = position, used

    def __contains__(self, node: int) -> bool:
        k = self.position.get(node)
        return k is not None and not self.used >> k & 1


class PGen:
    """Branch and bound over one Π^f, precomputed once and searched from many observations.

    Parameters
    ----------
    problem : GroundProblem
    model : ProbabilityModel
    graph : PlanGraph
        Π^f (a non-relaxed Π works too; its causal edges then constrain the orders).
    bound : callable, optional
        A bound factory ``bound(cm, happenings, action_bits) -> Bound``
        (:class:`olisipo_pgm.bounds.Bound`: an object whose ``bind(chains)``
        returns ``factor((used, open, state), remaining, layer)``), as pyperplan
        passes a heuristic into its search.  The default is
        :class:`olisipo_pgm.bounds.GoalBound`.

    Notes
    -----
    The happenings' conditions, effects and over-all conditions come from the
    compiled model (:func:`olisipo_pgm.compiled.compile_model`) as integer bit
    masks, so that the applicability test of a happening is a few integer
    operations.  Two caches, kept across searches, make the hot loop cheaper
    without changing any decision: the applicable children of a (state, open
    actions, used nodes) triple, and the bound's own (for
    :class:`~olisipo_pgm.bounds.GoalBound`, its landmark part per such triple
    together with the ``P(f = v) == 0`` tests it depended on, re-run on every
    reuse).  Many orders of the same happenings reach the same triple, so on
    the robot-delivery problems nearly every call is answered from them.

    A ``PGen`` reuses one STN: do not call :meth:`search` re-entrantly (or from
    two threads at once).
    """

    def __init__(self, problem: GroundProblem, model: ProbabilityModel, graph: PlanGraph,
                 bound: Callable[..., Bound] | None = None):
        self.problem = problem
        self.model = model
        self.graph = graph
        self.cm = cm = compile_model(problem, model)
        self.node_ids: tuple[int, ...] = tuple(graph.nodes())
        self.happenings: tuple[Happening, ...] = tuple(graph.happening(n) for n in self.node_ids)
        self.action_bits: dict[str, int] = {}
        for h in self.happenings:
            self._bit_of(h.action)
        nodes = []
        for k, h in enumerate(self.happenings):
            c = cm.happening(h)
            kind = _START if h.kind is HappeningKind.START else _END if h.kind is HappeningKind.END else _INSTANT
            nodes.append(_Node(k, kind, self.action_bits[h.action], c.cond_pos, c.cond_neg, ~c.delete, c.add,
                               c.success, c))
        #: the node records, by node index (the position of the node in ``graph.nodes()``)
        self.nodes: tuple[_Node, ...] = tuple(nodes)
        self._node_tuples = tuple(tuple(n) for n in nodes)   # for the hot loops (see _Search.branch_and_bound)
        self._inv_cache: dict[int, tuple[int, int]] = {0: (0, 0)}
        self._couple = self._coupling()
        #: node of Π^f -> node index
        self.position = {n: k for k, n in enumerate(self.node_ids)}
        self.stn = IncrementalSTN(graph)
        self._stn_aside: IncrementalSTN | None = None   # the incumbent's, built when first needed
        self._stn_merge: IncrementalSTN | None = None   # stored merged states' projections
        self.bound = (default_bound if bound is None else bound)(cm, self.happenings, self.action_bits)
        # applicable children per (state, open, used): static data, so kept across searches
        self._children_cache: dict[tuple[int, int, int], tuple[_Child, ...]] = {}
        self._merge_setup()
        self._live: _Search | None = None   # the pass under way, for progress() (read only)

    # the names the tests and older callers use
    @property
    def _nodes(self) -> tuple[_Node, ...]:
        return self.nodes

    def _step(self, k: int, s: int, o: int) -> tuple[int, int] | None:
        return self.step(k, s, o)

    def _applicable_children(self, s: int, o: int, used: int) -> tuple[_Child, ...]:
        return self.children(s, o, used)

    # -- precomputation -----------------------------------------------------------------------

    def _bit_of(self, action: str) -> int:
        bit = self.action_bits.get(action)
        if bit is None:
            bit = 1 << len(self.action_bits)
            self.action_bits[action] = bit
        return bit

    def _invariants(self, open_mask: int) -> tuple[int, int]:
        """Combined over-all masks of the open actions (cached by open set)."""
        got = self._inv_cache.get(open_mask)
        if got is None:
            p = n = 0
            for name, bit in self.action_bits.items():
                if open_mask & bit:
                    ip, ineg = self.cm.invariant_masks(name)
                    p |= ip
                    n |= ineg
            got = (p, n)
            self._inv_cache[open_mask] = got
        return got

    def _coupling(self) -> tuple[int, ...]:
        """For each node, the nodes whose relative schedule with it may depend on a prefix's order.

        Node ``u`` (used) and node ``v`` (unused, so scheduled after every used node)
        are coupled by an edge ``u -> v`` with a finite upper bound, or by an edge
        ``v -> u`` whose bounds admit ``t(u) - t(v) <= 0`` (otherwise ``v`` can never
        follow ``u``, whatever the prefix's order).  The relation is kept symmetric.
        """
        pos = {n: k for k, n in enumerate(self.node_ids)}
        couple = [0] * len(self.node_ids)
        for a, b, data in self.graph.graph.edges(data=True):
            if a not in pos or b not in pos:
                continue
            lower = float(data.get("lower", 0.0))
            upper = float(data.get("upper", _INF))
            strict = bool(data.get("strict", False))
            # a used and b unused: coupled when the upper bound is finite.
            # b used and a unused: t(b) - t(a) <= 0 must be admitted by (lower, upper).
            reverse_possible = lower < 0 or (lower == 0 and not strict)
            if upper != _INF or reverse_possible:
                ka, kb = pos[a], pos[b]
                couple[ka] |= 1 << kb
                couple[kb] |= 1 << ka
        return tuple(couple)

    # -- the parts of the search ---------------------------------------------------------------

    def _start_masks(self, state: frozenset[str], executing: frozenset[str]) -> tuple[int, int]:
        fidx = self.problem.fact_index
        s = 0
        for f in state:
            i = fidx.get(f)
            if i is None:
                raise InputError(f"unknown fact {f} in the observed state")
            s |= 1 << i
        o = 0
        for a in executing:
            if a not in self.problem.actions:
                raise InputError(f"unknown executing action {a}")
            o |= self._bit_of(a)
        return s, o

    def step(self, k: int, s: int, o: int) -> tuple[int, int] | None:
        """Deterministic successor (state, open) of node ``k``, or None when not applicable."""
        _, kd, a, c, cn, keep, ad, _, _ = self.nodes[k]
        if kd == _START:
            if o & a:
                return None
            no = o | a
        elif kd == _END:
            if not o & a:
                return None
            no = o & ~a
        else:
            no = o
        if s & c != c or s & cn:
            return None
        ns = (s & keep) | ad
        if no:
            ip, ineg = self._inv_cache.get(no) or self._invariants(no)
            if ns & ip != ip or ns & ineg:
                return None
        return ns, no

    def children(self, s: int, o: int, used: int) -> tuple[_Child, ...]:
        """The applicable children of a prefix in node order, computed once per (state, open, used).

        The applicability test is :meth:`step`, written out (this runs once per triple, but
        on a cold cache for nearly every expansion).
        """
        key = (s, o, used)
        got = self._children_cache.get(key)
        if got is not None:
            return got
        inv_cache, invariants = self._inv_cache, self._invariants
        gpos, gneg = self.cm.goal_pos, self.cm.goal_neg
        n_nodes = len(self.nodes)
        kids = []
        for k, kd, a, c, cn, keep, ad, succ, comp in self._node_tuples:
            if used >> k & 1:
                continue
            if kd == _START:
                if o & a:
                    continue
                no = o | a
            elif kd == _END:
                if not o & a:
                    continue
                no = o & ~a
            else:
                no = o
            if s & c != c or s & cn:
                continue
            ns = (s & keep) | ad
            if no:
                ip, ineg = inv_cache.get(no) or invariants(no)
                if ns & ip != ip or ns & ineg:
                    continue
            nused = used | (1 << k)
            # a _Child, as an exact tuple (see _Search.branch_and_bound)
            kids.append((k, succ, comp, ns, no, nused, ns & gpos == gpos and not ns & gneg and not no,
                         n_nodes - nused.bit_count(), (nused, no, ns)))
        got = tuple(kids)
        if len(self._children_cache) >= 1 << 18:
            self._children_cache.clear()   # bounded memory; only speed depends on the cache
        self._children_cache[key] = got
        return got

    def order_independent(self, used: int) -> bool:
        """Whether the rest's temporal feasibility is independent of the prefix's order (transpositions)."""
        couple = self._couple
        u = used
        while u:
            low = u & -u
            if couple[low.bit_length() - 1] & ~used:
                return False
            u ^= low
        return True

    def aside_stn(self) -> IncrementalSTN:
        """A second STN of Π^f, for the incumbent computed while the search's STN holds a prefix."""
        if self._stn_aside is None:
            self._stn_aside = IncrementalSTN(self.graph)
        return self._stn_aside

    # -- merging prefixes the future cannot tell apart (docs/MODEL.md section 9.5) ------------------

    def _merge_setup(self) -> None:
        """The node structure the merging and the dead-end test read (:class:`NodeStructure`)."""
        cm = self.cm
        self.structure = NodeStructure(cm, self.happenings, self.action_bits)
        self.dead_end = self.structure.dead_end
        self.fixed_length = self.structure.fixed_length
        self.fact_classes = self.structure.fact_classes
        #: per goal fact, ``(value, π, λ)`` (value None: the goal requires both values)
        self._goal_chain = {f: (v, cm.pi[f], cm.lam[f]) for f, v in cm.goal}

    def merge_key(self, used: int, o: int, s: int, ev, p):
        """The merged state of the prefix held by ``ev`` and the value it is compared by.

        Returns ``(key, value, timed)``: two prefixes with equal keys -- and,
        when ``timed``, equal :meth:`projection` -- have the same completions,
        and every completion's ``P(A ∩ G)`` is the prefix's ``value`` times the
        same factor; so a prefix whose value is at most that of an explored
        prefix with its key cannot hold a better order.  The key is the used
        nodes, the open actions and the deterministic state, and the beliefs of
        the live facts now (rounded to ``KEY_DIGITS`` digits); ``timed`` says
        whether a constraint may tie what follows to the prefix's schedule
        (not :meth:`order_independent`), so that the STN's projection must
        match too (computed only when a comparison needs it: it costs
        shortest paths).
        ``value`` is ``p`` (the prefix's ``P(A)``) times, when every completion
        has the same length, each folded goal fact's probability of holding
        at the last layer (else the folded facts join the key).
        """
        live, folded = self.fact_classes(used)
        remaining = len(self.nodes) - used.bit_count()
        if folded and not self.fixed_length(used, o, s):
            live |= folded
            folded = 0
        q, lastl, hold_t, hold_f = ev.chain_state()
        pi, lam = self.cm.pi, self.cm.lam
        layer = ev.layer
        beliefs = []
        m = live
        while m:
            low = m & -m
            f = low.bit_length() - 1
            k = layer - lastl[f]
            qf = q[f] if k <= 0 or hold_t[f] or hold_f[f] else drift(q[f], k, pi[f], lam[f])
            beliefs.append(round(qf, KEY_DIGITS))
            m ^= low
        value = p
        m = folded
        while m:
            low = m & -m
            f = low.bit_length() - 1
            v, pif, lamf = self._goal_chain[f]
            k = layer - lastl[f]
            qf = q[f] if hold_t[f] or hold_f[f] else drift(q[f], k + remaining, pif, lamf)
            if v is None:
                value = value * 0.0
            else:
                value = value * (qf if v else 1.0 - qf)
            m ^= low
        return (used, o, s, tuple(beliefs)), value, not self.order_independent(used)

    def projection(self, used: int, stn: IncrementalSTN | None = None, prefix: Sequence[int] = ()):
        """The temporal part of a merged state: what of the prefix can constrain the unused nodes.

        :meth:`olisipo_pgm.partial_order.IncrementalSTN.future_projection` of
        ``stn`` (which holds the prefix) with the nodes not in ``used`` to
        follow; without ``stn``, of the prefix ``prefix`` (node indices) pushed
        on an STN of PGen's own, for a merged state stored earlier.
        """
        later = _Later(self.position, used)
        if stn is not None:
            return stn.future_projection(later)
        if self._stn_merge is None:
            self._stn_merge = IncrementalSTN(self.graph)
        own = self._stn_merge
        pushed = 0
        try:
            for k in prefix:
                if not own.push(self.node_ids[k]):   # it was consistent when it was stored
                    raise AssertionError("a stored prefix is no longer consistent")
                pushed += 1
            return own.future_projection(later)
        finally:
            for _ in range(pushed):
                own.pop()

    # -- the search ---------------------------------------------------------------------------

    def search(self, state: Iterable[str] | None = None, executing: Iterable[str] = (),
               options: SearchOptions | None = None, **overrides) -> SearchResult:
        """Return the best order of Π^f's happenings from ``state`` with ``executing`` open.

        Parameters
        ----------
        state : iterable of str, optional
            The observed state (its true facts): the layer-0 belief is that state,
            with certainty.  ``None`` means ``:init`` with the model's layer-0
            belief (a probability file's ``initial`` section over ``:init``, as
            :func:`olisipo_pgm.evaluator.evaluate_order` uses it); the
            deterministic semantics start from ``:init`` either way.
        executing : iterable of str
            Actions executing at the observation.
        options : SearchOptions, optional
            How to search (the defaults of :class:`SearchOptions` otherwise).
        **overrides
            Fields of :class:`SearchOptions` to set for this call
            (``budget=2``, ``max_nodes=10_000``, ``hints=...``).

        Returns
        -------
        SearchResult

        Raises
        ------
        InputError
            If the state names an unknown fact or ``executing`` an unknown action.
        TypeError
            If an override is not a field of :class:`SearchOptions`.

        Notes
        -----
        A first pass compares plain floats.  Should a prefix's ``P(A)`` or a
        solution's ``P(A ∩ G)`` fall below the smallest normal float before an
        incumbent at least that large is held, the plain comparisons stop being
        exact (two values that underflow to 0 tie), and the search starts again
        in log space (:class:`olisipo_pgm.evaluator.LogEvaluator`) within what is
        left of the budget; the result then carries ``log10_*`` values
        (docs/MODEL.md section 9).  Otherwise every number and decision is the
        plain pass's.
        """
        opts = options if options is not None else SearchOptions()
        if overrides:
            opts = replace(opts, **overrides)
        t0 = time.perf_counter()
        # A budget in seconds bounds wall time: the cyclic collector, which can pause for a tenth
        # of a second on a large heap, waits until the call returns (the search's own garbage is
        # freed by reference counting; its few cycles are collected afterwards).
        pause_gc = opts.budget is not None and gc.isenabled()
        if pause_gc:
            gc.disable()
        try:
            return self._passes(state, executing, opts, t0)
        finally:
            if pause_gc:
                gc.enable()

    def _passes(self, state, executing, opts: SearchOptions, t0: float) -> SearchResult:
        """:meth:`search` without the collector's pause: the guarded plain pass, then log space if needed."""
        counts = _Counters()   # shared by both passes: max_nodes and the stats count them together
        try:
            try:
                self._live = _Search(self, state, executing, opts, t0, counts, log_space=False)
                return self._live.run()
            except Underflow:
                while len(self.stn):   # the pass stopped wherever the value fell
                    self.stn.pop()
            self._live = _Search(self, state, executing, opts, t0, counts, log_space=True)
            return self._live.run()
        finally:
            self._live = None

    def progress(self) -> SearchProgress | None:
        """A snapshot of the search under way (None between searches), for a progress display.

        Safe to call from another thread while :meth:`search` runs: it only reads
        the running counts, so the search's decisions are the same whether anyone
        looks or not.
        """
        live = self._live
        if live is None:
            return None
        counts, inc, lifted = live.counts, live.inc, live.lifted
        best = None
        if not live.log_space:
            best = max(inc.ps, lifted[0] if lifted is not None else 0.0)
            best = best if best > 0.0 or counts.solutions else None
        return SearchProgress(counts.expanded, counts.work, counts.solutions, best, live.log_space,
                              time.perf_counter() - live.t0, live.opts.budget, live.opts.max_nodes)


class _Search:
    """The state of one pass of one :meth:`PGen.search` call: plain floats (guarded) or log space.

    Holds the evaluator, the incumbent, the counts, the transposition table, the
    frontier a spent budget leaves and the current prefix; :meth:`run` returns
    the pass's :class:`SearchResult`.  The pass uses its PGen's STN, which it
    leaves empty.
    """

    __slots__ = ("pgen", "opts", "t0", "counts", "log_space", "belief", "executing", "s0", "o0", "ev", "stn",
                 "inc", "tt", "frontier", "prefix", "first_solution", "deadline", "lifted")

    def __init__(self, pgen: PGen, state, executing, opts: SearchOptions, t0: float, counts: _Counters,
                 log_space: bool):
        self.pgen = pgen
        self.opts = opts
        self.t0 = t0
        self.counts = counts
        self.log_space = log_space
        problem = pgen.problem
        if state is None:
            state_set, self.belief = problem.init, None
        else:
            state_set = frozenset(state)
            self.belief = belief_from_state(state_set, problem.facts)
        self.executing = ex = frozenset(executing)
        self.s0, self.o0 = pgen._start_masks(state_set, ex)
        if log_space:
            self.ev = LogEvaluator(problem, pgen.model, belief=self.belief, executing=ex)
        else:
            self.ev = IncrementalEvaluator(problem, pgen.model, belief=self.belief, executing=ex, guard=True)
        self.stn = pgen.stn   # built once per graph; every search leaves it empty
        self.inc = _Incumbent(LOG_ZERO if log_space else 0.0)
        self.tt = _Transpositions(bool(opts.transpositions))
        self.frontier: list[float] = []   # bounds of the subtrees a spent budget left unexplored
        self.prefix: list[int] = []
        self.first_solution: float | None = None   # seconds to the first solution
        self.deadline = None if opts.budget is None else t0 + float(opts.budget)
        self.lifted: tuple[float, float, tuple[int, ...]] | None = None   # the incumbent, once computed

    def solution(self, pa: float) -> None:
        """Evaluate the prefix as a solution (its P(A) is ``pa``) and keep it if it is the best."""
        self.counts.solutions += 1
        ev, inc = self.ev, self.inc
        ps = ev.p_success()
        if ps > inc.p:
            inc.p, inc.ps, inc.pa, inc.nodes = ps, ps, pa, tuple(self.prefix)
            if not self.log_space and ps >= MIN_NORMAL:
                ev.guard = False   # what falls below the smallest float now falls below the incumbent
            if self.first_solution is None:
                self.first_solution = time.perf_counter() - self.t0

    def lift(self, rnd: int) -> None:
        """Compute incumbent ``rnd`` aside and prune against it from now on (see :func:`_raise_floor`).

        Called by the branch and bound at fixed points of a search that has not
        finished (:data:`LIFT_SCHEDULE`): searches that finish quickly (nearly
        every search of the paper's configurations) pay nothing for it.  Round 0
        prepares the bound (``bound.prepare``, if it has one: the layer prices),
        and tries the floors and the greedy order; every round then runs a beam
        search of width ``8 · 4^r`` (:func:`olisipo_pgm.incumbents.beam_order`) and
        improves the best order known by adjacent swaps and block moves.  A round
        takes at most :data:`LIFT_SHARE` of what is left of a budget in seconds,
        and at most what is left of a budget in nodes (its units of work count
        in ``SearchStats.incumbent_nodes``; round 0 may always take one greedy
        descent, a unit per node of Π^f, so that a budget in nodes bounds the
        work by ``max_nodes`` plus the number of nodes).  It runs on its own evaluator and
        STN, since the search's are in the middle of a prefix.
        """
        opts = self.opts
        # a round takes at most a share of what is left of a budget in seconds (LIFT_SHARE)
        now = time.perf_counter()
        deadline = None
        if self.deadline is not None:
            deadline = min(self.deadline, now + LIFT_SHARE[min(rnd, 1)] * (self.deadline - now))
        # and at most what is left of a budget in nodes -- but round 0 may always take one greedy
        # descent (a step per node), so that a budgeted search has an answer whenever it finds one
        cap = opts.max_nodes
        counts = self.counts
        left = None if cap is None else max(0, int(cap) - counts.expanded - counts.work)
        if left is not None and rnd == 0:
            left = max(left, len(self.pgen.nodes))
        allowance = Allowance(left)
        try:
            self._lift(rnd, deadline, allowance)
        finally:
            counts.work += allowance.spent

    def _lift(self, rnd: int, deadline: float | None, allowance: Allowance) -> None:
        """:meth:`lift`'s round within ``deadline`` and ``allowance``."""
        pgen, opts, inc = self.pgen, self.opts, self.inc
        aside = IncrementalEvaluator(pgen.problem, pgen.model, belief=self.belief, executing=self.executing)
        factor = pgen.bound.bind(aside.chain_state(), root=(0, self.o0, self.s0)) if opts.goal_bound else None
        stn = pgen.aside_stn()
        known = self.lifted if self.lifted is not None and self.lifted[0] > inc.ps else (inc.ps, inc.pa, inc.nodes)
        got = None
        if rnd == 0:
            # the search did not end at once: a bound worth preparing (the layer prices) is prepared now
            prepare = getattr(pgen.bound, "prepare", None)
            if opts.goal_bound and prepare is not None:
                prepare(aside.chain_state(), (0, self.o0, self.s0), deadline)
            # the floors and the greedy order, improved by swaps (the floors alone without `incumbent`)
            got = improve_incumbent(pgen, aside, stn, self.s0, self.o0, factor, known, deadline,
                                    opts.incumbent, () if opts.floors is None else opts.floors, allowance)
        if opts.incumbent:
            best = got if got is not None and got[0] > known[0] else known
            guide = getattr(pgen.bound, "guide", None)
            if opts.goal_bound and guide is not None:
                factor = guide(aside.chain_state(), (0, self.o0, self.s0))
            found = beam_order(pgen, aside, stn, self.s0, self.o0, factor, best[0], deadline, 8 * 4 ** rnd,
                               allowance)
            if found is not None:
                best = swap_improve(pgen, aside, stn, self.s0, self.o0, found, deadline, allowance=allowance)
            if best[2] is not None and best[0] > 0.0:
                best = move_improve(pgen, aside, stn, self.s0, self.o0, best, deadline, allowance=allowance)
                if best[0] > known[0]:
                    got = best
        if got is not None and got[0] > known[0]:
            self.lifted = got
            self.counts.incumbent = got[0]
            if self.first_solution is None:
                self.first_solution = time.perf_counter() - self.t0
            _raise_floor(inc, got[0])
            if got[0] >= MIN_NORMAL:
                self.ev.guard = False   # as after a solution: what falls below it is pruned anyway

    def try_hints(self) -> None:
        """Incumbents from cheap orders (the plan's own order by default), kept when valid.

        The first hint is always tried (it costs one pass over the order); raises
        :class:`_Budget` when the deadline passes before a later one.
        """
        pgen = self.pgen
        node_ids, haps, stn, ev, prefix = pgen.node_ids, pgen.happenings, self.stn, self.ev, self.prefix
        gpos, gneg = pgen.cm.goal_pos, pgen.cm.goal_neg
        pos = pgen.position
        hints = self.opts.hints
        inc = self.inc
        deadline = self.deadline
        for i, hint in enumerate((node_ids,) if hints is None else hints):
            if i and deadline is not None and time.perf_counter() > deadline:
                raise _Budget
            ks = [pos.get(n) for n in hint]
            if None in ks or len(set(ks)) != len(ks):
                continue
            s, o, depth, pa = self.s0, self.o0, 0, ev.p_actions
            for k in ks:
                nxt = pgen.step(k, s, o)
                if nxt is None or not stn.push(node_ids[k]):
                    break
                pa = ev.push(haps[k])
                prefix.append(k)
                depth += 1
                s, o = nxt
                if pa <= inc.p:
                    break
            else:
                if s & gpos == gpos and not s & gneg and not o:
                    self.solution(pa)
            for _ in range(depth):
                ev.pop()
                stn.pop()
            prefix.clear()

    def run(self) -> SearchResult:
        """Run the pass: the empty order, the hints, then the branch and bound; return its result."""
        pgen, opts, ev, inc, counts = self.pgen, self.opts, self.ev, self.inc, self.counts
        gpos, gneg = pgen.cm.goal_pos, pgen.cm.goal_neg
        s0, o0 = self.s0, self.o0
        # The empty order: the goal already holds with nothing open.
        if s0 & gpos == gpos and not s0 & gneg and not o0:
            self.solution(ev.p_actions)
        optimal = True
        started = False   # whether the branch and bound runs (it records the root's bound if cut there)
        try:
            self.try_hints()
            goal_factor = pgen.bound.bind(ev.chain_state(), root=(0, self.o0, self.s0)) if opts.goal_bound else None
            if self.log_space and goal_factor is not None:
                goal_factor = _log_space_goal_factor(goal_factor)
            started = True
            # the floors are plain floats: none in log space (pruning only)
            lift = self.lift if (opts.incumbent or opts.floors) and not self.log_space else None
            self.branch_and_bound(goal_factor, lift)
        except _Budget:
            optimal = False
            if not started:   # cut among the hints: the root is unexplored, bounded by its P(A)
                self.frontier.append(ev.p_actions)
        finally:
            stn = self.stn
            while len(stn):
                stn.pop()
        stats = counts.stats(time.perf_counter() - self.t0, self.first_solution)
        if self.log_space:   # no floors in log space (see lift): the incumbent is the recorded solution
            p_bound = inc.p if optimal else max([inc.p, *self.frontier])
            return self._log_space_result(inc.nodes, optimal, stats, p_bound)
        floor = self.lifted
        if floor is not None and floor[0] > inc.ps:
            # Only when the budget ended the search before it recorded an order as good as the
            # incumbent: a completed search records one at least as good (see _raise_floor; the
            # tests check that the results with and without the incumbent are the same).
            best_p, best_pa, best_nodes = floor
        else:
            best_p, best_pa, best_nodes = inc.ps, inc.pa, inc.nodes
        p_bound = best_p if optimal else max([best_p, *self.frontier])
        if best_nodes is None:
            return SearchResult((), (), 0.0, 0.0, optimal, stats, p_bound)
        node_ids, haps = pgen.node_ids, pgen.happenings
        return SearchResult(tuple(haps[k] for k in best_nodes), tuple(node_ids[k] for k in best_nodes),
                            best_p, best_pa, optimal, stats, p_bound)

    def _log_space_result(self, nodes: tuple[int, ...] | None, optimal: bool, stats: SearchStats,
                          log_bound: float) -> SearchResult:
        """The result of a pass in log space: Γ replayed on the scaled evaluator, values and their log10."""
        pgen = self.pgen
        log10_bound = log_bound / _LN10
        if nodes is None:
            return SearchResult((), (), 0.0, 0.0, optimal, stats, exp(log_bound), log10_p_bound=log10_bound)
        ev = IncrementalEvaluator(pgen.problem, pgen.model, belief=self.belief, executing=self.executing)
        for k in nodes:
            ev.push_compiled(pgen.nodes[k].compiled)
        log10_ps = log10_of_scaled(*ev.scaled_p_success())
        p_success = ev.p_success()
        p_bound, log10_bound = (p_success, log10_ps) if optimal else (exp(log_bound), log10_bound)
        return SearchResult(tuple(pgen.happenings[k] for k in nodes), tuple(pgen.node_ids[k] for k in nodes),
                            p_success, ev.p_actions, optimal, stats, p_bound, log10_p_success=log10_ps,
                            log10_p_actions=log10_of_scaled(*ev.scaled_p_actions), log10_p_bound=log10_bound)

    def branch_and_bound(self, goal_factor, lift) -> None:
        """The depth-first branch and bound from the root; raises :class:`_Budget` when the budget is spent.

        The hot loop.  ``dfs`` is a closure over local bindings of everything it reads
        (the evaluator's and the STN's methods, the caches, the goal bound's closure):
        local and closure-cell reads are the cheapest Python has, and measured faster than
        the same loop as a method reading attributes.  Records (:class:`_Child`,
        :class:`_Candidate`) are built and read as exact tuples: CPython's fast paths
        for unpacking apply to exact tuples only, not to NamedTuple instances (about 10%
        of a search, measured on generated factory problems).  The incumbent's value is copied into
        the local ``best_p`` and refreshed whenever it may have changed (after a solution and
        after a recursive call), and the bound and STN prune counts are kept in per-frame
        locals that a ``finally`` adds to ``counts`` -- so no ``nonlocal`` is needed and the
        decisions are exactly those of reading the shared values every time.
        """
        pgen, ev, counts, inc, tt = self.pgen, self.ev, self.counts, self.inc, self.tt
        frontier, prefix, solution = self.frontier, self.prefix, self.solution
        deadline = self.deadline
        stn = self.stn
        node_ids = pgen.node_ids
        n_nodes = len(node_ids)
        compiled = tuple(node.compiled for node in pgen.nodes)
        ev_pushc, ev_pop = ev.push_compiled, ev.pop
        stn_push, stn_pop = stn.push, stn.pop
        children_get, applicable_children = pgen._children_cache.get, pgen.children
        merge_key, projection = pgen.merge_key, pgen.projection
        dead_end = pgen.dead_end
        full = (1 << n_nodes) - 1
        max_nodes = self.opts.max_nodes
        node_cap = None if max_nodes is None else int(max_nodes)
        # when to compute the incumbent (lift): after incumbent_after expansions or a fifth of the budget
        first = int(self.opts.incumbent_after)
        if node_cap is not None:
            first = min(first, max(1, node_cap // 5))
        rounds = 0 if lift is None else len(LIFT_SCHEDULE)
        lift_nodes = [first * LIFT_GROWTH ** r for r in range(rounds)]
        lift_times = [None if deadline is None else self.t0 + (deadline - self.t0) * f for f in LIFT_SCHEDULE]
        lift_pending = [0]   # the next round
        table, met = tt.table, tt.met
        # only subtrees with this many nodes left are worth the evaluator's key
        key_depth = max(3, n_nodes // 3)

        def dfs(s: int, o: int, used: int, is_solution: bool) -> None:
            counts.expanded += 1
            if deadline is not None:
                now = time.perf_counter()
                if now > deadline:
                    if not prefix:   # the root itself is unexplored (deeper, the parent records the bound)
                        frontier.append(ev.p_actions)
                    raise _Budget
            if node_cap is not None and counts.expanded + counts.work > node_cap:
                if not prefix:
                    frontier.append(ev.p_actions)
                raise _Budget
            r = lift_pending[0]
            if r < rounds and (counts.expanded >= lift_nodes[r] or (deadline is not None and now > lift_times[r])):
                lift_pending[0] = r + 1
                lift(r)   # raises inc.p; the frames' copies of it are refreshed after each child
            pruned_bound = pruned_temporal = pruned_dead = 0
            try:
                best_p = inc.p
                children = []
                pa_here = ev.p_actions
                depth = len(prefix) + 1   # the layer of a child in the evaluator
                kids = children_get((s, o, used))
                if kids is None:
                    kids = applicable_children(s, o, used)
                for k, succ, comp, ns, no, nused, sol, remaining, gkey in kids:
                    if pa_here * succ <= best_p:
                        # P(A) of the child is at most this prefix's times the start's success
                        if best_p < _MIN_NORMAL and succ > 0.0 and ev.guard:
                            # no incumbent above the smallest float: the product may have underflowed
                            raise Underflow("P(A) · success below the smallest float")
                        pruned_bound += 1
                        continue
                    # The STN is checked when a child is descended into (or recorded as a
                    # solution), so that children cut by the bound cost no STN push.
                    p = ev_pushc(comp)
                    if p <= best_p:
                        pruned_bound += 1
                    else:
                        if sol:
                            if stn_push(node_ids[k]):
                                prefix.append(k)
                                solution(p)
                                best_p = inc.p
                                prefix.pop()
                                stn_pop()
                            else:
                                pruned_temporal += 1
                                ev_pop()
                                continue
                        if nused == full:
                            ev_pop()
                            continue  # nothing left to append: only the solution check above mattered
                        if dead_end(nused, no, ns):
                            ev_pop()
                            pruned_dead += 1
                            continue  # no completion reaches the goal, even in the delete relaxation
                        gf = goal_factor(gkey, remaining, depth) if goal_factor is not None else 1.0
                        bound = p * gf
                        if bound <= best_p:
                            if best_p < _MIN_NORMAL and gf > 0.0 and ev.guard:
                                # a positive bound below the smallest float, or one whose product
                                # underflowed, with no incumbent above it: plain floats cannot decide
                                raise Underflow("the goal bound below the smallest float")
                            pruned_bound += 1
                        else:
                            children.append((-p, k, ns, no, sol, bound))   # a _Candidate
                    ev_pop()
                if not kids:
                    if not is_solution:
                        counts.pruned_inapplicable += 1
                    return
                children.sort()
                for i, (negp, k, ns, no, sol, bound) in enumerate(children):
                    p = -negp
                    if bound <= best_p:
                        pruned_bound += 1
                        continue
                    nused = used | (1 << k)
                    if not stn_push(node_ids[k]):
                        pruned_temporal += 1
                        continue
                    ev_pushc(compiled[k])
                    prefix.append(k)
                    key = None
                    # small subtrees are cheaper to search again than to key (key_depth)
                    if tt.enabled and n_nodes - nused.bit_count() >= key_depth:
                        # The merged state costs a pass over the live facts (and the STN's projection
                        # when an open action ties the rest to the prefix's order): build it only when
                        # the cheap part (used nodes, state, open actions) has been met before, and stop
                        # trying when keys hardly ever repeat (skipping a check is always exact).
                        light = (nused, ns, no)
                        if light in met:
                            tt.tries += 1
                            if tt.tries == 4096 and counts.transpositions * 100 < tt.tries:
                                tt.enabled = False
                            key, value, timed = merge_key(nused, no, ns, ev, p)
                            seen = table.get(key)
                            mine = _UNSET
                            if seen is not None:
                                skip = False
                                if not timed:
                                    skip = value <= seen
                                else:
                                    # merged states with this key: (value, prefix, projection or _UNSET)
                                    for entry in seen:
                                        if value <= entry[0]:
                                            if mine is _UNSET:
                                                mine = projection(nused, stn)
                                            if entry[2] is _UNSET:
                                                entry[2] = projection(nused, None, entry[1])
                                            if entry[2] == mine:
                                                skip = True
                                                break
                                if skip:
                                    counts.transpositions += 1
                                    prefix.pop()
                                    ev_pop()
                                    stn_pop()
                                    continue
                        else:
                            met.add(light)
                    try:
                        dfs(ns, no, nused, sol)
                    except _Budget as spent:
                        # What is left unexplored at this level bounds the optimum (the anytime gap):
                        # the children not entered and, if the budget ran out as it entered child i,
                        # child i.  Their bounds are taken again with the bound as it is now (tighter
                        # once prepared, see lift), the smaller of the two kept: both are valid.
                        prefix.pop()
                        ev_pop()
                        stn_pop()
                        for j in range(i if spent.fresh else i + 1, len(children)):
                            _, kj, nsj, noj, _, left_bound = children[j]
                            if goal_factor is not None:
                                nusedj = used | (1 << kj)
                                fresh = ev_pushc(compiled[kj]) * goal_factor(
                                    (nusedj, noj, nsj), n_nodes - nusedj.bit_count(), depth)
                                ev_pop()
                                if fresh < left_bound:
                                    left_bound = fresh
                            frontier.append(left_bound)
                        spent.fresh = False
                        raise
                    best_p = inc.p
                    if key is not None:
                        seen = table.get(key)
                        if not timed:
                            if seen is None or value > seen:
                                table[key] = value
                        else:
                            if seen is None:
                                seen = table[key] = []
                            for entry in seen:
                                if mine is not _UNSET and entry[2] == mine:
                                    if value > entry[0]:
                                        entry[0] = value
                                    break
                            else:
                                seen.append([value, tuple(prefix), mine])
                                if len(seen) > MERGE_ENTRIES:   # bounded: dropping one only skips less
                                    seen.remove(min(seen, key=_entry_value))
                    prefix.pop()
                    ev_pop()
                    stn_pop()
            finally:
                counts.pruned_bound += pruned_bound
                counts.pruned_temporal += pruned_temporal
                counts.pruned_inapplicable += pruned_dead

        gpos, gneg = pgen.cm.goal_pos, pgen.cm.goal_neg
        s0, o0 = self.s0, self.o0
        dfs(s0, o0, 0, s0 & gpos == gpos and not s0 & gneg and not o0)


def _raise_floor(inc: _Incumbent, value: float) -> None:
    """Prune against ``value``, an order's ``P(A ∩ G)``, without recording that order.

    Why the result of a completed search does not change (so that the
    committed reproduction stays byte for byte the same).  The depth-first
    search returns the first order, in its own order of visit, among those
    of maximal value ``V*`` (the hints aside, which are recorded before and
    keep winning ties): it records a solution only when it is strictly
    better (``ps > inc.p``), and prunes a prefix only when its bound is at
    most ``inc.p``.  Setting ``inc.p = nextafter(L, 0)``, the largest float
    below ``L``, makes ``bound <= inc.p`` the same test as ``bound < L``
    and ``ps > inc.p`` the same as ``ps >= L``.  Every prefix of the first
    maximal order has a bound ``>= V* >= L`` (the bound is exact), so it is
    never pruned and the order is recorded when it is reached (unless an
    earlier order of value ``V*`` was recorded, which cannot be: it is the
    first); what is pruned besides cannot reach ``L`` and holds no order of
    value ``V*``.  The transposition table stays exact too: a subproblem is
    skipped when it was explored before with a ``P(A)`` at least as large;
    after that exploration every completion of the earlier copy that is
    ``>= L`` (or better than the solution recorded then) was recorded, so the
    later copy, whose values are those of the earlier one scaled by a
    ``P(A)`` no larger, holds nothing better than what was recorded, nor
    anything ``>= L`` that was not recorded before it in the order of visit.
    The only change is what is pruned; the tests compare the results
    with and without the incumbent (tests/test_search.py).
    """
    threshold = math.nextafter(value, 0.0)
    if threshold > inc.p:
        inc.p = threshold


def pgen(problem: GroundProblem, model: ProbabilityModel, graph: PlanGraph,
         state: Iterable[str] | None = None, executing: Iterable[str] = (), **options) -> SearchResult:
    """Run PGen once; ``options`` are the fields of :class:`SearchOptions` (see :meth:`PGen.search`).

    To search one Π^f from many observations, build a :class:`PGen` once.
    """
    return PGen(problem, model, graph).search(state, executing, **options)


# ------------------------------------------------------------------------------------------------
# Exhaustive enumeration (the oracle of the tests), written independently of the bit masks above
# ------------------------------------------------------------------------------------------------


def enumerate_orders(problem: GroundProblem, graph: PlanGraph, state: Iterable[str] | None = None,
                     executing: Iterable[str] = ()) -> Iterator[tuple[int, ...]]:
    """Yield every valid candidate of PGen that is a solution, as a tuple of nodes of ``graph``.

    Valid means: each node at most once, the rules of docs/MODEL.md section 5 on
    starts and ends, conditions and over-all conditions under the
    deterministic semantics (checked with plain sets, not PGen's bit masks),
    and temporal consistency (:func:`olisipo_pgm.partial_order.is_consistent`).
    A solution leaves the goal true with nothing open; its probability is not
    looked at.  A prefix that breaks a rule is not extended, since every
    extension would break it too.  The number of orders grows factorially:
    use this on small graphs only.
    """
    nodes = list(graph.nodes())
    haps = {n: graph.happening(n) for n in nodes}
    s0 = problem.init if state is None else frozenset(state)
    prefix: list[int] = []

    def applicable(h: Happening, s: frozenset[str], open_: frozenset[str]):
        if h.kind is HappeningKind.START and h.action in open_:
            return None
        if h.kind is HappeningKind.END and h.action not in open_:
            return None
        if not all(lit.holds(s) for lit in problem.conditions(h)):
            return None
        ns = problem.successor(s, h)
        if h.kind is HappeningKind.START:
            no = open_ | {h.action}
        elif h.kind is HappeningKind.END:
            no = open_ - {h.action}
        else:
            no = open_
        for a in no:
            if not all(lit.holds(ns) for lit in problem.invariants(a)):
                return None
        return ns, no

    def rec(s: frozenset[str], open_: frozenset[str], left: list[int]):
        if problem.goal_holds(s) and not open_:
            yield tuple(prefix)
        for n in left:
            nxt = applicable(haps[n], s, open_)
            if nxt is None:
                continue
            prefix.append(n)
            if is_consistent(graph, prefix):
                yield from rec(nxt[0], nxt[1], [m for m in left if m != n])
            prefix.pop()

    yield from rec(s0, frozenset(executing), nodes)


def exhaustive_search(problem: GroundProblem, model: ProbabilityModel, graph: PlanGraph,
                      state: Iterable[str] | None = None, executing: Iterable[str] = ()) -> SearchResult:
    """Return the best order by evaluating every valid order (:func:`enumerate_orders`).

    Each order is evaluated from scratch with
    :func:`olisipo_pgm.evaluator.evaluate_order`; the first order of largest
    ``P(A ∩ G)`` is returned, with ``optimal=True``.  Values below the smallest
    normal float are compared by their ``log10`` (and then returned with it).
    ``state`` is read as by :meth:`PGen.search` (``None``: ``:init`` with the
    model's layer-0 belief).
    """
    t0 = time.perf_counter()
    s0 = problem.init if state is None else frozenset(state)
    ex = frozenset(executing)
    belief = None if state is None else belief_from_state(s0, problem.facts)
    best: tuple[tuple[float, float], object, tuple[int, ...]] | None = None
    count = 0
    for nodes in enumerate_orders(problem, graph, s0, ex):
        count += 1
        e = evaluate_order(problem, model, [graph.happening(n) for n in nodes], belief=belief, executing=ex)
        # plain values decide where they are normal floats; below, their logs do
        value = (e.p_success if e.p_success >= MIN_NORMAL else 0.0, e.log10_p_success)
        if e.log10_p_success > -_INF and (best is None or value > best[0]):
            best = (value, e, nodes)
    stats = SearchStats(solutions=count, seconds=time.perf_counter() - t0)
    if best is None:
        return SearchResult((), (), 0.0, 0.0, True, stats)
    _, e, nodes = best
    logs = {} if e.p_success >= MIN_NORMAL else {
        "log10_p_success": e.log10_p_success, "log10_p_actions": e.log10_p_actions, "log10_p_bound": None}
    return SearchResult(tuple(graph.happening(n) for n in nodes), nodes, e.p_success, e.p_actions, True, stats,
                        **logs)
