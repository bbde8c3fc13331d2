"""Incumbent strategies for PGen: good orders found early, used only to prune.

PGen's branch and bound (:mod:`olisipo_pgm.search`) prunes a prefix when its
bound is at most the value of an order it holds.  The better that order, and
the sooner it is held, the less the search expands, and the better the answer
a spent budget returns.  This module finds such orders cheaply:

- :func:`greedy_order`: from the root, append the applicable, temporally
  consistent happening whose ``P(A) · goal bound`` is largest, keeping the best
  solution met on the way;
- :func:`beam_order`: a beam search over prefixes, layer by layer, keeping the
  ``width`` best by ``P(A) · goal bound`` and one prefix per (used nodes,
  deterministic state, open actions);
- :func:`swap_improve`: first-improvement adjacent swaps of an order;
- :func:`move_improve`: first-improvement moves of a node or a block of up to
  three nodes to any other place in the order (insertions);
- :func:`evaluate_rest`: the value of a whole order pushed after a prefix, the
  primitive the improvements use.

Every function leaves the evaluator and the STN it is given as it found them.
What they return is used by the search as a *strict lower bound* on the optimum
(:meth:`olisipo_pgm.search.PGen.search`, docs/MODEL.md section 9.4), never as
its answer when the search completes, so a completed search returns exactly
what it returns without them.

The functions read a PGen's precomputed node records (``pgen.nodes``: per node
its kind, action bit, condition and effect masks, success and compiled form),
its deterministic step (``pgen.step``) and its cache of applicable children
(``pgen.children``); they never import the search module.
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Iterable, Sequence

__all__ = ["Allowance", "greedy_order", "beam_order", "improve_incumbent", "swap_improve", "move_improve",
           "evaluate_rest"]


class Allowance:
    """Units of work an incumbent strategy may still spend (None: no limit).

    A unit is what costs about one expansion of the branch and bound: a
    prefix a beam extends, a step of the greedy order, a candidate order a
    local improvement evaluates.  PGen gives its rounds what is left of a
    budget in nodes (``max_nodes``), so that the budget bounds the whole
    search's work, deterministically.
    """

    __slots__ = ("left", "spent")

    def __init__(self, left: int | None = None):
        self.left = left
        self.spent = 0

    def spend(self) -> bool:
        """Spend a unit; False (and nothing spent) when none is left."""
        if self.left is not None:
            if self.left <= 0:
                return False
            self.left -= 1
        self.spent += 1
        return True


def evaluate_rest(pgen, ev, stn, rest: Sequence[int], s: int, o: int, above: float) -> tuple[float, float] | None:
    """Push the nodes ``rest`` after the evaluator's and the STN's prefix (whose state is ``s``, open ``o``).

    Returns ``(P(A ∩ G), P(A))`` when the whole is a valid solution worth more
    than ``above``, else None; the evaluator and the STN are left as found.
    """
    node_ids, step, nodes = pgen.node_ids, pgen.step, pgen.nodes
    gpos, gneg = pgen.cm.goal_pos, pgen.cm.goal_neg
    depth = 0
    try:
        pa = ev.p_actions
        for k in rest:
            nxt = step(k, s, o)
            if nxt is None or not stn.push(node_ids[k]):
                return None
            pa = ev.push_compiled(nodes[k].compiled)
            depth += 1
            if pa <= above:
                return None   # P(A) bounds P(A ∩ G) and never increases
            s, o = nxt
        if s & gpos != gpos or s & gneg or o:
            return None
        ps = ev.p_success()
        return (ps, pa) if ps > above else None
    finally:
        for _ in range(depth):
            ev.pop()
            stn.pop()


def swap_improve(pgen, ev, stn, s0: int, o0: int, start: tuple[float, float, tuple[int, ...]],
                 deadline: float | None, passes: int = 3, allowance: Allowance | None = None
                 ) -> tuple[float, float, tuple[int, ...]]:
    """First-improvement adjacent swaps of ``start``'s order: ``(P(A ∩ G), P(A), nodes)``.

    Each pass walks the order once; at position ``i`` it tries the order with
    ``i`` and ``i + 1`` exchanged (the rest kept) and takes it when it is a
    valid solution of larger value.  Stops after ``passes`` passes, a pass
    without change, the deadline, or the ``allowance`` (a unit per candidate).
    ``O(n²)`` pushes per pass for ``n`` nodes.
    """
    node_ids, step = pgen.node_ids, pgen.step
    compiled = tuple(node.compiled for node in pgen.nodes)
    best_ps, best_pa, order = start[0], start[1], list(start[2])
    for _ in range(passes):
        changed = False
        s, o, depth = s0, o0, 0
        try:
            for i in range(len(order) - 1):
                if deadline is not None and time.perf_counter() > deadline:
                    return best_ps, best_pa, tuple(order)
                if allowance is not None and not allowance.spend():
                    return best_ps, best_pa, tuple(order)
                trial = [order[i + 1], order[i], *order[i + 2:]]
                got = evaluate_rest(pgen, ev, stn, trial, s, o, best_ps)
                if got is not None:
                    best_ps, best_pa = got
                    order[i:] = trial
                    changed = True
                # extend the shared prefix by order[i] (a prefix of a valid order: always valid)
                s, o = step(order[i], s, o)
                stn.push(node_ids[order[i]])
                ev.push_compiled(compiled[order[i]])
                depth += 1
        finally:
            for _ in range(depth):
                ev.pop()
                stn.pop()
        if not changed:
            break
    return best_ps, best_pa, tuple(order)


def greedy_order(pgen, ev, stn, s0: int, o0: int, goal_factor, above: float,
                 deadline: float | None, allowance: Allowance | None = None
                 ) -> tuple[float, float, tuple[int, ...]] | None:
    """The greedy order by ``P(A) · goal bound``: ``(P(A ∩ G), P(A), nodes)`` of its best solution, or None.

    From the root, append the applicable and temporally consistent happening
    whose ``P(A) · goal bound`` is largest (the first in node order on ties),
    keeping the best solution met on the way that is worth more than
    ``above``, until nothing left can beat it or the deadline passes.
    """
    node_ids = pgen.node_ids
    compiled = tuple(node.compiled for node in pgen.nodes)
    full = (1 << len(node_ids)) - 1
    children = pgen.children
    best = None
    best_ps = above
    s, o, used = s0, o0, 0
    path: list[int] = []
    try:
        while True:
            if deadline is not None and time.perf_counter() > deadline:
                break
            if allowance is not None and not allowance.spend():
                break
            kids = children(s, o, used)
            pa_here = ev.p_actions
            layer = len(path) + 1
            pick = None
            pick_score = best_ps
            for k, succ, comp, ns, no, nused, sol, remaining, gkey in kids:
                if pa_here * succ <= pick_score:
                    continue
                p = ev.push_compiled(comp)
                if nused == full or goal_factor is None:
                    score = p
                else:
                    score = p * goal_factor(gkey, remaining, layer)
                ev.pop()
                if score > pick_score:
                    if stn.push(node_ids[k]):
                        stn.pop()
                        pick, pick_score = (k, ns, no, nused, sol), score
            if pick is None:
                break
            k, s, o, used, sol = pick
            stn.push(node_ids[k])
            pa = ev.push_compiled(compiled[k])
            path.append(k)
            if sol:
                ps = ev.p_success()
                if ps > best_ps:
                    best_ps, best = ps, (ps, pa, tuple(path))
    finally:
        for _ in path:
            ev.pop()
            stn.pop()
    return best


def move_improve(pgen, ev, stn, s0: int, o0: int, start: tuple[float, float, tuple[int, ...]],
                 deadline: float | None, passes: int = 2, block: int = 3, reach: int = 12,
                 allowance: Allowance | None = None) -> tuple[float, float, tuple[int, ...]]:
    """First-improvement moves of ``start``'s order: ``(P(A ∩ G), P(A), nodes)``.

    A move takes a block of one to ``block`` consecutive nodes and puts it
    elsewhere, the rest in order: earlier (the block starting at ``j > p`` goes
    to position ``p``) or later (the block at ``p`` goes after position ``j``),
    at most ``reach`` positions away.
    The walk goes over the first position ``p`` a move changes, pushing the
    shared prefix once per position; a move is taken when the whole order stays
    a valid solution (applicable, temporally consistent, the goal with nothing
    open) of larger value, and the walk goes on from ``p``.  Stops after
    ``passes`` passes, a pass without change, the deadline, or the ``allowance``
    (a unit per candidate).  ``O(n · reach · b)``
    candidate orders per pass for ``n`` nodes, each evaluated from ``p`` and
    cut as soon as its ``P(A)`` falls to the incumbent's value.
    """
    node_ids, step = pgen.node_ids, pgen.step
    compiled = tuple(node.compiled for node in pgen.nodes)
    best_ps, best_pa, order = start[0], start[1], list(start[2])
    n = len(order)
    for _ in range(passes):
        changed = False
        s, o, depth = s0, o0, 0
        try:
            p = 0
            while p < n - 1:
                if deadline is not None and time.perf_counter() > deadline:
                    return best_ps, best_pa, tuple(order)
                moved = False
                for b in range(1, block + 1):
                    # the block at j moves forward to p
                    for j in range(p + 1, min(n - b, p + reach) + 1):
                        if allowance is not None and not allowance.spend():
                            return best_ps, best_pa, tuple(order)
                        trial = order[j:j + b] + order[p:j] + order[j + b:]
                        got = evaluate_rest(pgen, ev, stn, trial, s, o, best_ps)
                        if got is not None:
                            best_ps, best_pa = got
                            order[p:] = trial
                            moved = changed = True
                            break
                    if moved:
                        break
                    # the block at p moves back, after position j
                    if p + b <= n:
                        for j in range(p + b, min(n, p + b + reach)):
                            if allowance is not None and not allowance.spend():
                                return best_ps, best_pa, tuple(order)
                            trial = order[p + b:j + 1] + order[p:p + b] + order[j + 1:]
                            got = evaluate_rest(pgen, ev, stn, trial, s, o, best_ps)
                            if got is not None:
                                best_ps, best_pa = got
                                order[p:] = trial
                                moved = changed = True
                                break
                    if moved:
                        break
                if moved:
                    continue   # try again from the same position
                # extend the shared prefix by order[p] (a prefix of a valid order: always valid)
                s, o = step(order[p], s, o)
                stn.push(node_ids[order[p]])
                ev.push_compiled(compiled[order[p]])
                depth += 1
                p += 1
        finally:
            for _ in range(depth):
                ev.pop()
                stn.pop()
        if not changed:
            break
    return best_ps, best_pa, tuple(order)


def beam_order(pgen, ev, stn, s0: int, o0: int, goal_factor, above: float, deadline: float | None,
               width: int, allowance: Allowance | None = None) -> tuple[float, float, tuple[int, ...]] | None:
    """A beam search: ``(P(A ∩ G), P(A), nodes)`` of the best solution it meets above ``above``, or None.

    Layer by layer, every prefix of the beam is extended by each applicable,
    temporally consistent happening; a child is kept when its ``P(A) · goal
    bound`` is above the best solution met so far and it is no dead end
    (:meth:`olisipo_pgm.search.PGen.dead_end`), one child per (used nodes,
    deterministic state, open actions) -- the best by that score -- and the
    ``width`` best children make the next beam (ties: the first met).  Solutions
    met on the way are recorded.  The prefixes of one layer are visited in
    sorted order, so that a shared prefix is pushed once; each costs a unit
    of the ``allowance``.  A heuristic: what it returns is only used to prune.
    """
    node_ids = pgen.node_ids
    compiled = tuple(node.compiled for node in pgen.nodes)
    full = (1 << len(node_ids)) - 1
    children, dead_end = pgen.children, pgen.dead_end
    best = None
    best_ps = above
    beam: list[tuple[tuple[int, ...], int, int, int]] = [((), s0, o0, 0)]
    cur: list[int] = []   # the prefix pushed on the evaluator and the STN
    try:
        while beam:
            cand: dict[tuple[int, int, int], tuple] = {}
            for prefix, s, o, used in sorted(beam):
                if deadline is not None and time.perf_counter() > deadline:
                    return best
                if allowance is not None and not allowance.spend():
                    return best
                c = 0
                while c < len(cur) and c < len(prefix) and cur[c] == prefix[c]:
                    c += 1
                while len(cur) > c:
                    cur.pop()
                    ev.pop()
                    stn.pop()
                for k in prefix[c:]:
                    stn.push(node_ids[k])   # it was consistent when the prefix was kept
                    ev.push_compiled(compiled[k])
                    cur.append(k)
                pa_here = ev.p_actions
                layer = len(prefix) + 1
                for k, succ, comp, ns, no, nused, sol, remaining, gkey in children(s, o, used):
                    if pa_here * succ <= best_ps:
                        continue
                    p = ev.push_compiled(comp)
                    if p > best_ps and stn.push(node_ids[k]):
                        if sol:
                            ps = ev.p_success()
                            if ps > best_ps:
                                best_ps, best = ps, (ps, p, prefix + (k,))
                        if nused != full and not dead_end(nused, no, ns):
                            score = p if goal_factor is None else p * goal_factor(gkey, remaining, layer)
                            if score > best_ps:
                                light = (nused, ns, no)
                                old = cand.get(light)
                                if old is None or score > old[0]:
                                    cand[light] = (score, prefix + (k,), ns, no, nused)
                        stn.pop()
                    ev.pop()
            beam = [(pre, s, o, u) for score, pre, s, o, u in heapq.nlargest(width, cand.values(), key=_score)
                    if score > best_ps]
    finally:
        for _ in cur:
            ev.pop()
            stn.pop()
    return best


def _score(entry: tuple) -> float:
    return entry[0]


def improve_incumbent(pgen, ev, stn, s0: int, o0: int, goal_factor, recorded: tuple[float, float, tuple | None],
                      deadline: float | None, greedy: bool = True, floors: Iterable[Sequence[int]] = (),
                      allowance: Allowance | None = None) -> tuple[float, float, tuple[int, ...]] | None:
    """The best of the floors and the greedy order, improved by adjacent swaps; None if not above ``recorded``.

    ``recorded`` is ``(P(A ∩ G), P(A), nodes)`` of the solution the search holds
    (``nodes`` None when it holds none).  ``floors`` (node orders, e.g. the
    previous Γ's suffixes) compete with the greedy order for the start of the
    local improvement; with neither better than ``recorded``, the recorded
    solution itself is improved, and None is returned unless that helps.
    """
    pos = pgen.position
    best = None
    best_ps = recorded[0]
    for i, order in enumerate(floors):
        if i and deadline is not None and time.perf_counter() > deadline:
            break
        ks = [pos.get(n) for n in order]
        if None in ks or len(set(ks)) != len(ks):
            continue
        got = evaluate_rest(pgen, ev, stn, ks, s0, o0, best_ps)
        if got is not None:
            best_ps, best = got[0], (got[0], got[1], tuple(ks))
    if greedy:
        got = greedy_order(pgen, ev, stn, s0, o0, goal_factor, best_ps, deadline, allowance)
        if got is not None:
            best = got
    start = best if best is not None else (recorded if recorded[2] is not None and recorded[0] > 0.0 else None)
    if start is None:
        return None
    improved = swap_improve(pgen, ev, stn, s0, o0, start, deadline, allowance=allowance)
    if best is None and improved[0] <= recorded[0]:
        return None   # the recorded solution itself, unimproved
    return improved
