"""The offline phase: the partially-ordered plan Π and its relaxation Π^f.

A time-triggered plan becomes a graph over its happenings (docs/MODEL.md section
5; Lima et al. 2020): node 0 is the plan start, nodes ``1..N`` the plan's
happenings in time order.  Edges carry STN bounds ``lower <= t(target) -
t(source) <= upper``; a *strict* lower bound means ``lower < Δ`` (the
infinitesimal ε of PDDL 2.1).  Edge kinds:

``causal``
    For each condition of a happening ``n`` (a start's at-start and over-all
    conditions, an end's at-end conditions, an instantaneous action's
    precondition): from the latest earlier happening whose effect establishes it
    (a delete for a negative condition); bounds ``(0, inf)``, strict.
``interference``
    From every earlier happening ``p`` to ``n`` when ``n`` deletes a positive
    condition of ``p``, adds a negative condition of ``p``, or undoes one of
    ``p``'s effects.  ``p``'s conditions are its at-start ones for a start, the
    at-end plus over-all ones for an end, the precondition for an
    instantaneous action.  Bounds ``(0, inf)``, strict.
``duration``
    From a start to its end, ``[dmin, dmax]``.
``start``
    From node 0 to a happening that no other edge reaches, ``[0, inf)``.

Every edge of every kind is kept (the original kept one per source node); one
networkx edge per (source, target, kind) records in ``facts`` every literal
that caused it.  Π^f (:func:`relax`) drops the causal edges.

:class:`IncrementalSTN` checks the temporal consistency of a growing prefix of
nodes exactly: bounds become integers (scaled by the common denominator of the
decimal bounds) and ε becomes one unit below the scale, so a cycle is negative
exactly when its weight is negative in the ordered field ``Q[ε]``.

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem
>>> from olisipo_pgm.planning import parse_plan_text
>>> p = load_problem(*bundled("sf3").pddl_paths())
>>> plan = parse_plan_text("0: (go_maintain_machine m1) [1]\\n0: (go_maintain_machine m2) [1]", p)
>>> g = build_plan_graph(p, plan)
>>> [(u, v, k) for u, v, k in g.graph.edges(keys=True)]
[(0, 1, 'start'), (0, 2, 'start'), (1, 3, 'duration'), (2, 4, 'duration')]
>>> stn = IncrementalSTN(g)
>>> stn.push(1), stn.push(3), stn.push(2), stn.push(4)
(True, True, True, True)
>>> is_consistent(g, [3, 1])
False
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction

import networkx as nx

from .errors import InputError
from .pddl import GroundProblem, Happening, HappeningKind, Literal
from .planning import TimedPlan

__all__ = [
    "EDGE_KINDS",
    "PlanGraph",
    "build_plan_graph",
    "relax",
    "IncrementalSTN",
    "is_consistent",
    "to_dot",
    "graph_to_json",
]

#: The edge kinds, in the order they are drawn and listed.
EDGE_KINDS = ("causal", "interference", "duration", "start")

INF = math.inf


@dataclass(frozen=True, slots=True)
class PlanGraph:
    """Π (or Π^f when ``relaxed``): a networkx ``MultiDiGraph`` over the plan's happenings.

    Attributes
    ----------
    graph : networkx.MultiDiGraph
        Node 0 is the plan start (``happening`` None, ``time`` 0.0); nodes ``1..N``
        are the happenings in plan time order with attributes ``happening`` and
        ``time``.  Edge key = kind; edge attributes ``kind``, ``lower``, ``upper``
        (may be ``inf``), ``strict`` and ``facts`` (the literals behind it).
    relaxed : bool
        True for Π^f.
    """

    graph: nx.MultiDiGraph
    relaxed: bool = False

    def happening(self, node: int) -> Happening:
        """Return the happening of a node (:class:`~olisipo_pgm.errors.InputError` for node 0)."""
        h = self.graph.nodes[node]["happening"]
        if h is None:
            raise InputError("node 0 is the plan start, not a happening")
        return h

    def time(self, node: int) -> float:
        """Return the node's time in the plan."""
        return self.graph.nodes[node]["time"]

    def nodes(self) -> tuple[int, ...]:
        """Return the happening nodes ``1..N``."""
        return tuple(n for n in sorted(self.graph.nodes) if n != 0)

    def order(self) -> tuple[Happening, ...]:
        """Return the happenings in the plan's own order."""
        return tuple(self.happening(n) for n in self.nodes())

    def nodes_of(self, happening: Happening) -> tuple[int, ...]:
        """Return the nodes whose happening is ``happening`` (an action may occur more than once)."""
        return tuple(n for n in self.nodes() if self.graph.nodes[n]["happening"] == happening)

    def edges(self, kind: str | None = None) -> list[tuple[int, int, dict]]:
        """Return ``(source, target, attrs)`` for every edge (of one kind), sorted."""
        out = [(u, v, d) for u, v, k, d in self.graph.edges(keys=True, data=True)
               if kind is None or k == kind]
        return sorted(out, key=lambda e: (e[0], e[1], EDGE_KINDS.index(e[2]["kind"])))

    def count(self, kind: str) -> int:
        """Return the number of edges of ``kind``."""
        return sum(1 for _, _, k in self.graph.edges(keys=True) if k == kind)

    def __len__(self) -> int:
        return self.graph.number_of_nodes()


def _conditions_as_consumer(problem: GroundProblem, h: Happening) -> tuple[Literal, ...]:
    """Conditions that a causal edge must support: a start's at-start and over-all ones."""
    a = problem.actions[h.action]
    if h.kind is HappeningKind.START:
        return tuple(dict.fromkeys(a.start_conditions + a.overall_conditions))
    return problem.conditions(h)


def _conditions_as_victim(problem: GroundProblem, h: Happening) -> tuple[Literal, ...]:
    """Conditions an interfering later happening may break: an end's at-end and over-all ones."""
    a = problem.actions[h.action]
    if h.kind is HappeningKind.END:
        return tuple(dict.fromkeys(a.end_conditions + a.overall_conditions))
    return problem.conditions(h)


def _add(g: nx.MultiDiGraph, u: int, v: int, kind: str, lower: float, upper: float, strict: bool,
         fact: str | None) -> None:
    if g.has_edge(u, v, key=kind):
        if fact is not None and fact not in g.edges[u, v, kind]["facts"]:
            g.edges[u, v, kind]["facts"] += (fact,)
        return
    g.add_edge(u, v, key=kind, kind=kind, lower=float(lower), upper=float(upper), strict=strict,
               facts=() if fact is None else (fact,))


def build_plan_graph(problem: GroundProblem, plan: TimedPlan) -> PlanGraph:
    """Build Π for a time-triggered plan.

    Parameters
    ----------
    problem : GroundProblem
    plan : TimedPlan
        Usually validated already; any plan of the problem's actions works.

    Returns
    -------
    PlanGraph

    Examples
    --------
    >>> from olisipo_pgm.data import bundled
    >>> from olisipo_pgm.pddl import load_problem
    >>> from olisipo_pgm.planning import make_planner
    >>> p = load_problem(*bundled("af3").pddl_paths())
    >>> g = build_plan_graph(p, make_planner("tamer").plan(p))
    >>> len(g), g.count("duration"), g.count("causal") > 0, g.count("interference") > 0
    (11, 5, True, True)
    """
    planned = plan.happenings(problem)
    g = nx.MultiDiGraph()
    g.add_node(0, happening=None, time=0.0)
    happs: list[Happening | None] = [None]
    open_start: dict[int, int] = {}  # plan step -> its start node
    for n, x in enumerate(planned, 1):
        h, step = x.happening, x.step
        g.add_node(n, happening=h, time=float(x.time))
        happs.append(h)
        if h.kind is HappeningKind.START:
            open_start[step] = n
        elif h.kind is HappeningKind.END:
            lo, hi = problem.actions[h.action].duration
            _add(g, open_start.pop(step), n, "duration", lo, hi, False, None)

    effects = [() if h is None else problem.effects(h) for h in happs]
    victims = [() if h is None else _conditions_as_victim(problem, h) for h in happs]
    for n in range(1, len(happs)):
        h = happs[n]
        # causal: the latest earlier happening establishing each condition
        for lit in _conditions_as_consumer(problem, h):
            for m in range(n - 1, 0, -1):
                if lit in effects[m]:
                    _add(g, m, n, "causal", 0.0, INF, True, str(lit))
                    break
        # interference: n breaks a condition of p, or undoes one of p's effects
        mine = effects[n]
        if not mine:
            continue
        undo = {e.negated() for e in mine}  # the literals that n makes false
        for p in range(1, n):
            for lit in victims[p]:
                if lit in undo:
                    _add(g, p, n, "interference", 0.0, INF, True, str(lit))
            for eff in effects[p]:
                if eff in undo:
                    _add(g, p, n, "interference", 0.0, INF, True, str(eff))
    _connect_start(g)
    return PlanGraph(g, relaxed=False)


def _connect_start(g: nx.MultiDiGraph) -> None:
    for n in sorted(g.nodes):
        if n != 0 and g.in_degree(n) == 0:
            _add(g, 0, n, "start", 0.0, INF, False, None)


def relax(graph: PlanGraph) -> PlanGraph:
    """Return Π^f: Π without its causal edges (a node left unreached gets a ``start`` edge).

    >>> from olisipo_pgm.data import bundled
    >>> from olisipo_pgm.pddl import load_problem
    >>> from olisipo_pgm.planning import make_planner
    >>> p = load_problem(*bundled("af3").pddl_paths())
    >>> pf = relax(build_plan_graph(p, make_planner("tamer").plan(p)))
    >>> pf.relaxed, pf.count("causal")
    (True, 0)
    """
    g = graph.graph.copy()
    g.remove_edges_from([(u, v, k) for u, v, k in list(g.edges(keys=True)) if k == "causal"])
    _connect_start(g)
    return PlanGraph(g, relaxed=True)


# ------------------------------------------------------------------------------------------------
# Simple temporal network, checked incrementally
# ------------------------------------------------------------------------------------------------


class IncrementalSTN:
    """Temporal consistency of an ordered prefix of graph nodes.

    Constraints: ``t(prev) <= t(new)`` between consecutive nodes of the prefix,
    plus every edge of the graph whose two endpoints are in the prefix.  Edges
    with an endpoint outside the prefix are ignored (skipped or already
    dispatched happenings).

    Bounds are exact: each finite bound is read as the decimal it prints as,
    scaled by the common denominator ``D`` to an integer, then multiplied by
    ``K`` (more than the number of nodes); a strict lower bound subtracts 1, an
    exact infinitesimal ε = 1/K.  A simple cycle has at most ``K - 1`` strict
    edges, so its integer weight is negative exactly when its weight in
    ``Q[ε]`` is.

    The check keeps a feasible potential (a schedule) and repairs it on each
    push by the incremental negative-cycle detection of Cotton and Maler (2006):
    a push costs the degree of the new node when the schedule needs no repair,
    and touches only the nodes whose times must move otherwise.  :meth:`pop`
    undoes a push exactly from a log.

    >>> from olisipo_pgm.data import bundled
    >>> from olisipo_pgm.pddl import load_problem
    >>> from olisipo_pgm.planning import make_planner
    >>> p = load_problem(*bundled("af3").pddl_paths())
    >>> g = relax(build_plan_graph(p, make_planner("tamer").plan(p)))
    >>> stn = IncrementalSTN(g)
    >>> all(stn.push(n) for n in g.nodes())
    True
    >>> stn.pop(); len(stn.prefix())
    9
    """

    __slots__ = ("graph", "_out", "_in", "_pi", "_in_prefix", "_prefix", "_logs", "_scale")

    def __init__(self, graph: PlanGraph):
        self.graph = graph
        g = graph.graph
        n_nodes = max(g.nodes) + 1 if g.number_of_nodes() else 1
        bounds = [Fraction(repr(float(d[b]))) for _, _, d in g.edges(data=True)
                  for b in ("lower", "upper") if math.isfinite(d[b])]
        denom = math.lcm(1, *(b.denominator for b in bounds))
        k = n_nodes + 2
        self._scale = (denom, k)
        # _out[u]: (v, w) meaning t(v) - t(u) <= w (integer units of 1/(denom*k))
        self._out: list[list[tuple[int, int]]] = [[] for _ in range(n_nodes)]
        self._in: list[list[tuple[int, int]]] = [[] for _ in range(n_nodes)]
        for u, v, d in g.edges(data=True):
            if math.isfinite(d["upper"]):
                self._arc(u, v, int(Fraction(repr(float(d["upper"]))) * denom) * k)
            if math.isfinite(d["lower"]):
                w = -int(Fraction(repr(float(d["lower"]))) * denom) * k - (1 if d["strict"] else 0)
                self._arc(v, u, w)
            elif d["lower"] != -INF:
                raise InputError(f"edge {u}->{v}: lower bound {d['lower']} is not finite")
        self._pi: list[int] = [0] * n_nodes
        self._in_prefix = [False] * n_nodes
        self._prefix: list[int] = []
        self._logs: list[list[tuple[int, int]]] = []

    def _arc(self, u: int, v: int, w: int) -> None:
        self._out[u].append((v, w))
        self._in[v].append((u, w))

    def prefix(self) -> tuple[int, ...]:
        """Return the nodes pushed so far, in order."""
        return tuple(self._prefix)

    def __len__(self) -> int:
        return len(self._prefix)

    def __contains__(self, node: int) -> bool:
        return 0 <= node < len(self._in_prefix) and self._in_prefix[node]

    def push(self, node: int) -> bool:
        """Append ``node``; return True if the prefix stays consistent (else leave it unchanged).

        Raises
        ------
        InputError
            If the node is already in the prefix or not in the graph.
        """
        if not 0 <= node < len(self._in_prefix) or node not in self.graph.graph:
            raise InputError(f"node {node} is not in the plan graph")
        if self._in_prefix[node]:
            raise InputError(f"node {node} is already in the prefix")
        pi, inp = self._pi, self._in_prefix
        log: list[tuple[int, int]] = [(node, pi[node])]
        prev = self._prefix[-1] if self._prefix else None
        # arcs between the new node and the prefix; the order adds t(prev) - t(node) <= 0
        outs = [(v, w) for v, w in self._out[node] if inp[v]]
        ins = [(u, w) for u, w in self._in[node] if inp[u]]
        if prev is not None:
            outs.append((prev, 0))
        # the latest time the incoming arcs allow, or the earliest the outgoing ones need
        if ins:
            pi[node] = min(pi[u] + w for u, w in ins)
        elif outs:
            pi[node] = max(pi[v] - w for v, w in outs)
        else:
            pi[node] = 0
        inp[node] = True
        self._prefix.append(node)
        for v, w in outs:
            if pi[v] > pi[node] + w and not self._repair(node, v, w, log):
                self._undo(log)
                inp[node] = False
                self._prefix.pop()
                return False
        self._logs.append(log)
        return True

    def _repair(self, u: int, v: int, w: int, log: list[tuple[int, int]]) -> bool:
        """Restore feasibility after arc u->v (weight w); False if it closes a negative cycle."""
        pi, inp, out = self._pi, self._in_prefix, self._out
        prefix = self._prefix
        pos = {n: i for i, n in enumerate(prefix)}
        gamma = {v: pi[u] + w - pi[v]}
        heap = [(gamma[v], v)]
        done: set[int] = set()
        new_pi: dict[int, int] = {}
        while heap:
            g, s = heapq.heappop(heap)
            if s in done or g != gamma.get(s):
                continue
            if s == u:
                return False  # the decrease came back to u: a negative cycle through u->v
            done.add(s)
            new_pi[s] = pi[s] + g
            arcs = [(t, wt) for t, wt in out[s] if inp[t]]
            i = pos[s]
            if i > 0:
                arcs.append((prefix[i - 1], 0))
            for t, wt in arcs:
                if t in done:
                    continue
                cand = new_pi[s] + wt - pi[t]
                if cand < 0 and cand < gamma.get(t, 0):
                    gamma[t] = cand
                    heapq.heappush(heap, (cand, t))
        for s, val in new_pi.items():
            log.append((s, pi[s]))
            pi[s] = val
        return True

    def _undo(self, log: list[tuple[int, int]]) -> None:
        for s, old in reversed(log):
            self._pi[s] = old

    def pop(self) -> None:
        """Remove the last pushed node, restoring the state before its push."""
        if not self._prefix:
            raise IndexError("pop from an empty prefix")
        node = self._prefix.pop()
        self._in_prefix[node] = False
        self._undo(self._logs.pop())

    def _reduced_arcs(self) -> dict[int, list[tuple[int, int]]]:
        """The prefix's arcs (edges between prefix nodes and the order's ``t(prev) <= t(next)``), reduced.

        Weights are reduced by the kept potential (a schedule: ``π(v) <= π(u) + w``
        on every arc), so they are non-negative and Dijkstra applies.
        """
        inp, pi, out = self._in_prefix, self._pi, self._out
        prefix = self._prefix
        succ: dict[int, list[tuple[int, int]]] = {}
        for i, u in enumerate(prefix):
            arcs = [(v, w + pi[u] - pi[v]) for v, w in out[u] if inp[v]]
            if i:
                prev = prefix[i - 1]
                arcs.append((prev, pi[u] - pi[prev]))   # t(prev) - t(u) <= 0, reduced
            succ[u] = arcs
        return succ

    def _distances(self, x: int, succ: dict[int, list[tuple[int, int]]]) -> dict[int, int]:
        """``d(x, y)`` for every prefix node ``y`` that has one: the least ``w`` with ``t(y) - t(x) <= w``."""
        pi = self._pi
        dist = {x: 0}
        heap = [(0, x)]
        done: set[int] = set()
        while heap:
            d, u = heapq.heappop(heap)
            if u in done:
                continue
            done.add(u)
            for v, w in succ[u]:
                nd = d + w
                if nd < dist.get(v, nd + 1):
                    dist[v] = nd
                    heapq.heappush(heap, (nd, v))
        return {y: d - pi[x] + pi[y] for y, d in dist.items()}

    def projection(self, nodes: Sequence[int]) -> tuple[int | None, ...]:
        """Return the prefix's tightest constraints between ``nodes``: ``d(x, y)`` for each ordered pair.

        ``d(x, y)`` is the smallest ``w`` with ``t(y) - t(x) <= w`` implied by the
        prefix's constraints (the edges between prefix nodes and the order's
        ``t(prev) <= t(next)``), in the STN's integer units, or None when no such
        bound exists.  The pairs come row by row, ``x`` then ``y`` in the order
        given, ``x != y``.  (The projection of an STN on a subset of its
        variables is the STN of these shortest paths.)

        Raises
        ------
        InputError
            If a node is not in the prefix.
        """
        inp = self._in_prefix
        for x in nodes:
            if not (0 <= x < len(inp) and inp[x]):
                raise InputError(f"node {x} is not in the prefix")
        succ = self._reduced_arcs()
        got: list[int | None] = []
        for x in nodes:
            dist = self._distances(x, succ)
            got.extend(dist.get(y) for y in nodes if y != x)
        return tuple(got)

    def future_projection(self, later) -> tuple[tuple[int, ...], tuple[int | None, ...]] | None:
        """What of the prefix can constrain the nodes that may follow it, or None when nothing can.

        ``later`` holds the graph nodes that may follow the prefix (a container
        of node ids).  Every node that follows is scheduled at or after the last
        node ``l`` of the prefix.  A constraint between a prefix node ``u`` and a
        later node ``v`` is an upper bound on ``t(v)`` (an arc ``u -> v``, or an
        arc ``v -> u``'s lower bound), which may bind whatever the prefix, or a
        lower bound ``t(v) >= t(u) - w`` (an arc ``v -> u`` of weight ``w``),
        which ``t(v) >= t(l)`` implies in every schedule of the prefix unless
        ``d(l, u) > w``.  The prefix nodes with a constraint that may bind make
        the *frontier* ``F``; with ``F`` empty, what follows is feasible or not
        whatever the prefix's schedule (shift it late enough), so None is
        returned.  Otherwise ``(F + (l,), projection(F + (l,)))``: two prefixes
        with the same value admit exactly the same schedules of what follows,
        which PGen uses to merge prefixes (docs/MODEL.md section 9.5).
        """
        prefix = self._prefix
        if not prefix:
            return None
        inp, out, inn = self._in_prefix, self._out, self._in
        last = prefix[-1]
        succ = self._reduced_arcs()
        from_last = None
        frontier = []
        for u in prefix:
            if u == last:
                continue
            binds = any(not inp[v] and v in later for v, _ in out[u])   # t(v) - t(u) <= w: an upper bound
            if not binds:
                for v, w in inn[u]:   # t(u) - t(v) <= w: t(v) >= t(u) - w
                    if not inp[v] and v in later:
                        if from_last is None:
                            from_last = self._distances(last, succ)
                        d = from_last.get(u)
                        if d is None or d > w:
                            binds = True
                            break
            if binds:
                frontier.append(u)
        if not frontier:
            return None
        frontier.append(last)
        got: list[int | None] = []
        for x in frontier:
            dist = from_last if x == last and from_last is not None else self._distances(x, succ)
            got.extend(dist.get(y) for y in frontier if y != x)
        return tuple(frontier), tuple(got)

    def schedule(self) -> dict[int, float]:
        """Return times satisfying every constraint of the prefix (ε taken as 1/K of a unit)."""
        denom, k = self._scale
        return {n: self._pi[n] / (denom * k) for n in self._prefix}


def is_consistent(graph: PlanGraph, order: Sequence[int]) -> bool:
    """Return whether the ordered nodes are temporally consistent (see :class:`IncrementalSTN`)."""
    stn = IncrementalSTN(graph)
    return all(stn.push(n) for n in order)


# ------------------------------------------------------------------------------------------------
# Export
# ------------------------------------------------------------------------------------------------


def _bound(x: float) -> str:
    return "inf" if x == INF else f"{x:g}"


def _interval(d: dict) -> str:
    lo = f"({_bound(d['lower'])}" if d["strict"] else f"[{_bound(d['lower'])}"
    hi = f"{_bound(d['upper'])})" if d["upper"] == INF else f"{_bound(d['upper'])}]"
    return f"{lo}, {hi}"


_DOT_STYLE = {
    "causal": 'color="#1f77b4"',
    "interference": 'color="#d62728", style=dashed',
    "duration": 'color="#2ca02c", penwidth=2',
    "start": 'color="#7f7f7f", style=dotted',
}


def _dot_quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def to_dot(graph: PlanGraph) -> str:
    """Return Graphviz DOT text for the graph (edge colour by kind, labels with STN bounds).

    >>> from olisipo_pgm.data import bundled
    >>> from olisipo_pgm.pddl import load_problem
    >>> from olisipo_pgm.planning import parse_plan_text
    >>> p = load_problem(*bundled("sf3").pddl_paths())
    >>> dot = to_dot(build_plan_graph(p, parse_plan_text("0: (go_maintain_machine m1) [1]", p)))
    >>> dot.splitlines()[0], 'n1 -> n2 [label="duration [1, 1]"' in dot
    ('digraph plan {', True)
    """
    name = "relaxed_plan" if graph.relaxed else "plan"
    lines = [f"digraph {name} {{", "  rankdir=LR;", '  node [shape=box, fontname="Helvetica"];']
    for n in sorted(graph.graph.nodes):
        attrs = graph.graph.nodes[n]
        label = "plan start" if attrs["happening"] is None else f"{n}: {attrs['happening']}"
        # two lines: DOT's "\n" escape goes in after quoting, so it is not escaped itself
        text = _dot_quote(label)[:-1] + "\\nt=" + format(attrs["time"], "g") + '"'
        lines.append(f"  n{n} [label={text}];")
    for u, v, d in graph.edges():
        label = f"{d['kind']} {_interval(d)}"
        lines.append(f"  n{u} -> n{v} [label={_dot_quote(label)}, {_DOT_STYLE[d['kind']]}];")
    lines.append("}")
    return "\n".join(lines) + "\n"


def graph_to_json(graph: PlanGraph) -> dict:
    """Return ``{"nodes": [...], "edges": [...]}`` with ``upper`` inf as None (JSON null)."""
    nodes = [{"id": n, "happening": None if graph.graph.nodes[n]["happening"] is None
              else str(graph.graph.nodes[n]["happening"]), "time": graph.graph.nodes[n]["time"]}
             for n in sorted(graph.graph.nodes)]
    edges = [{"source": u, "target": v, "kind": d["kind"], "lower": d["lower"],
              "upper": None if d["upper"] == INF else d["upper"], "strict": d["strict"],
              "facts": list(d["facts"])}
             for u, v, d in graph.edges()]
    return {"relaxed": graph.relaxed, "nodes": nodes, "edges": edges}
