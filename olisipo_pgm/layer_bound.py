"""The layer-price bound: groups of nodes that touch disjoint facts, competing for layers.

Every happening of an order takes one layer of the plan DBN.  When the rest of
an order must use every unused node (:meth:`olisipo_pgm.structure.NodeStructure.fixed_length`),
its last layer ``N`` is known, and the unused nodes split into *groups* that
read and set disjoint facts (:meth:`~olisipo_pgm.structure.NodeStructure.groups`;
a factory machine's start and end, for example).  ``P(A ∩ G)`` of a completion
is then ``P(A)`` of the prefix times, for each group, the product of its starts'
successes and its facts' chain factors -- a function of the layers its nodes
take (docs/MODEL.md section 3) -- times the drift of the goal facts no unused
node touches.  The groups are coupled only by taking distinct layers.

Relaxing that coupling with a price ``λ_t`` per layer (Lagrangian relaxation)
gives, for any prices, the upper bound in log space::

    Σ_{t in (ℓ, N]} λ_t  +  Σ_g  max over placements P of g in (ℓ, N] of  (log v_g(P) - Σ_{t in P} λ_t)

where a *placement* assigns the group's nodes, in a valid order, to distinct
layers.  A group of more than two nodes is not enumerated: it counts as value
1 on the layers it takes, which the cheapest layers bound.  The prices come from
the linear relaxation of choosing one placement per group with every layer
taken once, solved once per search by HiGHS (:func:`scipy.optimize.linprog`) at
the root; any prices give a valid bound, so a poor solve only loosens it.  On
generated Simple Factory problems the relaxation is within 10^-4 of the
optimum without temporal constraints.

Each group's placements are valued by running the fast evaluator
(:class:`olisipo_pgm.evaluator.IncrementalEvaluator`) on the group's nodes
alone, with idle layers between them, from the group's facts' beliefs, so the
arithmetic is the evaluator's own.  Tables are cached by the group's nodes and
its facts' chain states.  The bound starts answering only after
:data:`ACTIVATE_AFTER` calls of a search (before, it says 1): the searches that
finish quickly never pay for the linear program.

:class:`MinBound` takes the smaller of several bounds, each valid, so the
smaller is too; PGen's default is ``MinBound(GoalBound, LayerPriceBound)``.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Mapping, Sequence

from .compiled import CompiledHappening, CompiledModel, drift
from .pddl import Happening, HappeningKind
from .structure import NodeStructure

__all__ = ["LayerPriceBound", "MinBound", "default_bound", "ACTIVATE_AFTER", "placement_values"]

#: Calls of a search's bound before the layer prices are computed (a search of the paper's
#: configurations makes a few hundred).
ACTIVATE_AFTER = 1000
#: Relative slack on the bound: the groups' values are products computed in another order
#: than the evaluator's, so the computed value of a completion may be a hair above the true one.
SLACK = 1.0 + 1e-9
#: Groups of at most this many nodes are enumerated.
GROUP_LIMIT = 2
#: The bound is not prepared for more layers than this, nor for more placements in all (the
#: tables and the linear program grow with the square of the layers): an SF-32 has 64 layers
#: and 32 · 2016 placements, prepared in about a second.
MAX_LAYERS = 64
MAX_PLACEMENTS = 80_000

_IDLE_HAPPENING = Happening(HappeningKind.INSTANT, "(olisipo-pgm idle layer)")
#: A happening that only lets a layer pass: no conditions, no effects, success 1.
IDLE = CompiledHappening(HappeningKind.INSTANT, _IDLE_HAPPENING.action, _IDLE_HAPPENING, 1.0, (), (), (),
                         0, 0, 0, 0)
_NEG_INF = float("-inf")


def placement_values(cm: CompiledModel, compiled: Sequence[CompiledHappening], order: Sequence[int],
                     beliefs: Mapping[str, float], executing: Sequence[str], facts: Sequence[int],
                     first: int, last: int) -> list[tuple[tuple[int, ...], float]]:
    """Every placement of ``order``'s nodes on layers ``first .. last``, with ``log`` of its value.

    ``order`` lists node indices (into ``compiled``) in the order they must
    come; a placement is an increasing tuple of layers, one per node.  Its value
    is the product of the nodes' successes, of the chain factors of their facts
    over layers ``first - 1 .. last`` (the layer before ``first`` is the one the
    beliefs are at) and of the goal literals among ``facts`` at layer ``last``,
    as the evaluator computes them from ``beliefs`` with ``executing`` open at
    that layer.  Placements of value 0 are left out.
    """
    from .evaluator import IncrementalEvaluator

    problem = cm.problem
    ev = IncrementalEvaluator(problem, cm.model, belief=dict(beliefs), executing=executing)
    goal = [(problem.facts[f], v) for f, v in cm.goal if f in set(facts)]
    if any(v is None for _, v in goal):
        return []
    out: list[tuple[tuple[int, ...], float]] = []
    m = len(order)
    span = last - first + 1
    layers: list[int] = []

    def rec(i: int, layer: int) -> None:
        # `layer` is the next layer to fill (first .. last); `i` the next node of `order`
        left = span - (layer - first)
        if i == m:
            for _ in range(left):
                ev.push_compiled(IDLE)
            p = ev.p_actions
            for name, v in goal:
                q = ev.p_fact(name)
                p *= q if v else 1.0 - q
            for _ in range(left):
                ev.pop()
            if p > 0.0:
                out.append((tuple(layers), math.log(p)))
            return
        if left < m - i:
            return
        # the node at this layer
        if ev.push_compiled(compiled[order[i]]) > 0.0:
            layers.append(layer)
            rec(i + 1, layer + 1)
            layers.pop()
        ev.pop()
        # or an idle layer
        if left > m - i:
            if ev.push_compiled(IDLE) > 0.0:
                rec(i, layer + 1)
            ev.pop()

    rec(0, first)
    return out


class LayerPriceBound:
    """The layer-price bound of one (problem, model, plan graph) (see the module's docstring).

    Parameters
    ----------
    cm : CompiledModel
    happenings : sequence of Happening
        The happening of each node index.
    action_bits : Mapping[str, int]
        The bit of each action in PGen's open-set masks.
    activate_after : int
        Calls of one search before the prices are computed.
    """

    def __init__(self, cm: CompiledModel, happenings: Sequence[Happening], action_bits: Mapping[str, int],
                 activate_after: int = ACTIVATE_AFTER):
        self.cm = cm
        self.happenings = tuple(happenings)
        self.structure = NodeStructure(cm, happenings, action_bits)
        self.compiled = tuple(cm.happening(h) for h in happenings)
        self.activate_after = int(activate_after)
        self._actions = {bit: name for name, bit in action_bits.items()}
        self._tables: dict[tuple, list[tuple[tuple[int, ...], float]]] = {}
        self._goal = {f: v for f, v in cm.goal}
        self._prices: tuple[tuple, list[float] | None] | None = None   # (root and its chains, prices)
        self._groups: dict[int, tuple | bool] = {}   # group nodes -> (order, facts, bits), False: not enumerated

    # -- a group's placements -------------------------------------------------------------------

    def _group_order(self, nodes: int) -> list[int] | None:
        """The order a group's nodes must come in (a start before its end), or None if not enumerated."""
        ks = [k for k in range(self.structure.n) if nodes >> k & 1]
        if len(ks) > GROUP_LIMIT:
            return None
        kind = self.structure.kind
        if len(ks) == 2:
            a, b = ks
            if self.structure.action_bit[a] != self.structure.action_bit[b]:
                return None   # two actions sharing facts: either order may come first
            if kind[a] == 1:
                a, b = b, a
            if kind[a] != 0 or kind[b] != 1:
                return None
            return [a, b]
        return ks

    def _group(self, nodes: int, facts: int):
        """``(order, facts list, action bits)`` of a group, or None when it is not enumerated (cached)."""
        got = self._groups.get(nodes)
        if got is None:
            order = self._group_order(nodes)
            if order is None:
                got = False
            else:
                bits = 0
                for k in order:
                    bits |= self.structure.action_bit[k]
                got = (order, tuple(f for f in range(facts.bit_length()) if facts >> f & 1), bits)
            self._groups[nodes] = got
        return got or None

    def table(self, nodes: int, facts: int, open_mask: int, chains, layer: int, last: int):
        """The placements of a group on the layers after ``layer`` up to ``last``, cached.

        Returns ``(key, placements)`` (``key`` identifies the table) or None
        when the group is not enumerated.
        """
        group = self._groups.get(nodes)
        if group is None:
            group = self._group(nodes, facts)
        if not group:
            return None
        order, fs, bits = group
        group_open = open_mask & bits
        if group_open and len(order) == 2:
            order = order[::-1]   # its action is open: the end comes first (the start opens it again)
        q, lastl, hold_t, hold_f = chains
        held = False
        base = 0
        raw = []
        for f in fs:
            ht, hf, lf = hold_t[f], hold_f[f], lastl[f]
            if ht or hf:
                held = True
            if lf > base:
                base = lf
            raw.append((q[f], lf, ht, hf))
        # the table holds from the latest layer a fact was touched (it drifts from there on its
        # own); a held fact has already paid its stay factors up to `layer`, so then from `layer`
        if held:
            base = layer
        key = (nodes, group_open, tuple(raw), base, last)
        got = self._tables.get(key)
        if got is None:
            cm = self.cm
            names = cm.problem.facts
            beliefs = {names[f]: (q[f] if hold_t[f] or hold_f[f] else drift(q[f], base - lastl[f], cm.pi[f],
                                                                               cm.lam[f])) for f in fs}
            executing = [self._actions[b] for b in self._actions if group_open & b]
            got = placement_values(cm, self.compiled, order, beliefs, executing, fs, base + 1, last)
            if len(self._tables) >= 1 << 16:
                self._tables.clear()
            self._tables[key] = got
        return key, got

    # -- the bound ----------------------------------------------------------------------------

    def prepare(self, chains, root: tuple[int, int, int], deadline: float | None = None) -> bool:
        """Compute the prices for ``root`` now (a search that turned out hard calls it); whether there are any.

        ``chains`` is the chain state of an evaluator at the root.  The prices are
        cached, so every binding for the same root uses them from its next call on.
        Past ``deadline`` (a :func:`time.perf_counter` value) the preparation gives
        up, and the bound stays 1 for this root.
        """
        snapshot = tuple(list(x) for x in chains)
        pkey = (root, tuple(tuple(x) for x in snapshot))
        if self._prices is None or self._prices[0] != pkey:
            self._prices = (pkey, self._compute_prices(snapshot, root, deadline))
        return self._prices[1] is not None

    def prepared(self, root: tuple[int, int, int] | None) -> bool:
        """Whether prices for ``root`` are known (and apply)."""
        return self._prices is not None and self._prices[0][0] == root and self._prices[1] is not None

    def _compute_prices(self, snapshot, root: tuple[int, int, int], deadline: float | None = None
                        ) -> list[float] | None:
        """The prices of the linear relaxation at ``root`` (None when the bound does not apply or time ran out)."""
        structure = self.structure
        used, o, s = root
        if not structure.fixed_length(used, o, s):
            return None
        last = structure.n   # every node is used: the last layer is the number of nodes
        if last > MAX_LAYERS:
            return None
        cols, vals = [], []
        small = 0
        filler = 0
        groups = structure.groups(used)
        if sum(math.comb(last, nodes.bit_count()) for nodes, _ in groups
               if nodes.bit_count() <= GROUP_LIMIT) > MAX_PLACEMENTS:
            return None
        for nodes, facts in groups:
            if deadline is not None and time.perf_counter() > deadline:
                return None
            got = self.table(nodes, facts, o, snapshot, 0, last)
            if got is None:
                filler += nodes.bit_count()
                continue
            for layers, v in got[1]:
                cols.append((small, layers))
                vals.append(v)
            small += 1
        if not small:
            return None
        left = None if deadline is None else deadline - time.perf_counter()
        if left is not None and left <= 0.0:
            return None
        return _solve_prices(cols, vals, small, filler, last, left)

    def bind(self, chains, root: tuple[int, int, int] | None = None
             ) -> Callable[[tuple[int, int, int], int, int], float]:
        """Return ``factor((used, open, state), remaining, layer)`` (see :class:`olisipo_pgm.bounds.Bound`).

        ``root`` is the search's root ``(used, open, state)``, at the evaluator's
        layer 0; without it the bound is 1 throughout.
        """
        structure = self.structure
        n = structure.n
        snapshot = tuple(list(x) for x in chains)   # the root's chain state, for the prices
        state = {"calls": 0, "prices": None, "active": root is not None}
        best_cache: dict[tuple, float] = {}
        suffix: list[float] = []
        table = self.table

        def prices():
            pkey = (root, tuple(tuple(x) for x in snapshot))
            if self._prices is None or self._prices[0] != pkey:
                self._prices = (pkey, self._compute_prices(snapshot, root))
            return self._prices[1]

        def factor(key: tuple[int, int, int], remaining: int, layer: int) -> float:
            if not state["active"]:
                return 1.0
            state["calls"] += 1
            lam = state["prices"]
            if lam is None:
                cached = self._prices
                if state["calls"] < self.activate_after and not (
                        cached is not None and cached[0][0] == root and cached[1] is not None):
                    return 1.0   # (a bind of the same search whose prices are known uses them at once)
                lam = prices()
                if lam is None:
                    state["active"] = False
                    return 1.0
                state["prices"] = lam
                suffix[:] = [0.0] * (n + 2)
                for t in range(n, 0, -1):
                    suffix[t] = suffix[t + 1] + lam[t]
            used, o, s = key
            last = n
            total = suffix[layer + 1] if layer + 1 <= n else 0.0
            filler = 0
            touched = 0
            for nodes, facts in structure.groups(used):
                touched |= facts
                got = table(nodes, facts, o, chains, layer, last)
                if got is None:
                    filler += nodes.bit_count()
                    continue
                tkey, placements = got
                ck = (tkey, layer)
                best = best_cache.get(ck)
                if best is None:
                    best = _NEG_INF
                    for layers, v in placements:
                        if layers[0] > layer:
                            x = v
                            for t in layers:
                                x -= lam[t]
                            if x > best:
                                best = x
                    if len(best_cache) >= 1 << 16:
                        best_cache.clear()
                    best_cache[ck] = best
                if best == _NEG_INF:
                    return 0.0   # the group has no placement of positive value
                total += best
            if filler:
                free = sorted(lam[t] for t in range(layer + 1, last + 1))
                total -= sum(free[:filler])
            # goal facts no unused node touches: their drift to the last layer, exactly
            q, lastl, hold_t, hold_f = chains
            cm = self.cm
            for f, v in cm.goal:
                if touched >> f & 1:
                    continue
                if v is None:
                    return 0.0
                qf = q[f] if hold_t[f] or hold_f[f] else drift(q[f], last - lastl[f], cm.pi[f], cm.lam[f])
                x = qf if v else 1.0 - qf
                if x <= 0.0:
                    return 0.0
                total += math.log(x)
            if total > 0.0:
                return 1.0
            return math.exp(total) * SLACK

        return factor


def _solve_prices(cols, vals, groups: int, filler: int, last: int, seconds: float | None = None
                  ) -> list[float] | None:
    """Layer prices ``λ[1..last]`` from the linear relaxation (index 0 unused), or None if it fails."""
    import numpy as np
    from scipy.optimize import linprog
    from scipy.sparse import coo_matrix

    rows, cidx = [], []
    for j, (g, layers) in enumerate(cols):
        for t in layers:
            rows.append(t - 1)
            cidx.append(j)
        rows.append(last + g)
        cidx.append(j)
    nc = len(cols)
    # filler columns: one per layer, value 0, taking that layer; their count is `filler`
    for t in range(last):
        rows.append(t)
        cidx.append(nc + t)
        rows.append(last + groups)
        cidx.append(nc + t)
    a = coo_matrix((np.ones(len(rows)), (rows, cidx)), shape=(last + groups + 1, nc + last)).tocsr()
    b = np.concatenate([np.ones(last + groups), [float(filler)]])
    c = -np.concatenate([np.array(vals, dtype=float), np.zeros(last)])
    try:
        options = {} if seconds is None else {"time_limit": max(seconds, 1e-3)}
        res = linprog(c, A_eq=a, b_eq=b, bounds=(0, None), method="highs", options=options)
    except (ValueError, RuntimeError):
        return None
    if res.status != 0 or res.eqlin is None:
        return None
    y = res.eqlin.marginals
    return [0.0] + [-float(x) for x in y[:last]]


class MinBound:
    """The smallest of several bounds (each valid, so the smallest is).

    Parameters
    ----------
    *bounds
        Objects with ``bind(chains[, root])`` (:class:`olisipo_pgm.bounds.Bound`).
    """

    def __init__(self, *bounds):
        self.bounds = bounds

    def guide(self, chains, root: tuple[int, int, int] | None = None):
        """The factor the incumbent strategies rank children by: the first prepared bound's, else the first's.

        A guide need not be the tightest bound, only a good and cheap estimate:
        once a bound has been prepared (the layer prices), it alone guides.
        """
        for b in self.bounds:
            prepared = getattr(b, "prepared", None)
            if prepared is not None and prepared(root):
                return _bind(b, chains, root)
        return _bind(self.bounds[0], chains, root)

    def prepare(self, chains, root: tuple[int, int, int], deadline: float | None = None) -> bool:
        """Prepare every bound that can be (see :meth:`LayerPriceBound.prepare`)."""
        got = False
        for b in self.bounds:
            prepare = getattr(b, "prepare", None)
            if prepare is not None:
                got = prepare(chains, root, deadline) or got
        return got

    def bind(self, chains, root: tuple[int, int, int] | None = None):
        factors = [_bind(b, chains, root) for b in self.bounds]
        if len(factors) == 1:
            return factors[0]
        first, rest = factors[0], factors[1:]

        def factor(key: tuple[int, int, int], remaining: int, layer: int) -> float:
            x = first(key, remaining, layer)
            for f in rest:
                if x <= 0.0:
                    break
                y = f(key, remaining, layer)
                if y < x:
                    x = y
            return x

        return factor


def _bind(bound, chains, root):
    try:
        return bound.bind(chains, root=root)
    except TypeError:
        return bound.bind(chains)


def default_bound(cm: CompiledModel, happenings: Sequence[Happening], action_bits: Mapping[str, int]) -> MinBound:
    """PGen's default bound: the smaller of :class:`~olisipo_pgm.bounds.GoalBound` and :class:`LayerPriceBound`."""
    from .bounds import GoalBound

    return MinBound(GoalBound(cm, happenings, action_bits), LayerPriceBound(cm, happenings, action_bits))
