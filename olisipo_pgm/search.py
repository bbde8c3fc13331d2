"""PGen: branch and bound over the happenings of Π^f (paper section 2.2, MODEL.md section 5).

From an observed state and the set of executing actions, PGen looks for the
total order Γ of happenings of the relaxed plan graph Π^f that maximises
``P(A ∩ G)`` (every happening succeeds and the goal holds at the end) in the
plan DBN whose layer-0 belief is the observed state (0/1).

The candidates, exactly as MODEL.md section 5 (with its fixes to the original):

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
  it is open) and conditions are needed too, recursively.  Any other goal
  literal gives at most the best of drifting on its own and an effect (times
  the start's success when no other factor counts it).  Each fact and each
  start is counted once, so the product bounds every completion;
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

import time
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field

from .evaluator import IncrementalEvaluator, evaluate_order
from .model import ProbabilityModel, belief_from_state
from .partial_order import IncrementalSTN, PlanGraph, is_consistent
from .pddl import GroundProblem, Happening, HappeningKind

__all__ = ["SearchStats", "SearchResult", "PGen", "pgen", "enumerate_orders", "exhaustive_search"]

_START, _END, _INSTANT = 0, 1, 2
_INF = float("inf")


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
        Prefixes that are not solutions and have no applicable happening.
    solutions : int
        Solution candidates evaluated (``P(A ∩ G)`` computed), incumbents included.
    transpositions : int
        Subproblems skipped because they had been explored already.
    seconds : float
        Wall-clock time of the call.
    """

    expanded: int = 0
    pruned_bound: int = 0
    pruned_temporal: int = 0
    pruned_inapplicable: int = 0
    solutions: int = 0
    transpositions: int = 0
    seconds: float = 0.0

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
    """

    order: tuple[Happening, ...]
    nodes: tuple[int, ...]
    p_success: float
    p_actions: float
    optimal: bool
    stats: SearchStats = field(default_factory=SearchStats)
    p_bound: float | None = None

    @property
    def gap(self) -> float:
        """``p_bound - p_success``: how much better than Γ the optimum may be (0 when proven)."""
        return 0.0 if self.p_bound is None else max(0.0, self.p_bound - self.p_success)

    @property
    def found(self) -> bool:
        """Whether a solution with a positive ``P(A ∩ G)`` was found."""
        return self.p_success > 0.0

    def to_json(self) -> dict:
        """The JSON form printed by ``olisipo search --json``."""
        return {"order": [str(h) for h in self.order], "nodes": list(self.nodes),
                "p_success": self.p_success, "p_actions": self.p_actions, "optimal": self.optimal,
                "found": self.found, "p_bound": self.p_bound, "stats": self.stats.to_json()}


class _Budget(Exception):
    """Raised inside the search when the budget is spent."""


class PGen:
    """Branch and bound over one Π^f, precomputed once and searched from many observations.

    Parameters
    ----------
    problem : GroundProblem
    model : ProbabilityModel
    graph : PlanGraph
        Π^f (a non-relaxed Π works too; its causal edges then constrain the orders).

    Notes
    -----
    Facts, conditions, effects and over-all conditions are turned into integer
    bit masks once, so that the applicability test of a happening is a few
    integer operations.  Two caches, kept across searches, make the hot loop
    cheaper without changing any decision: the applicable children of a
    (state, open actions, used nodes) triple, and the landmark part of the
    goal bound per such triple together with the ``P(f = v) == 0`` tests it
    depended on (re-run on every reuse; on a mismatch it is recomputed).
    Many orders of the same happenings reach the same triple, so on the
    robot-delivery problems nearly every call is answered from them.
    """

    def __init__(self, problem: GroundProblem, model: ProbabilityModel, graph: PlanGraph):
        self.problem = problem
        self.model = model
        self.graph = graph
        fidx = problem.fact_index
        self._node_ids: tuple[int, ...] = tuple(graph.nodes())
        haps = [graph.happening(n) for n in self._node_ids]
        self._haps: tuple[Happening, ...] = tuple(haps)
        self._act_bit: dict[str, int] = {}
        for h in haps:
            self._bit_of(h.action)
        kinds, actbits, cpos, cneg, adds, dels = [], [], [], [], [], []
        for h in haps:
            kinds.append(_START if h.kind is HappeningKind.START else
                         _END if h.kind is HappeningKind.END else _INSTANT)
            actbits.append(self._act_bit[h.action])
            p = n = 0
            for lit in problem.conditions(h):
                if lit.positive:
                    p |= 1 << fidx[lit.fact]
                else:
                    n |= 1 << fidx[lit.fact]
            cpos.append(p)
            cneg.append(n)
            a = d = 0
            for lit in problem.effects(h):
                if lit.positive:
                    a |= 1 << fidx[lit.fact]
                else:
                    d |= 1 << fidx[lit.fact]
            adds.append(a)
            dels.append(d & ~a)  # the add wins (already normalised by pddl.py; kept for safety)
        self._kind = tuple(kinds)
        # the success factor a node adds to P(A): its action's success for a start or an
        # instantaneous action, none for an end
        self._succ = tuple(1.0 if kd == _END else model.success(h.action) for kd, h in zip(kinds, haps))
        self._actbit = tuple(actbits)
        self._cpos, self._cneg = tuple(cpos), tuple(cneg)
        self._add, self._del = tuple(adds), tuple(dels)
        gp = gn = 0
        for lit in problem.goal:
            if lit.positive:
                gp |= 1 << fidx[lit.fact]
            else:
                gn |= 1 << fidx[lit.fact]
        self._goal_pos, self._goal_neg = gp, gn
        self._inv_cache: dict[int, tuple[int, int]] = {0: (0, 0)}
        self._couple = self._coupling()
        self._stn = IncrementalSTN(graph)
        self._goal_terms = self._goal_bound_terms()
        # per literal (fact, value): the nodes that may first make it true, with P(fact = value) after
        first: dict[tuple[str, bool], list] = {}
        for fact, achs in self._goal_terms[1].items():
            for k, pt, a, needs_t, needs_f in achs:
                for v, needs in ((True, needs_t), (False, needs_f)):
                    pv = pt if v else 1.0 - pt
                    if pv > 0.0 and not needs:
                        first.setdefault((fact, v), []).append((k, pv, a, self._kind[k] == _END))
        self._first_achievers = {key: tuple(val) for key, val in first.items()}
        self._appear = {f: model.appear(f) for f in problem.facts}.__getitem__
        self._disappear = {f: model.disappear(f) for f in problem.facts}.__getitem__
        self._bound_index = self._index_bound_terms()
        # caches of the search (see search): static data, so kept across calls
        self._children_cache: dict[tuple[int, int, int], tuple] = {}
        self._landmark_cache: dict[tuple[int, int, int], tuple] = {}
        self._compiled_haps: tuple | None = None

    def _index_bound_terms(self) -> tuple:
        """The goal bound's static data in fact indices and action bits (the search's hot loop).

        Returns ``(loose, first, actions, appear, disappear)``: ``loose`` is the goal
        bound's ``loose`` terms with the fact as its index and each achiever's action
        as its bit; ``first[2 * i + v]`` lists ``(node, P(f_i = v) after, action bit,
        is end)`` for the first achievers of ``f_i = v``; ``actions[bit]`` is ``(success,
        start, over-all, end conditions)`` with conditions as ``(index, value)``;
        ``appear`` and ``disappear`` are per fact index.  The same numbers as
        :meth:`_goal_bound_terms`, so the bound is the same float.
        """
        fidx = self.problem.fact_index
        loose = tuple((fidx[f], v, toward, lam, piv, own,
                       tuple((k, table, succ, abit, is_end) for k, table, succ, abit, is_end, _ in achs))
                      for f, v, toward, lam, piv, own, achs in self._goal_terms[3])
        first: list[tuple] = [()] * (2 * len(fidx))
        for (f, v), achs in self._first_achievers.items():
            first[2 * fidx[f] + int(v)] = tuple((k, pv, self._act_bit[a], is_end) for k, pv, a, is_end in achs)
        actions = {}
        for name, (succ, abit, sc, oc, ec) in self._goal_terms[2].items():
            actions[abit] = (succ, *(tuple((fidx[f], v) for f, v in c) for c in (sc, oc, ec)))
        appear = tuple(self.model.appear(f) for f in self.problem.facts)
        disappear = tuple(self.model.disappear(f) for f in self.problem.facts)
        return loose, tuple(first), actions, appear, disappear

    # -- precomputation -----------------------------------------------------------------------

    def _bit_of(self, action: str) -> int:
        bit = self._act_bit.get(action)
        if bit is None:
            bit = 1 << len(self._act_bit)
            self._act_bit[action] = bit
        return bit

    def _invariants(self, open_mask: int) -> tuple[int, int]:
        """Combined over-all masks of the open actions (cached by open set)."""
        got = self._inv_cache.get(open_mask)
        if got is None:
            fidx = self.problem.fact_index
            p = n = 0
            for name, bit in self._act_bit.items():
                if open_mask & bit:
                    for lit in self.problem.invariants(name):
                        if lit.positive:
                            p |= 1 << fidx[lit.fact]
                        else:
                            n |= 1 << fidx[lit.fact]
            got = (p, n)
            self._inv_cache[open_mask] = got
        return got

    def _goal_bound_terms(self) -> tuple:
        """Static data of the goal bound (see :meth:`search`, ``goal_bound``).

        Returns ``(goals, achievers, actions, loose)``: ``goals`` lists ``(fact, value,
        appear, disappear, shared)`` per goal literal, ``shared`` telling whether
        an action touching it touches another goal fact; ``achievers[fact]`` lists
        ``(node index, P(fact = T) after the node's effect, action, needs T, needs F)``
        for every node with an effect on ``fact``, the flags telling whether the node
        needs ``fact`` true (false) before its effect; ``actions[name]`` is ``(success, bit,
        start conditions, over-all conditions, end conditions)`` with conditions
        as ``(fact, value)`` pairs.
        """
        problem, model = self.problem, self.model
        by_fact: dict[str, list[bool]] = {}
        for lit in problem.goal:
            by_fact.setdefault(lit.fact, []).append(lit.positive)
        achievers: dict[str, list[tuple[int, float, str]]] = {}
        touching: dict[str, set[str]] = {}
        for k, h in enumerate(self._haps):
            for lit in problem.effects(h):
                e = model.effect(h.action, lit.fact)
                # the values of the fact that the node needs before its effect takes place
                before = {c.positive for c in problem.conditions(h) if c.fact == lit.fact}
                if h.kind is HappeningKind.END:
                    before |= {c.positive for c in problem.invariants(h.action) if c.fact == lit.fact}
                achievers.setdefault(lit.fact, []).append((k, e if lit.positive else 1.0 - e, h.action,
                                                           True in before, False in before))
                if lit.fact in by_fact:
                    touching.setdefault(h.action, set()).add(lit.fact)
        shared_actions = {a for a, fs in touching.items() if len(fs) > 1}
        goals = []
        for fact, vals in by_fact.items():
            if len(set(vals)) != 1:
                continue  # f and not f: the evaluator gives 0; P(A) bounds it anyway
            shared = any(a in shared_actions for _, _, a, _, _ in achievers.get(fact, ()))
            goals.append((fact, vals[0], model.appear(fact), model.disappear(fact), shared))
        actions = {}
        for name in self._act_bit:
            act = problem.actions[name]
            pairs = lambda lits: tuple((lit.fact, lit.positive) for lit in lits)  # noqa: E731
            actions[name] = (model.success(name), self._act_bit[name], pairs(act.start_conditions),
                             pairs(act.overall_conditions), pairs(act.end_conditions))
        # per goal literal, with each achiever's best value after drifting for k more layers
        n = len(self._haps)
        loose = []
        for fact, v, a_f, d_f, shared in goals:
            toward, away = (a_f, d_f) if v else (d_f, a_f)
            s_ = toward + away
            lam = 1.0 - s_
            piv = toward / s_ if s_ > 0.0 else None
            achs = []
            for k, pt, act, _, _ in achievers.get(fact, ()):
                pv = pt if v else 1.0 - pt
                table = tuple(pv if piv is None or lam < 0.0 else max(pv, piv + lam ** j * (pv - piv))
                              for j in range(n + 1))
                achs.append((k, table, model.success(act), self._act_bit[act], self._kind[k] == _END, act))
            loose.append((fact, v, toward, lam, piv, not shared, tuple(achs)))
        return (tuple(goals), {f: tuple(a) for f, a in achievers.items()},
                {name: (info[0], info[1], *(tuple(x) for x in info[2:])) for name, info in actions.items()},
                tuple(loose))

    def _coupling(self) -> tuple[int, ...]:
        """For each node, the nodes whose relative schedule with it may depend on a prefix's order.

        Node ``u`` (used) and node ``v`` (unused, so scheduled after every used node)
        are coupled by an edge ``u -> v`` with a finite upper bound, or by an edge
        ``v -> u`` whose bounds admit ``t(u) - t(v) <= 0`` (otherwise ``v`` can never
        follow ``u``, whatever the prefix's order).  The relation is kept symmetric.
        """
        pos = {n: k for k, n in enumerate(self._node_ids)}
        couple = [0] * len(self._node_ids)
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

    # -- the search ---------------------------------------------------------------------------

    def _start_masks(self, state: frozenset[str], executing: frozenset[str]) -> tuple[int, int]:
        fidx = self.problem.fact_index
        s = 0
        for f in state:
            i = fidx.get(f)
            if i is None:
                raise ValueError(f"unknown fact {f} in the observed state")
            s |= 1 << i
        o = 0
        for a in executing:
            if a not in self.problem.actions:
                raise ValueError(f"unknown executing action {a}")
            o |= self._bit_of(a)
        return s, o

    def search(self, state: Iterable[str] | None = None, executing: Iterable[str] = (), *,
               budget: float | None = None, max_nodes: int | None = None,
               hints: Iterable[Sequence[int]] | None = None, transpositions: bool = True,
               goal_bound: bool = True) -> SearchResult:
        """Return the best order of Π^f's happenings from ``state`` with ``executing`` open.

        Parameters
        ----------
        state : iterable of str, optional
            The observed state (its true facts); ``None`` means ``:init``.
        executing : iterable of str
            Actions executing at the observation.
        budget : float, optional
            Seconds; when spent, the best order so far is returned with ``optimal=False``.
        max_nodes : int, optional
            A budget in expanded prefixes, likewise.
        hints : iterable of sequences of int, optional
            Node orders tried first as incumbents (kept only when valid).  The
            default is the plan's own order, ``graph.nodes()``.
        transpositions : bool
            Whether to detect transpositions (exact; off only to measure them).
        goal_bound : bool
            Whether to prune with the goal bound on top of ``P(A)`` (exact; off
            only to measure it, or to run the paper's bound alone).

        Returns
        -------
        SearchResult
        """
        t0 = time.perf_counter()
        problem = self.problem
        state_set = problem.init if state is None else frozenset(state)
        ex = frozenset(executing)
        s0, o0 = self._start_masks(state_set, ex)
        ev = IncrementalEvaluator(problem, self.model, belief=belief_from_state(state_set, problem.facts),
                                  executing=ex)
        stn = self._stn   # built once per graph; every search leaves it empty

        n_nodes = len(self._node_ids)
        node_ids, haps = self._node_ids, self._haps
        kind, actbit = self._kind, self._actbit
        cpos, cneg, add, dele = self._cpos, self._cneg, self._add, self._del
        gpos, gneg = self._goal_pos, self._goal_neg
        inv_cache, invariants = self._inv_cache, self._invariants
        couple = self._couple
        ev_push, ev_pop, ev_key, ev_succ = ev.push, ev.pop, ev.key, ev.p_success
        stn_push, stn_pop = stn.push, stn.pop
        full = (1 << n_nodes) - 1
        use_goal_bound = bool(goal_bound)
        succ_of = self._succ
        deadline = None if budget is None else t0 + float(budget)
        node_cap = None if max_nodes is None else int(max_nodes)

        best_p = 0.0
        best_pa = 0.0
        best_nodes: tuple[int, ...] | None = None
        prefix: list[int] = []
        table: dict[tuple, float] = {}
        met: set[tuple] = set()
        use_table = bool(transpositions)
        # only subtrees with this many nodes left are worth the evaluator's key
        key_depth = max(3, n_nodes // 2)
        tries = 0
        frontier: list[float] = []   # bounds of the subtrees a spent budget left unexplored
        expanded = pruned_bound = pruned_temporal = pruned_inapplicable = solutions = trans = 0

        def step(k: int, s: int, o: int) -> tuple[int, int] | None:
            """Deterministic successor (state, open) of node k, or None when not applicable."""
            kd = kind[k]
            a = actbit[k]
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
            c = cpos[k]
            if s & c != c or s & cneg[k]:
                return None
            ns = (s & ~dele[k]) | add[k]
            if no:
                ip, ineg = inv_cache.get(no) or invariants(no)
                if ns & ip != ip or ns & ineg:
                    return None
            return ns, no

        def solution(pa: float) -> None:
            nonlocal best_p, best_pa, best_nodes, solutions
            solutions += 1
            ps = ev_succ()
            if ps > best_p:
                best_p, best_pa, best_nodes = ps, pa, tuple(prefix)

        # The empty order: the goal already holds with nothing open.
        if s0 & gpos == gpos and not s0 & gneg and not o0:
            solution(ev.p_actions)

        # Incumbents from cheap orders (the plan's own order by default).
        pos = {n: k for k, n in enumerate(node_ids)}
        for hint in ((tuple(node_ids),) if hints is None else hints):
            ks = [pos.get(n) for n in hint]
            if None in ks or len(set(ks)) != len(ks):
                continue
            s, o, depth, pa = s0, o0, 0, ev.p_actions
            for k in ks:
                nxt = step(k, s, o)
                if nxt is None or not stn_push(node_ids[k]):
                    break
                pa = ev_push(haps[k])
                prefix.append(k)
                depth += 1
                s, o = nxt
                if pa <= best_p:
                    break
            else:
                if s & gpos == gpos and not s & gneg and not o:
                    solution(pa)
            for _ in range(depth):
                ev_pop()
                stn_pop()
            prefix.clear()

        loose_terms, first_achievers, action_info, appear_of, disappear_of = self._bound_index
        ev_q, ev_last, ev_hold_t, ev_hold_f = ev.chain_state()
        ev_lam, ev_pi = ev.cm.lam, ev.cm.pi

        # The landmark part of the goal bound, by (used, open, state): (tests, out, seen, counted).
        # It depends on the evaluator only through the tests "P(f = v) == 0" it made, recorded
        # as (f, v, outcome); when they all come out the same again, every decision of the
        # landmark loop is the same and so are its results (the same floats: the same
        # multiplications from 1.0 in the same order).  A prefix's used set fixes its layer,
        # and many orders share a used set, so most calls reuse a result.
        landmark_cache = self._landmark_cache   # kept across searches: its tests are re-run

        def landmarks(used: int, o: int, s_det: int, layer: int, qs: list[float]) -> tuple:
            """The landmark loop of :func:`goal_factor`: ``(tests, out, seen, counted)``.

            ``out`` is None when a needed literal can never hold (the bound is 0).
            """
            out = 1.0
            seen = 0
            counted = 0
            tests = []
            stack = None
            for (f, v, toward, lam, piv, own, achs), q in zip(loose_terms, qs):
                if toward == 0.0:
                    zero = (q if v else 1.0 - q) == 0.0
                    tests.append((f, v, zero))
                    if zero:
                        if stack is None:
                            stack = []
                        stack.append((f, v))
            while stack:
                f, v = stack.pop()
                if seen >> f & 1:
                    continue
                if (s_det >> f & 1) == v:
                    # f = v holds in the deterministic state, so P(f = v) is (all but degenerate
                    # models) positive: not a landmark.  Treating it as none only loosens the bound.
                    continue
                if (appear_of[f] if v else disappear_of[f]) > 0.0:
                    continue
                q = ev_q[f]
                k = layer - ev_last[f]
                if k > 0 and not (ev_hold_t[f] or ev_hold_f[f]):
                    lam_f = ev_lam[f]
                    if lam_f != 1.0:
                        pi_f = ev_pi[f]
                        x = pi_f + lam_f ** k * (q - pi_f)
                        q = 0.0 if x < 0.0 else (1.0 if x > 1.0 else x)
                zero = (q if v else 1.0 - q) == 0.0
                tests.append((f, v, zero))
                if not zero:
                    continue
                seen |= 1 << f
                best = 0.0
                first = 0         # the bit of the one action of the unused first achievers, if only one
                several = has_end = False
                all_end = True
                # Only a node that does not need f = v before its own effect can be the first to
                # make it true; the first requirement of f = v follows the last effect of such a
                # node, so only these bound the factor of f.
                for k, pv, a, is_end in first_achievers[2 * f + v]:
                    if used >> k & 1:
                        continue
                    if pv > best:
                        best = pv
                    if not first:
                        first = a
                    elif a != first:
                        several = True
                    if is_end:
                        has_end = True
                    else:
                        all_end = False
                if best == 0.0:
                    return tuple(tests), None, seen, counted  # f = v can never hold when the rest needs it
                out *= best
                if not several:
                    succ, sc, oc, ec = action_info[first]
                    if all_end:
                        stack.extend(ec)
                    if not (has_end and o & first):   # a start of the action is needed, whichever node acts
                        if not counted & first:
                            counted |= first
                            out *= succ
                        stack.extend(sc)
                        stack.extend(oc)
            return tuple(tests), out, seen, counted

        def goal_factor(key: tuple[int, int, int], remaining: int, layer: int) -> float:
            """An upper bound on what the rest of any order can multiply ``P(A)`` by.

            Landmarks first: a literal ``f = v`` the rest must make true (a goal, or a
            condition of a happening the rest must contain) while ``P(f = v)`` is 0 now
            and cannot drift up on its own needs an effect of an unused node, so its
            chain gives at most the best such effect; when every such node belongs to
            one action, that action is needed too: its start's success (unless it is
            open) and its conditions, recursively.  Other goal literals give at most
            the best of drifting on their own and an effect (times the start's success
            when that action is counted nowhere else).  Facts and starts are separate
            factors of ``P(A ∩ G)``, each counted once, so the product is a bound.

            Facts are indices, actions bits; ``seen`` (facts) and ``counted`` (actions)
            are bit masks.  ``P(f = T)`` is read from the evaluator's chains at ``layer``
            (the evaluator's :meth:`~olisipo_pgm.evaluator.IncrementalEvaluator.p_fact_index`,
            written out).  The landmark part comes from ``landmark_cache`` when its
            tests still hold.  ``key`` is ``(used, o, s_det)``: the used nodes, the
            open actions and the deterministic state of the child.
            """
            used, o, s_det = key
            qs = []
            for f, v, toward, lam, piv, own, achs in loose_terms:
                q = ev_q[f]
                k = layer - ev_last[f]
                if k > 0 and not (ev_hold_t[f] or ev_hold_f[f]):
                    lam_f = ev_lam[f]
                    if lam_f != 1.0:
                        pi_f = ev_pi[f]
                        x = pi_f + lam_f ** k * (q - pi_f)
                        q = 0.0 if x < 0.0 else (1.0 if x > 1.0 else x)
                qs.append(q)
            got = landmark_cache.get(key)
            if got is not None:
                for f, v, zero in got[0]:
                    q = ev_q[f]
                    if q == (0.0 if v else 1.0):
                        # P(f = v) is 0 at the fact's last layer and no drift leads toward v (every
                        # test has appear (v true) or disappear (v false) 0, so the chain's fixed
                        # point is 1 - v, exactly): it is 0 at ``layer`` too, with no power to compute
                        if not zero:
                            got = None
                            break
                        continue
                    k = layer - ev_last[f]
                    if k > 0 and not (ev_hold_t[f] or ev_hold_f[f]):
                        lam_f = ev_lam[f]
                        if lam_f != 1.0:
                            pi_f = ev_pi[f]
                            x = pi_f + lam_f ** k * (q - pi_f)
                            q = 0.0 if x < 0.0 else (1.0 if x > 1.0 else x)
                    if ((q if v else 1.0 - q) == 0.0) is not zero:
                        got = None
                        break
            if got is None:
                got = landmarks(used, o, s_det, layer, qs)
                if len(landmark_cache) >= 1 << 18:
                    landmark_cache.clear()   # bounded memory; only speed depends on the cache
                landmark_cache[key] = got
            _, out, seen, counted = got
            if out is None:
                return 0.0
            for (f, v, toward, lam, piv, own, achs), q in zip(loose_terms, qs):
                if seen >> f & 1:
                    continue
                if lam < 0.0:
                    continue  # an oscillating chain: no bound below 1 from it
                qv = q if v else 1.0 - q
                best = qv
                if piv is not None and remaining:
                    drift = piv + lam ** remaining * (qv - piv)
                    if drift > best:
                        best = drift
                if best < 1.0:
                    last = remaining - 1 if remaining > 0 else 0
                    for k, table, succ, abit, is_end in achs:
                        if used >> k & 1:
                            continue
                        e = table[last]
                        # the start's success joins the bound of f only if that action touches no
                        # other goal fact and no landmark counted it already
                        if own and not (is_end and o & abit) and not counted & abit:
                            e *= succ
                        if e > best:
                            best = e
                out *= best
                if out == 0.0:
                    break
            return out

        # per node, what the child loop of dfs needs, in one tuple
        # Compiled happenings depend on the problem and the model only, not on the observation:
        # compiled once, by the first search's evaluator, and pushed into every later one.
        if self._compiled_haps is None:
            self._compiled_haps = tuple(ev.compiled(h) for h in haps)
        compiled = self._compiled_haps
        node_info = tuple((k, kind[k], actbit[k], cpos[k], cneg[k], ~dele[k], add[k], succ_of[k], compiled[k])
                          for k in range(n_nodes))
        ev_pushc = ev.push_compiled

        # The applicable children of a prefix depend on its (state, open, used) only, and many
        # orders share those: per triple, the children in node order as (node, start success,
        # compiled happening, state, open, used, solution, nodes left, goal-bound key).  Kept
        # across searches (nothing in it depends on the observation).
        children_cache = self._children_cache

        def applicable_children(s: int, o: int, used: int) -> tuple:
            key = (s, o, used)
            got = children_cache.get(key)
            if got is not None:
                return got
            kids = []
            for k, kd, a, c, cn, keep, ad, succ, comp in node_info:
                if used >> k & 1:
                    continue
                # step(k, s, o), written out: the deterministic successor, or not applicable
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
                kids.append((k, succ, comp, ns, no, nused, ns & gpos == gpos and not ns & gneg and not no,
                             n_nodes - nused.bit_count(), (nused, no, ns)))
            got = tuple(kids)
            if len(children_cache) >= 1 << 18:
                children_cache.clear()   # bounded memory; only speed depends on the cache
            children_cache[key] = got
            return got

        def eligible(used: int) -> bool:
            """Whether the rest's temporal feasibility is independent of the prefix's order."""
            u = used
            while u:
                low = u & -u
                if couple[low.bit_length() - 1] & ~used:
                    return False
                u ^= low
            return True

        def dfs(s: int, o: int, used: int, is_solution: bool) -> None:
            nonlocal expanded, pruned_bound, pruned_temporal, pruned_inapplicable, trans, use_table, tries
            expanded += 1
            if (deadline is not None and time.perf_counter() > deadline) or (
                    node_cap is not None and expanded > node_cap):
                if not prefix:   # the root itself is unexplored (deeper, the parent records the bound)
                    frontier.append(ev.p_actions)
                raise _Budget
            children = []
            pa_here = ev.p_actions
            depth = len(prefix) + 1   # the layer of a child in the evaluator
            kids = applicable_children(s, o, used)
            for k, succ, comp, ns, no, nused, sol, remaining, gkey in kids:
                if pa_here * succ <= best_p:
                    # P(A) of the child is at most this prefix's times the start's success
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
                            prefix.pop()
                            stn_pop()
                        else:
                            pruned_temporal += 1
                            ev_pop()
                            continue
                    if nused == full:
                        ev_pop()
                        continue  # nothing left to append: only the solution check above mattered
                    bound = p * goal_factor(gkey, remaining, depth) if use_goal_bound else p
                    if bound <= best_p:
                        pruned_bound += 1
                    else:
                        children.append((-p, k, ns, no, sol, bound))
                ev_pop()
            if not kids:
                if not is_solution:
                    pruned_inapplicable += 1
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
                if use_table and n_nodes - nused.bit_count() >= key_depth and eligible(nused):
                    # The evaluator's key costs a pass over every fact: build it only when the
                    # cheap part (used nodes, state, open actions) has been met before, and stop
                    # trying when keys hardly ever repeat (skipping a check is always exact).
                    light = (nused, ns, no)
                    if light in met:
                        tries += 1
                        if tries == 4096 and trans * 100 < tries:
                            use_table = False
                        key = (nused, ns, no, ev_key())
                        seen = table.get(key)
                        if seen is not None and p <= seen:
                            trans += 1
                            prefix.pop()
                            ev_pop()
                            stn_pop()
                            continue
                    else:
                        met.add(light)
                try:
                    dfs(ns, no, nused, sol)
                except _Budget:
                    # what is left unexplored at this level bounds the optimum (anytime gap)
                    for c in children[i:]:
                        frontier.append(c[5])
                    raise
                if key is not None:
                    seen = table.get(key)
                    if seen is None or p > seen:
                        table[key] = p
                prefix.pop()
                ev_pop()
                stn_pop()

        optimal = True
        try:
            dfs(s0, o0, 0, s0 & gpos == gpos and not s0 & gneg and not o0)
        except _Budget:
            optimal = False
        finally:
            while len(stn):
                stn.pop()
        stats = SearchStats(expanded, pruned_bound, pruned_temporal, pruned_inapplicable, solutions, trans,
                            time.perf_counter() - t0)
        p_bound = best_p if optimal else max([best_p, *frontier])
        if best_nodes is None:
            return SearchResult((), (), 0.0, 0.0, optimal, stats, p_bound)
        return SearchResult(tuple(haps[k] for k in best_nodes), tuple(node_ids[k] for k in best_nodes),
                            best_p, best_pa, optimal, stats, p_bound)


def pgen(problem: GroundProblem, model: ProbabilityModel, graph: PlanGraph,
         state: Iterable[str] | None = None, executing: Iterable[str] = (), **options) -> SearchResult:
    """Run PGen once; ``options`` are those of :meth:`PGen.search`.

    To search one Π^f from many observations, build a :class:`PGen` once.
    """
    return PGen(problem, model, graph).search(state, executing, **options)


# ------------------------------------------------------------------------------------------------
# Exhaustive enumeration (the oracle of the tests), written independently of the bit masks above
# ------------------------------------------------------------------------------------------------


def enumerate_orders(problem: GroundProblem, graph: PlanGraph, state: Iterable[str] | None = None,
                     executing: Iterable[str] = ()) -> Iterator[tuple[int, ...]]:
    """Yield every valid candidate of PGen that is a solution, as a tuple of nodes of ``graph``.

    Valid means: each node at most once, the rules of MODEL.md section 5 on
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
    ``P(A ∩ G)`` is returned, with ``optimal=True``.
    """
    t0 = time.perf_counter()
    s0 = problem.init if state is None else frozenset(state)
    ex = frozenset(executing)
    belief = belief_from_state(s0, problem.facts)
    best: tuple[float, float, tuple[int, ...]] | None = None
    count = 0
    for nodes in enumerate_orders(problem, graph, s0, ex):
        count += 1
        e = evaluate_order(problem, model, [graph.happening(n) for n in nodes], belief=belief, executing=ex)
        if e.p_success > 0.0 and (best is None or e.p_success > best[0]):
            best = (e.p_success, e.p_actions, nodes)
    stats = SearchStats(solutions=count, seconds=time.perf_counter() - t0)
    if best is None:
        return SearchResult((), (), 0.0, 0.0, True, stats)
    return SearchResult(tuple(graph.happening(n) for n in best[2]), best[2], best[0], best[1], True, stats)
