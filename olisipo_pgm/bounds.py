"""PGen's goal/landmark bound: what the rest of an order can still multiply ``P(A)`` by.

PGen (:mod:`olisipo_pgm.search`) prunes a prefix when ``P(A) · bound`` is at
most the best solution found so far.  ``P(A ∩ G)`` of a completed order is a
product of start successes and per-fact chain factors (docs/MODEL.md section 3,
after the pruning rules), so what the rest of an order can contribute is
bounded fact by fact:

- landmarks first: a literal ``f = v`` the rest must make true (a goal, or a
  condition of a happening the rest must contain) that is false in the
  deterministic state needs an effect of an unused node (that state changes
  only by effects), so its chain gives at most the best such effect, drifted
  up for the layers left where the literal drifts toward ``v`` on its own
  (:func:`landmark_factor`); when every such node belongs to one action, that
  action is needed too: its start's success (unless it is open) and its
  conditions, recursively;
- the literals a completion must read are the goal's, the end conditions of
  the open actions (each must end before the goal is read) and the
  conditions of the actions the landmarks need.  One that may hold now (or
  drift toward its value) is a *soft requirement*: it is read at a later
  layer, so its chain gives at most the best of its probability now, after
  drifting on its own for up to ``remaining`` layers, and right after an
  unused node's effect on the fact (rule 3: an effect sets the fact whatever
  it was), with :data:`DECAY_SLACK` on top.  A soft requirement of a goal
  fact joins that fact's goal term below by the smaller of the two factors,
  since one fact is counted once;
- placed actions: a durative action that may make a goal literal true at its
  end, touches no other goal fact, and whose start reads facts no other node
  reads or sets (a machine's ``machine_is_working``), is bounded with those
  facts.  Between now and the goal's layer, its own facts drift until the
  start reads them, are held over all until the end, and the goal drifts
  after the end's effect: the action cannot both start early and end late
  for free (:meth:`GoalBound.placement_suffix`).  And ``k`` such actions
  need ``2 k`` layers besides the ``needed`` ones, so the more are used, the
  fewer layers each can save; the goal terms they may serve are bounded
  together, the best over ``k`` (:func:`group_value`);
- every other goal literal gives at most the best of drifting on its own
  (:func:`olisipo_pgm.compiled.closed_form`) and an effect of an unused node
  (times that start's success when the action touches no other goal fact
  and no landmark counted it);
- decay before the goal layer: the goal is read at the order's last layer,
  and at least ``m`` more happenings follow, one for each action open now
  (its end) and, for each action counted by a landmark and not open, its
  start and, if it is durative, its end (nothing is open at the end) --
  distinct actions, so distinct nodes.  Without an effect, a goal literal therefore drifts for
  between ``m`` and ``remaining`` layers, and its factor is at most the larger
  of the two ends of that range (the closed form is monotone in the number of
  layers); the ``m`` end is multiplied by :data:`DECAY_SLACK` so that the
  evaluator's own rounding (it drifts from the fact's last layer in one step)
  can never put a completion a hair above the bound.

Facts and starts are separate factors of ``P(A ∩ G)``, each counted once, so
the product bounds every completion (``tests/test_bounds.py`` checks it
against exhaustive enumeration).  As in pyperplan's heuristics, the bound is an
object built once per problem, model and plan graph, and asked per prefix.

Two implementations, tested bit for bit against each other:

- :meth:`GoalBound.bind` returns the written-out closure PGen's hot loop calls
  (fact indices, action bits, the chain state read in place, the landmark part
  cached by ``(used, open, state)``);
- :meth:`GoalBound.reference` is the same bound, readable and uncached.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import NamedTuple, Protocol

from .compiled import CompiledModel, closed_form, drift

from .pddl import Happening, HappeningKind

__all__ = ["Bound", "BoundFactor", "GoalBound", "LooseTerm", "Achiever", "FirstAchiever", "ActionNeeds", "Landmarks",
           "DECAY_SLACK"]

#: What the bound is when its product of positive factors underflows to 0: the smallest positive
#: float, still an upper bound, so that only a literal that can never hold (or a start that never
#: succeeds) gives a bound of 0 -- PGen's guarded pass tells the two apart (docs/MODEL.md section 9).
SMALLEST = 5e-324

#: Relative margin on the decay-aware part of the bound: rounding in the evaluator is ~1e-16 per
#: operation, so the bound stays above every completion's computed value with room to spare.
DECAY_SLACK = 1.0 + 1e-12


def landmark_factor(best: float, remaining: int, piv: float | None, lam: float) -> float:
    """What a landmark ``f = v`` can multiply ``P(A ∩ G)`` by, its best first achiever giving ``best``.

    The effect sets ``P(f = v)`` to at most ``best`` (rule 3); the literal is read at the same or a
    later layer, after at most ``remaining - 1`` layers of drift.  Drift moves ``P(f = v)`` toward
    the fixed point ``piv`` of ``v``, so where ``piv`` is above ``best`` the read may find more than
    ``best``: at most the chain after ``remaining - 1`` layers (``λ ≥ 0``: monotone), and with
    ``λ < 0`` (an alternating chain) nothing smaller than 1 is claimed, as the goal terms do.  Where
    the literal cannot drift up (``piv`` None, or not above ``best``) this is ``best`` itself, bit
    for bit.

    >>> landmark_factor(0.5, 3, None, 1.0), landmark_factor(0.5, 3, 0.25, 0.5)
    (0.5, 0.5)
    >>> round(landmark_factor(0.5, 3, 2 / 3, 0.25), 6)   # 0.5 drifting up for two layers
    0.65625
    """
    if piv is None or piv <= best or remaining < 2:
        return best
    if lam < 0.0:
        return 1.0
    return min(1.0, max(best, closed_form(best, remaining - 1, piv, lam)) * DECAY_SLACK)


#: ``factor((used, open, state), remaining, layer) -> float``: what any completion of the prefix held by
#: the bound evaluator can still multiply its ``P(A)`` by (see :class:`Bound`).
BoundFactor = Callable[[tuple[int, int, int], int, int], float]


class Bound(Protocol):
    """What PGen needs of a bound (:class:`olisipo_pgm.search.PGen` takes a factory of them).

    A bound is built once per (problem, model, plan graph) by a factory called as
    ``factory(cm, happenings, action_bits)`` -- the compiled model, the happening
    of each node index and the bit of each action in PGen's open-set masks -- and
    asked per prefix through the closure :meth:`bind` returns.  Its one duty:
    for every prefix, ``P(A) · factor(...)`` is at least ``P(A ∩ G)`` of every
    completion of that prefix (tested against enumeration, ``tests/test_bounds.py``).
    A bound of 1 is always correct (PGen then prunes with ``P(A)`` alone, the
    paper's rule); the tighter the bound, the less PGen expands.
    """

    def bind(self, chains, root: tuple[int, int, int] | None = None) -> BoundFactor:
        """Return ``factor((used, open, state), remaining, layer)`` reading ``chains`` live.

        ``chains`` is the :class:`~olisipo_pgm.evaluator.ChainState` of the
        evaluator that holds the prefix: the closure reads it at every call, so
        it follows the evaluator's pushes and pops.  ``used``, ``open`` and
        ``state`` are the prefix's used nodes, open actions and deterministic
        state as bit masks, ``remaining`` the number of unused nodes and
        ``layer`` the evaluator's last layer.  ``root`` is the search's root
        ``(used, open, state)``, with the evaluator at its layer 0 when ``bind``
        is called (a bound may ignore it).
        """
        ...


class Achiever(NamedTuple):
    """An unused node's effect on a goal fact, as the loose part of the bound sees it."""

    node: int
    #: ``table[j]``: the best of ``P(f = v)`` right after the effect and after ``j`` more layers of drift
    table: tuple[float, ...]
    success: float      #: its action's start success
    action_bit: int
    is_end: bool


class LooseTerm(NamedTuple):
    """One goal literal ``f = v`` (every goal fact that the goal requires one way)."""

    fact: int
    value: bool
    toward: float           #: the per-layer probability of drifting to ``v`` (appear for T, disappear for F)
    lam: float              #: the chain's λ
    pi: float | None        #: the fixed point of ``v`` (None when the fact never changes on its own)
    own: bool               #: no action with an effect on ``f`` touches another goal fact
    achievers: tuple[Achiever, ...]


class FirstAchiever(NamedTuple):
    """A node that may be the first to make ``f = v`` true: it does not need ``f = v`` before its effect."""

    node: int
    p: float            #: ``P(f = v)`` right after its effect
    action_bit: int
    is_end: bool


class ActionNeeds(NamedTuple):
    """What an action needs when a landmark needs it, conditions as ``(fact index, value)``."""

    success: float
    start: tuple[tuple[int, bool], ...]
    overall: tuple[tuple[int, bool], ...]
    end: tuple[tuple[int, bool], ...]


class Placement(NamedTuple):
    """A durative action that may make a goal literal true at its end, bounded with its own facts.

    Its own facts are start conditions that no other node reads or sets and
    that are no goal: in a completion that uses the action, each such fact drifts
    from now until the start reads it, and is held over all up to the end; the
    goal literal then drifts from the end's effect until the goal is read.  All
    of that fits in the layers left, so the action cannot both start early and
    end late for free (see :func:`group_value`).
    """

    end: int                #: the end node (the achiever)
    start: int              #: the start node
    action_bit: int
    success: float
    facts: tuple[tuple[int, bool, float | None, float], ...]   #: ``(fact, value, π, λ)`` of the literal
    #: ``table[t]``: the best of holding the over-all facts ``j`` layers and the goal drifting ``t - j``
    table: tuple[float, ...]


def group_value(terms: Sequence[tuple[float, Sequence[float]]]) -> float:
    """The bound of the goal terms whose literal a placed action may make true (see :class:`Placement`).

    Each term is ``(d, p)``: ``d`` bounds its factor without any placed action,
    ``p[k]`` with one, when ``k`` placed actions are used in all (each has a
    start and an end, so at least ``2 k`` layers remain and ``p[k]`` falls with
    ``k``).  For each ``k``, the best is to take ``p[k]`` for the ``k`` terms
    that gain most and ``d`` elsewhere; the bound is the largest over ``k``.
    A term with ``d = 0`` must use a placed action.
    """
    m = len(terms)
    forced = sum(1 for d, _ in terms if d <= 0.0)
    out = 0.0
    for k in range(forced, m + 1):
        gains = []
        value = 1.0
        for i, (d, p) in enumerate(terms):
            pk = p[k] if k else 0.0
            if d > 0.0:
                value *= d
                if pk > d:
                    gains.append((pk / d, i))
            else:
                gains.append((_INF_GAIN if pk > 0.0 else 0.0, i))
        gains.sort(reverse=True)
        for g, i in gains[:k]:
            d, p = terms[i]
            value *= p[k] if d <= 0.0 else g
        if value > out:
            out = value
    return out


_INF_GAIN = float("inf")


def _group_terms(group, needed: int, remaining: int) -> list[tuple[float, list[float]]]:
    """``(d, p)`` per term of :func:`group_value` from ``(d, soft factor or None, suffixes)``.

    ``p[k]`` is the best placement's factor with the goal read at least ``2 k +
    needed`` layers from now (0 when that is more than ``remaining``), never
    above the term's soft requirement.
    """
    m = len(group)
    out = []
    for d, sx, suffixes in group:
        p = [0.0] * (m + 1)
        for k in range(1, m + 1):
            L = 2 * k + needed
            x = 0.0
            if L <= remaining:
                for suf in suffixes:
                    if suf[L] > x:
                        x = suf[L]
            if sx is not None and sx < x:
                x = sx
            p[k] = x
        out.append((d, p))
    return out


class Landmarks(NamedTuple):
    """The landmark part of the bound for one ``(used, open, state)`` and the tests it depended on."""

    #: ``(fact, value, P(f = v) == 0)`` for every zero test made, in order
    tests: tuple[tuple[int, bool, bool], ...]
    out: float | None   #: the product of the landmark factors (None: a needed literal can never hold)
    seen: int           #: facts counted (bit mask)
    counted: int        #: actions whose start success was counted (bit mask)


class GoalBound:
    """The goal/landmark bound of one (problem, model, plan graph).

    Parameters
    ----------
    cm : CompiledModel
        The compiled problem and model (:func:`olisipo_pgm.compiled.compile_model`).
    happenings : sequence of Happening
        The happening of each node, by node index (PGen's order of Π^f's nodes).
    action_bits : Mapping[str, int]
        The bit of each action of the nodes (PGen's open-set masks).

    Notes
    -----
    Facts are indices, actions bits, sets of either bit masks.  A prefix is
    described by ``(used, open, state)``: the used nodes, the open actions and
    the deterministic state after it.  The landmark part of the bound depends
    on the evaluator only through the tests ``P(f = v) == 0`` it made; it is
    cached by ``(used, open, state)`` with those tests, which are re-run on
    every reuse (all the same: every decision of the landmark loop and every
    float it multiplies are the same).  The cache is kept across searches.
    """

    def __init__(self, cm: CompiledModel, happenings: Sequence[Happening], action_bits: Mapping[str, int]):
        self.cm = cm
        problem, model = cm.problem, cm.model
        self.happenings = tuple(happenings)
        n_nodes = len(self.happenings)
        goal_values = dict(cm.goal)
        # per fact index, the nodes with an effect on it: (node, P(f = T) after, action, needs T, needs F),
        # the flags telling whether the node needs f true (false) before its effect takes place
        achievers: dict[int, list[tuple[int, float, str, bool, bool]]] = {}
        touching: dict[str, set[int]] = {}
        for k, h in enumerate(self.happenings):
            c = cm.happening(h)
            needed: dict[int, set[bool]] = {}
            for f, v in c.conditions:
                needed.setdefault(f, set()).add(v)
            if h.kind is HappeningKind.END:
                for f, v in c.invariants:
                    needed.setdefault(f, set()).add(v)
            for f, pt in c.effects:
                before = needed.get(f, set())
                achievers.setdefault(f, []).append((k, pt, h.action, True in before, False in before))
                if f in goal_values:
                    touching.setdefault(h.action, set()).add(f)
        shared_actions = {a for a, fs in touching.items() if len(fs) > 1}
        #: ``literal_chain[2 * f + v]``: ``(π, λ)`` of the literal ``f = v`` (π None: it never changes on its own)
        literal_chain: list[tuple[float | None, float]] = []
        for f in range(len(problem.facts)):
            for v in (False, True):
                a_f, d_f = cm.appear[f], cm.disappear[f]
                toward, away = (a_f, d_f) if v else (d_f, a_f)
                s_ = toward + away
                literal_chain.append((toward / s_ if s_ > 0.0 else None, 1.0 - s_))
        self.literal_chain: tuple[tuple[float | None, float], ...] = tuple(literal_chain)
        # ``effects_on[2 * f + v]``: ``(node, table)`` for every node with an effect on ``f``, ``table[j]``
        # the best of ``P(f = v)`` right after the effect and after up to ``j`` layers of drift
        effects_on: list[list[tuple[int, tuple[float, ...]]]] = [[] for _ in range(2 * len(problem.facts))]
        for f, achs in achievers.items():
            for v in (False, True):
                piv, lam = literal_chain[2 * f + int(v)]
                for k, pt, _, _, _ in achs:
                    pv = pt if v else 1.0 - pt
                    table = tuple(pv if piv is None or lam < 0.0 else max(pv, closed_form(pv, j, piv, lam))
                                  for j in range(n_nodes + 1))
                    effects_on[2 * f + int(v)].append((k, table))
        self.effects_on: tuple[tuple[tuple[int, tuple[float, ...]], ...], ...] = tuple(
            tuple(x) for x in effects_on)
        loose = []
        for f, v in cm.goal:
            if v is None:
                continue  # f and not f: the evaluator gives 0; P(A) bounds it anyway
            shared = any(a in shared_actions for _, _, a, _, _ in achievers.get(f, ()))
            piv, lam = literal_chain[2 * f + int(v)]
            toward = cm.appear[f] if v else cm.disappear[f]
            achs = tuple(Achiever(k, table, model.success(act), action_bits[act],
                                  self.happenings[k].kind is HappeningKind.END)
                         for (k, table), (_, _, act, _, _) in zip(effects_on[2 * f + int(v)], achievers.get(f, ())))
            loose.append(LooseTerm(f, v, toward, lam, piv, not shared, achs))
        self.loose: tuple[LooseTerm, ...] = tuple(loose)
        #: the facts of the loose terms (a soft requirement on one joins its term, by the smaller factor)
        self.goal_mask = sum(1 << t.fact for t in loose)
        self.placements = self._placements(cm, achievers)
        self._placement_memo: dict[tuple, tuple[float, ...]] = {}
        first: list[list[FirstAchiever]] = [[] for _ in range(2 * len(problem.facts))]
        for f, achs in achievers.items():
            for k, pt, a, needs_t, needs_f in achs:
                for v, needs in ((True, needs_t), (False, needs_f)):
                    pv = pt if v else 1.0 - pt
                    piv = literal_chain[2 * f + int(v)][0]
                    # an effect that leaves P(f = v) at 0 is a first achiever too where f drifts toward v
                    if (pv > 0.0 or (piv is not None and piv > 0.0)) and not needs:
                        first[2 * f + int(v)].append(FirstAchiever(
                            k, pv, action_bits[a], self.happenings[k].kind is HappeningKind.END))
        #: ``first[2 * f + v]``: the first achievers of ``f = v``
        self.first: tuple[tuple[FirstAchiever, ...], ...] = tuple(tuple(x) for x in first)
        idx = problem.fact_index
        pairs = lambda lits: tuple((idx[lit.fact], lit.positive) for lit in lits)  # noqa: E731
        #: per action bit, what the action needs
        self.actions: dict[int, ActionNeeds] = {}
        for name, bit in action_bits.items():
            act = problem.actions[name]
            self.actions[bit] = ActionNeeds(model.success(name), pairs(act.start_conditions),
                                            pairs(act.overall_conditions), pairs(act.end_conditions))
        #: the bits of the durative actions: a counted start of one needs its end too
        self.durative_bits = 0
        for name, bit in action_bits.items():
            if problem.actions[name].durative:
                self.durative_bits |= bit
        # (used, open, state) -> a Landmarks record as an exact tuple (see bind)
        self._landmark_cache: dict[tuple[int, int, int], tuple] = {}

    def _placements(self, cm: CompiledModel, achievers) -> tuple[tuple[Placement, ...], ...]:
        """Per loose term, the actions whose placement is bounded with their own facts (see :class:`Placement`)."""
        problem = cm.problem
        idx = problem.fact_index
        n_nodes = len(self.happenings)
        readers: dict[int, set[str]] = {}
        nodes_of: dict[str, dict[HappeningKind, int]] = {}
        for k, h in enumerate(self.happenings):
            nodes_of.setdefault(h.action, {})[h.kind] = k
            act = problem.actions[h.action]
            for lit in (*act.start_conditions, *act.overall_conditions, *act.end_conditions):
                readers.setdefault(idx[lit.fact], set()).add(h.action)
        written = set(achievers)
        goal_facts = {f for f, _ in cm.goal}
        out = []
        for term in self.loose:
            got = []
            if term.own and term.lam >= 0.0:
                for ach in term.achievers:
                    h = self.happenings[ach.node]
                    act = problem.actions[h.action]
                    start = nodes_of.get(h.action, {}).get(HappeningKind.START)
                    if h.kind is not HappeningKind.END or start is None:
                        continue
                    overall = {(idx[lit.fact], lit.positive) for lit in act.overall_conditions}
                    facts = []
                    for lit in act.start_conditions:
                        f = idx[lit.fact]
                        if f in goal_facts or f in written or readers.get(f) != {h.action}:
                            continue   # another node may read or set it: not the action's own
                        piv, lam = self.literal_chain[2 * f + int(lit.positive)]
                        if lam < 0.0:
                            continue
                        facts.append((f, lit.positive, piv, lam, (f, lit.positive) in overall))
                    if not facts:
                        continue   # nothing decays before the start: waiting costs nothing
                    # K[t]: the best of holding the over-all facts for j more layers, then the goal
                    # drifting for t - j layers after the end's effect (rule 3: it sets the fact)
                    pv = ach.table[0]
                    stays = [1.0 - (cm.disappear[f] if v else cm.appear[f]) for f, v, _, _, held in facts if held]
                    hold = [1.0] * (n_nodes + 1)
                    for j in range(n_nodes + 1):
                        for s_ in stays:
                            hold[j] *= s_ ** (j + 1)
                    after = [pv if term.pi is None else closed_form(pv, g, term.pi, term.lam)
                             for g in range(n_nodes + 1)]
                    table = tuple(max(hold[j] * after[t_ - j] for j in range(t_ + 1)) for t_ in range(n_nodes + 1))
                    got.append(Placement(ach.node, start, ach.action_bit, ach.success,
                                         tuple((f, v, piv, lam) for f, v, piv, lam, _ in facts), table))
            out.append(tuple(got))
        return tuple(out)

    def placement_suffix(self, place: Placement, qvs: tuple[float, ...], remaining: int) -> tuple[float, ...]:
        """``out[L]``: the best factor of the placement with the goal read at least ``L`` layers from now.

        ``qvs`` are ``P(f = v)`` now for the placement's facts.  The start reads them
        after ``s`` layers of drift, holds the over-all ones for ``j`` layers and its
        end's effect drifts for ``g`` layers, ``s + j + g = L - 2``; ``out[L]`` is the
        largest over ``L' >= L`` (up to ``remaining``), times the start's success.
        Memoized (the same floats whoever asks).
        """
        key = (place.end, qvs, remaining)
        got = self._placement_memo.get(key)
        if got is not None:
            return got
        n = max(remaining - 1, 0)
        w = [1.0] * n
        for (f, v, piv, lam), qv in zip(place.facts, qvs):
            for s in range(n):
                w[s] *= qv if piv is None else closed_form(qv, s, piv, lam)
        table = place.table
        a = [0.0] * (remaining + 2)
        for L in range(remaining, 1, -1):
            best = 0.0
            for s in range(L - 1):
                x = w[s] * table[L - 2 - s]
                if x > best:
                    best = x
            x = place.success * best
            a[L] = x if x > a[L + 1] else a[L + 1]
        for L in (1, 0):
            a[L] = a[2]
        got = tuple(a)
        if len(self._placement_memo) >= 1 << 16:
            self._placement_memo.clear()
        self._placement_memo[key] = got
        return got

    # -- the written-out bound of the hot loop ------------------------------------------------

    def bind(self, chains, root: tuple[int, int, int] | None = None) -> BoundFactor:
        """Return ``factor(key, remaining, layer)``, the bound read from one evaluator's chains.

        Parameters
        ----------
        chains : olisipo_pgm.evaluator.ChainState
            The evaluator's live chain state (:meth:`~olisipo_pgm.evaluator.IncrementalEvaluator.chain_state`);
            the closure reads it at every call, so it follows the evaluator's pushes and pops.

        Returns
        -------
        callable
            ``factor((used, open, state), remaining, layer)``: an upper bound on what any
            completion of the prefix can multiply its ``P(A)`` by, with ``remaining``
            nodes left unused and the evaluator at ``layer``.

        Notes
        -----
        Written out for speed: PGen calls it once per child that survives ``P(A)``.
        Every name is a local of the closure; the records are read as exact tuples
        (``tuple(record)``), because CPython's fast paths for unpacking and indexing
        apply to exact tuples only, not to NamedTuple instances (measured: about 10%
        of a search on generated factory problems); ``P(f = T)`` at ``layer`` is
        :func:`olisipo_pgm.compiled.drift` of the chain state, inlined (the same
        floating-point operations).
        :meth:`reference` states the same bound readably; the two are tested
        bit for bit against each other.
        """
        loose_terms = tuple((*t[:-1], tuple(tuple(a) for a in t.achievers)) for t in self.loose)
        first_achievers = tuple(tuple(tuple(a) for a in achs) for achs in self.first)
        action_info = {bit: tuple(needs) for bit, needs in self.actions.items()}
        ev_q, ev_last, ev_hold_t, ev_hold_f = chains
        ev_lam, ev_pi = self.cm.lam, self.cm.pi
        landmark_cache = self._landmark_cache
        durative_bits = self.durative_bits
        effects_on = self.effects_on
        literal_chain = self.literal_chain
        placements = self.placements
        placement_suffix = self.placement_suffix
        goal_mask = self.goal_mask
        n_nodes = len(self.happenings)

        def p_true(f: int, layer: int) -> float:
            """``P(f = T)`` at ``layer``: :func:`~olisipo_pgm.compiled.drift` of the chain state, written out.

            For the landmark loop (run on a cache miss), the soft requirements and the placed
            actions; the goal terms and the cache's checks, run on every call, write it out.
            """
            q = ev_q[f]
            k = layer - ev_last[f]
            if k > 0 and not (ev_hold_t[f] or ev_hold_f[f]):
                lam_f = ev_lam[f]
                if lam_f != 1.0:
                    pi_f = ev_pi[f]
                    x = pi_f + lam_f ** k * (q - pi_f)
                    q = 0.0 if x < 0.0 else (1.0 if x > 1.0 else x)
            return q

        def needed_soft(f: int, v: bool, used: int, remaining: int) -> tuple[int, bool, float]:
            """A needed literal that may hold now: ``(f, v, best unused effect on f for v)``."""
            ach = 0.0
            if remaining:
                last = remaining - 1
                for k, table in effects_on[2 * f + v]:
                    if not used >> k & 1 and table[last] > ach:
                        ach = table[last]
            return (f, v, ach)

        def landmarks(used: int, o: int, s_det: int, layer: int, qs: list[float]) -> tuple:
            """The landmark loop: ``(tests, out, seen, counted, soft)`` (``out`` None: the bound is 0)."""
            out = 1.0
            seen = 0
            counted = 0
            tests = []
            soft = []
            soft_seen = 0
            remaining = n_nodes - used.bit_count()
            # every open action ends before the goal: its end conditions are needed (at the bottom
            # of the stack: the goal's landmarks are looked at first)
            stack = []
            oo = o
            while oo:
                low = oo & -oo
                needs = action_info.get(low)
                if needs is not None:
                    stack.extend(needs[3])
                oo ^= low
            for ti, ((f, v, toward, lam, piv, own, achs), q) in enumerate(zip(loose_terms, qs)):
                if placements[ti]:
                    # a goal a placed action may serve keeps its goal term (it knows the decay before
                    # and after the action) unless it can never hold without an effect
                    if toward == 0.0:
                        zero = (q if v else 1.0 - q) == 0.0
                        tests.append((f, v, zero))
                        if zero:
                            stack.append((f, v))
                elif (s_det >> f & 1) != v:
                    stack.append((f, v))
            while stack:
                f, v = stack.pop()
                if (seen | soft_seen) >> f & 1:
                    continue
                if (s_det >> f & 1) == v:
                    # f = v holds in the deterministic state: not a landmark, a soft requirement
                    soft_seen |= 1 << f
                    soft.append(needed_soft(f, v, used, remaining))
                    continue
                # f = v is false in the deterministic state and read later: an unused node must make
                # it true first (the state changes only by effects, and a node reads its conditions
                # there), whatever P(f = v) is now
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
                factor = landmark_factor(best, remaining, *literal_chain[2 * f + v]) if first else 0.0
                if factor == 0.0:
                    return (tuple(tests), None, seen, counted, ())  # f = v can never hold
                out *= factor
                if not several:
                    succ, sc, oc, ec = action_info[first]
                    if all_end:
                        stack.extend(ec)
                    if not (has_end and o & first):   # a start of the action is needed, whichever node acts
                        if not counted & first:
                            counted |= first
                            if succ == 0.0:
                                return (tuple(tests), None, seen, counted, ())  # the start never succeeds
                            out *= succ
                        stack.extend(sc)
                        stack.extend(oc)
            # a soft requirement on a fact a landmark counted later is dropped (each fact once)
            soft = tuple(x for x in soft if not seen >> x[0] & 1)
            return (tuple(tests), out, seen, counted, soft)   # a Landmarks, as an exact tuple

        def factor(key: tuple[int, int, int], remaining: int, layer: int) -> float:
            used, o, s_det = key
            qs = []
            for f, v, toward, lam, piv, own, achs in loose_terms:
                q = ev_q[f]
                k = layer - ev_last[f]
                if k > 0 and not (ev_hold_t[f] or ev_hold_f[f]):
                    lam_f = ev_lam[f]
                    if lam_f != 1.0:
                        pi_f = ev_pi[f]
                        x = pi_f + lam_f ** k * (q - pi_f)      # drift, written out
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
                            x = pi_f + lam_f ** k * (q - pi_f)  # drift, written out
                            q = 0.0 if x < 0.0 else (1.0 if x > 1.0 else x)
                    if ((q if v else 1.0 - q) == 0.0) is not zero:
                        got = None
                        break
            if got is None:
                got = landmarks(used, o, s_det, layer, qs)
                if len(landmark_cache) >= 1 << 18:
                    landmark_cache.clear()   # bounded memory; only speed depends on the cache
                landmark_cache[key] = got
            _, out, seen, counted, soft = got
            if out is None:
                return 0.0
            soft_goal = None
            for f, v, ach in soft:
                piv, lam_v = literal_chain[2 * f + v]
                if lam_v < 0.0:
                    continue  # an oscillating chain: no bound below 1 from it
                q = p_true(f, layer)
                best = q if v else 1.0 - q
                if piv is not None and remaining and best < piv:
                    # drifting raises P(f = v) only from below the fixed point (0 <= λ <= 1)
                    x = piv + lam_v ** remaining * (best - piv)   # closed_form, written out
                    if x > best:
                        best = x
                if ach > best:
                    best = ach
                best *= DECAY_SLACK
                if best < 1.0:
                    if goal_mask >> f & 1:
                        if soft_goal is None:
                            soft_goal = {}
                        soft_goal[f] = best
                    else:
                        out *= best
            # at least this many happenings follow: an end per open action, a start per counted one
            # and, when that action is durative and not open, its end too
            fresh = counted & ~o
            needed = o.bit_count() + fresh.bit_count() + (fresh & durative_bits).bit_count()
            if needed > remaining:
                needed = remaining
            group = None
            for ti, ((f, v, toward, lam, piv, own, achs), q) in enumerate(zip(loose_terms, qs)):
                if seen >> f & 1:
                    continue
                if lam < 0.0:
                    continue  # an oscillating chain: no bound below 1 from it
                placed = None   # the placements this term may use (their end nodes are left out below)
                skip = 0
                if placements[ti] and remaining >= 2:
                    for pl in placements[ti]:
                        p_end, p_start, p_bit = pl[0], pl[1], pl[2]
                        if used >> p_end & 1 or used >> p_start & 1 or (o | counted) & p_bit:
                            continue
                        if placed is None:
                            placed = []
                        placed.append(pl)
                        skip |= 1 << p_end
                qv = q if v else 1.0 - q
                best = qv
                if piv is not None and remaining:
                    if needed:
                        x = (piv + lam ** needed * (qv - piv)) * DECAY_SLACK   # closed_form, written out
                        if x < best:
                            best = x
                    x = piv + lam ** remaining * (qv - piv)    # closed_form, written out
                    if x > best:
                        best = x
                if best < 1.0:
                    last = remaining - 1 if remaining > 0 else 0
                    for k, table, succ, abit, is_end in achs:
                        if (used | skip) >> k & 1:
                            continue
                        e = table[last]
                        # the start's success joins the bound of f only if that action touches no
                        # other goal fact and no landmark counted it already
                        if own and not (is_end and o & abit) and not counted & abit:
                            e *= succ
                        if e > best:
                            best = e
                sx = None
                if soft_goal is not None:
                    sx = soft_goal.get(f)
                    if sx is not None and sx < best:
                        best = sx
                if placed is not None:
                    suffixes = []
                    for pl in placed:
                        qvs = []
                        for pf, pval, _, _ in pl[4]:
                            pq = p_true(pf, layer)
                            qvs.append(pq if pval else 1.0 - pq)
                        suffixes.append(placement_suffix(pl, tuple(qvs), remaining))
                    if group is None:
                        group = []
                    group.append((best, sx, suffixes))
                    continue
                out *= best
                if out == 0.0:
                    # a literal that can never hold is a true 0; positive factors whose product
                    # underflowed are not, and the smallest positive float still bounds them
                    return 0.0 if best == 0.0 else SMALLEST
            if group is not None:
                gv = group_value(_group_terms(group, needed, remaining)) * DECAY_SLACK
                out *= gv
                if out == 0.0:
                    return 0.0 if gv == 0.0 else SMALLEST
            # a 0 here is the landmarks' product of positive factors, underflowed (a structural 0 is None)
            return out if out != 0.0 else SMALLEST

        return factor

    def __call__(self, ev, used: int, open_mask: int, state: int, remaining: int) -> float:
        """Return the bound for the prefix held by evaluator ``ev`` (the hot closure, once).

        ``used``, ``open_mask`` and ``state`` are the prefix's used nodes, open
        actions and deterministic state as bit masks; ``remaining`` the number of
        unused nodes.
        """
        return self.bind(ev.chain_state())((used, open_mask, state), remaining, ev.layer)

    # -- the readable reference ---------------------------------------------------------------

    def reference(self, ev, used: int, open_mask: int, state: int, remaining: int) -> float:
        """Return the same bound as :meth:`bind`'s closure, computed readably and without a cache.

        ``P(f = T)`` at the evaluator's layer comes from :func:`olisipo_pgm.compiled.drift`;
        the landmark loop, the soft requirements and the loose terms multiply the same factors
        in the same order, so the result is the same float.
        """
        cm = self.cm
        q_now, last, hold_t, hold_f = ev.chain_state()
        layer = ev.layer

        def p_true(f: int) -> float:
            if hold_t[f] or hold_f[f]:
                return q_now[f]
            return drift(q_now[f], layer - last[f], cm.pi[f], cm.lam[f])

        def p_value(f: int, v: bool) -> float:
            q = p_true(f)
            return q if v else 1.0 - q

        def best_effect(f: int, v: bool) -> float:
            """The best unused effect on ``f`` for ``v``, drift included (0 when there is none)."""
            if not remaining:
                return 0.0
            return max((table[remaining - 1] for k, table in self.effects_on[2 * f + int(v)]
                        if not used >> k & 1), default=0.0)

        out = 1.0
        seen = 0        # facts whose factor is counted (landmarks)
        counted = 0     # actions whose start success is counted
        soft: list[tuple[int, bool]] = []   # needed literals that may hold now, one per fact
        soft_seen = 0
        # Needed literals: the end conditions of the open actions (each must end), below the goal
        # literals that cannot drift toward their value and have probability 0 now.
        stack = [lit for bit in _bits(open_mask) if bit in self.actions for lit in self.actions[bit].end]
        for ti, t in enumerate(self.loose):
            if self.placements[ti]:   # a goal a placed action may serve keeps its goal term unless 0 now
                if t.toward == 0.0 and p_value(t.fact, t.value) == 0.0:
                    stack.append((t.fact, t.value))
            elif (state >> t.fact & 1) != t.value:   # false in the deterministic state: a landmark
                stack.append((t.fact, t.value))
        while stack:
            f, v = stack.pop()
            if (seen | soft_seen) >> f & 1:
                continue
            if (state >> f & 1) == v:
                soft_seen |= 1 << f
                soft.append((f, v))
                continue
            seen |= 1 << f
            unused = [a for a in self.first[2 * f + v] if not used >> a.node & 1]
            best = max((a.p for a in unused), default=0.0)
            factor = landmark_factor(best, remaining, *self.literal_chain[2 * f + int(v)]) if unused else 0.0
            if factor == 0.0:
                return 0.0
            out *= factor
            if len({a.action_bit for a in unused}) == 1:
                bit = unused[0].action_bit
                needs = self.actions[bit]
                if all(a.is_end for a in unused):
                    stack.extend(needs.end)
                if not (any(a.is_end for a in unused) and open_mask & bit):
                    if not counted & bit:
                        counted |= bit
                        if needs.success == 0.0:
                            return 0.0
                        out *= needs.success
                    stack.extend(needs.start)
                    stack.extend(needs.overall)
        # Soft requirements: a needed literal is read at a later layer, after drifting on its own
        # for at most `remaining` layers or after an unused node's effect; each fact once.
        soft_goal: dict[int, float] = {}
        for f, v in soft:
            if seen >> f & 1:
                continue
            piv, lam = self.literal_chain[2 * f + int(v)]
            if lam < 0.0:
                continue
            q = p_value(f, v)
            best = q
            if piv is not None and remaining and q < piv:
                best = max(best, closed_form(q, remaining, piv, lam))
            best = max(best, best_effect(f, v)) * DECAY_SLACK
            if best < 1.0:
                if self.goal_mask >> f & 1:
                    soft_goal[f] = best
                else:
                    out *= best
        # Every other goal literal: drifting for between `needed` and `remaining` layers (the
        # goal is read at the last layer), or an unused node's effect.
        fresh = counted & ~open_mask
        needed = min(bin(open_mask).count("1") + bin(fresh).count("1") + bin(fresh & self.durative_bits).count("1"),
                     remaining)
        group = []
        for ti, t in enumerate(self.loose):
            if seen >> t.fact & 1 or t.lam < 0.0:
                continue
            # placements this term may use: both nodes unused, the action neither open nor counted
            placed = [pl for pl in self.placements[ti] if remaining >= 2 and not used >> pl.end & 1
                      and not used >> pl.start & 1 and not (open_mask | counted) & pl.action_bit]
            skip = {pl.end for pl in placed}
            q = p_value(t.fact, t.value)
            best = q
            if t.pi is not None and remaining:
                if needed:
                    best = min(best, closed_form(q, needed, t.pi, t.lam) * DECAY_SLACK)
                best = max(best, closed_form(q, remaining, t.pi, t.lam))
            if best < 1.0:
                for a in t.achievers:
                    if used >> a.node & 1 or a.node in skip:
                        continue
                    e = a.table[max(remaining - 1, 0)]
                    if t.own and not (a.is_end and open_mask & a.action_bit) and not counted & a.action_bit:
                        e *= a.success
                    best = max(best, e)
            if t.fact in soft_goal:
                best = min(best, soft_goal[t.fact])
            if placed:
                suffixes = [self.placement_suffix(pl, tuple(p_value(f, v) for f, v, _, _ in pl.facts), remaining)
                            for pl in placed]
                group.append((best, soft_goal.get(t.fact), suffixes))
                continue
            out *= best
            if out == 0.0:
                return 0.0 if best == 0.0 else SMALLEST
        if group:
            gv = group_value(_group_terms(group, needed, remaining)) * DECAY_SLACK
            out *= gv
            if out == 0.0:
                return 0.0 if gv == 0.0 else SMALLEST
        return out if out != 0.0 else SMALLEST


def _bits(mask: int):
    """The set bits of ``mask``, lowest first, each as a mask."""
    while mask:
        low = mask & -mask
        yield low
        mask ^= low
