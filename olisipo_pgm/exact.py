"""Exact ``P(A)`` and ``P(A ∩ G)`` of a plan DBN, by variable elimination (pgmpy) or tensor contraction.

Both are *joint* probabilities of evidence.  A pgmpy query given evidence is
normalised (and silently so when the evidence is impossible), so the
variable-elimination method never conditions: it appends to a copy of the
network a deterministic chain of indicator nodes, ``e_1 = [X_1 = x_1]``,
``e_k = e_(k-1) AND [X_k = x_k]``, one per evidence variable, and a last one
``g = e_m AND goal``; then ``P(A) = P(e_m = 1)`` and ``P(A ∩ G) = P(e_m = 1,
g = 1)`` are read from one unconditioned query of the marginal of ``(e_m, g)``
(which sums to one, so pgmpy's normalisation changes nothing).  The
elimination order is a greedy min-fill order of the moral graph, computed here.

The second method contracts every CPD table, sliced at the evidence, with
``opt_einsum`` into one number (no pgmpy inference at all).

The third, ``agrum``, is an independent engine: the same network is built as a
pyAgrum ``BayesNet`` and evaluated by its junction-tree ``LazyPropagation``
(``evidenceProbability()`` is ``P(A)``; ``P(A ∩ G)`` is ``P(A)`` times the
posterior of the goal node).  It needs the optional extra ``agrum``
(``pip install "olisipo_pgm[agrum]"``).  :data:`METHODS` is the one table of
exact methods; the library, ``olisipo evaluate --method`` and
``verification/cross_check.py`` all read it.

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem, Happening
>>> from olisipo_pgm.model import load_model
>>> b = bundled("sf3/p1")
>>> problem = load_problem(*b.pddl_paths())
>>> model = load_model(b.model, problem)
>>> order = [Happening.parse(t) for t in ("start (go_maintain_machine m1)", "end (go_maintain_machine m1)")]
>>> r = evaluate_exact(problem, model, order, pruned=False)
>>> round(r.p_actions, 12), round(r.p_success, 12)  # m2, m3 maintained only by spontaneous change
(0.735, 0.00142532964)
"""

from __future__ import annotations

import heapq
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from .dbn import PlanDBN, build_dbn, build_pruned_dbn, prune, release_open_actions
from .errors import InputError
from .model import ProbabilityModel
from .pddl import GroundProblem, Happening
from .registry import Entry, Registry

__all__ = ["ExactEvaluation", "ExactMethod", "evaluate_dbn", "evaluate_exact", "joint_probability", "METHODS",
           "exact_method", "available_methods", "register_method", "import_pyagrum"]


@dataclass(frozen=True, slots=True)
class ExactEvaluation:
    """Exact ``P(A)`` and ``P(A ∩ G)`` and the size of the network they were computed on."""

    p_actions: float
    p_success: float
    nodes: int
    edges: int
    method: str
    pruned: bool


def _quiet_pgmpy() -> None:
    from .dbn import import_pgmpy

    import_pgmpy()
    from pgmpy import config

    config.set_show_progress(False)


def _min_fill_order(scopes: Iterable[Sequence[str]], keep: Iterable[str]) -> list[str]:
    """A greedy min-fill elimination order of every variable but ``keep`` (ties: fewest neighbours)."""
    return _min_fill(scopes, keep)[0]


def _ve_scopes(dbn) -> tuple[list[list[str]], list[str]]:
    """The factor scopes :func:`_joint_ve` eliminates (families and the evidence chain), and its query."""
    scopes = [[n, *dbn.parents[n]] for n in dbn.nodes]
    prev = None
    for k, x in enumerate(sorted(dbn.evidence, key=dbn.nodes.index)):
        name = f"__evidence_{k}"
        scopes.append([name, x] if prev is None else [name, prev, x])
        prev = name
    if prev is None:
        prev = "__evidence_0"
        scopes.append([prev])
    query = [prev]
    if dbn.goal is not None:
        scopes.append(["__evidence_goal", prev, dbn.goal])
        query.append("__evidence_goal")
    return scopes, query


def ve_largest_factor(dbn, limit: int | None = None) -> int:
    """Estimate the cost of exact inference: the variables of the largest factor variable elimination builds.

    The factor of eliminating a variable spans it and its neighbours in the
    moral graph as the greedy min-fill order (the one :func:`_joint_ve` uses)
    leaves it; every variable is binary, so that factor has ``2 ** k``
    entries. Computed on the graph alone, without a table.

    Parameters
    ----------
    dbn : PlanDBN

    limit : int, optional
        Stop as soon as a factor spans more than ``limit`` variables: the answer is then that
        factor's size, a lower bound above the limit (what a guard needs, in a second).

    Returns
    -------
    int
        ``k``, the number of variables of the largest factor.

    Examples
    --------
    >>> from olisipo_pgm.data import bundled
    >>> from olisipo_pgm.pddl import load_problem
    >>> from olisipo_pgm.model import load_model
    >>> from olisipo_pgm.dbn import build_pruned_dbn
    >>> b = bundled("sf3/p1")
    >>> problem = load_problem(*b.pddl_paths())
    >>> dbn = build_pruned_dbn(problem, load_model(b.model, problem), [problem.happening(h) for h in (
    ...     "start (go_maintain_machine m1)", "end (go_maintain_machine m1)")])
    >>> 1 <= ve_largest_factor(dbn) <= len(dbn.nodes)
    True
    """
    scopes, query = _ve_scopes(dbn)
    return _min_fill(scopes, query, limit)[1]


def _min_fill(scopes: Iterable[Sequence[str]], keep: Iterable[str],
              limit: int | None = None) -> tuple[list[str], int]:
    """The greedy min-fill order of :func:`_min_fill_order`, and the variables of its largest factor.

    Each step eliminates the variable with the fewest missing edges among its neighbours (then the
    fewest neighbours, then the first name).  The keys live in a heap and only those of the
    variables an elimination touches are computed again (its neighbours, and the common neighbours
    of each edge it adds), so a network of 26,000 nodes takes seconds, not hours; the order is the
    one recomputing every key at every step gives.  With ``limit`` the walk stops as soon as a
    factor spans more than ``limit`` variables (the order is then a prefix).
    """
    adj: dict[str, set[str]] = {}
    for scope in scopes:
        for v in scope:
            adj.setdefault(v, set())
        for i, v in enumerate(scope):
            for w in scope[i + 1:]:
                if v != w:
                    adj[v].add(w)
                    adj[w].add(v)
    keep = set(keep)
    remaining = {v for v in adj if v not in keep}
    order: list[str] = []

    def fill(v):
        nb = list(adj[v])
        return sum(1 for i, a in enumerate(nb) for b in nb[i + 1:] if b not in adj[a])

    key = {v: (fill(v), len(adj[v]), v) for v in remaining}
    heap = list(key.values())
    heapq.heapify(heap)
    largest = len(keep)
    while remaining:
        k = heapq.heappop(heap)
        best = k[2]
        if best not in remaining or key[best] != k:
            continue   # a stale entry: the node's key changed after it was pushed
        nb = list(adj[best])
        largest = max(largest, len(nb) + 1)
        new_edges = []
        for i, a in enumerate(nb):
            for b in nb[i + 1:]:
                if b not in adj[a]:
                    adj[a].add(b)
                    adj[b].add(a)
                    new_edges.append((a, b))
        for a in nb:
            adj[a].discard(best)
        del adj[best]
        remaining.discard(best)
        order.append(best)
        if limit is not None and largest > limit:
            return order, largest
        # whose key can have changed: best's neighbours (their neighbourhood), and every common neighbour of
        # a new edge's ends (one fewer missing edge among its neighbours)
        touched = set(nb)
        for a, b in new_edges:
            small, large = (adj[a], adj[b]) if len(adj[a]) <= len(adj[b]) else (adj[b], adj[a])
            touched.update(w for w in small if w in large)
        for u in touched:
            if u in remaining:
                ku = (fill(u), len(adj[u]), u)
                if ku != key[u]:
                    key[u] = ku
                    heapq.heappush(heap, ku)
    return order, largest


def _joint_ve(dbn: PlanDBN, evidence: Mapping[str, int], goal: str | None) -> tuple[float, float | None]:
    """``P(evidence)`` and, with ``goal``, ``P(evidence, goal = 1)``, by pgmpy variable elimination."""
    _quiet_pgmpy()
    from pgmpy.factors.discrete import TabularCPD
    from pgmpy.inference import VariableElimination

    net = dbn.network.copy()
    cpds = []
    prev = None
    chain = []
    for k, (x, v) in enumerate(sorted(evidence.items(), key=lambda kv: dbn.nodes.index(kv[0]))):
        name = f"__evidence_{k}"
        if prev is None:
            t = np.zeros((2, 2))
            t[1, v] = 1.0
            t[0, 1 - v] = 1.0
            cpds.append(TabularCPD(name, 2, t, evidence=[x], evidence_card=[2]))
            net.add_edge(x, name)
        else:
            t = np.zeros((2, 2, 2))   # [e_k, e_(k-1), x]
            for a in (0, 1):
                for b in (0, 1):
                    t[int(a == 1 and b == v), a, b] = 1.0
            cpds.append(TabularCPD(name, 2, t.reshape(2, 4), evidence=[prev, x], evidence_card=[2, 2]))
            net.add_edge(prev, name)
            net.add_edge(x, name)
        chain.append(name)
        prev = name
    if prev is None:   # no evidence at all: an indicator that is always true
        prev = "__evidence_0"
        net.add_node(prev)
        cpds.append(TabularCPD(prev, 2, [[0.0], [1.0]]))
    query = [prev]
    if goal is not None:
        g = "__evidence_goal"
        t = np.zeros((2, 2, 2))
        for a in (0, 1):
            for b in (0, 1):
                t[int(a == 1 and b == 1), a, b] = 1.0
        cpds.append(TabularCPD(g, 2, t.reshape(2, 4), evidence=[prev, goal], evidence_card=[2, 2]))
        net.add_edge(prev, g)
        net.add_edge(goal, g)
        query.append(g)
    net.add_cpds(*cpds)
    scopes = [cpd.scope() for cpd in net.get_cpds()]
    order = _min_fill_order(scopes, query)
    phi = VariableElimination(net).query(variables=query, elimination_order=order,
                                         joint=True, show_progress=False)
    vals = phi.values
    axes = {v: i for i, v in enumerate(phi.variables)}
    if goal is None:
        return float(vals[1]), None
    ia, ig = axes[query[0]], axes[query[1]]
    p_a = float(np.take(vals, 1, axis=ia).sum())
    idx = [slice(None)] * vals.ndim
    idx[ia], idx[ig] = 1, 1
    return p_a, float(vals[tuple(idx)])


def _joint_einsum(dbn: PlanDBN, evidence: Mapping[str, int]) -> float:
    """``P(evidence)`` by contracting every CPD table, sliced at the evidence, with opt_einsum."""
    import opt_einsum

    ids: dict[str, int] = {}
    operands: list = []
    scalar = 1.0
    for n in dbn.nodes:
        scope = (n, *dbn.parents[n])
        t = dbn.tables[n]
        idx = tuple(evidence[v] if v in evidence else slice(None) for v in scope)
        t = t[idx]
        free = [v for v in scope if v not in evidence]
        if not free:
            scalar *= float(t)
            continue
        operands.append(np.asarray(t))
        operands.append([ids.setdefault(v, len(ids)) for v in free])
    if scalar == 0.0 or not operands:
        return scalar
    return scalar * float(opt_einsum.contract(*operands, [], optimize="greedy"))


def _to_agrum(dbn: PlanDBN):
    """The pyAgrum ``BayesNet`` of ``dbn`` (same node names, states 0 and 1)."""
    import pyagrum

    bn = pyagrum.BayesNet()
    for n in dbn.nodes:
        bn.add(pyagrum.RangeVariable(n, n, 0, 1))
    for p, c in dbn.edges:
        bn.addArc(p, c)
    for n in dbn.nodes:
        pot = bn.cpt(n)
        axes = [n, *dbn.parents[n]]
        # fillWith reads the values with the last of pot.names varying slowest.
        t = np.transpose(np.asarray(dbn.tables[n], dtype=float), [axes.index(v) for v in reversed(pot.names)])
        pot.fillWith(t.ravel().tolist())
    return bn


def _agrum_inference(dbn: PlanDBN, evidence: Mapping[str, int], goal: str | None) -> tuple[float, float | None]:
    """``P(evidence)`` and, with ``goal``, ``P(evidence, goal = 1)``, by pyAgrum's LazyPropagation."""
    pyagrum = import_pyagrum()
    bn = _to_agrum(dbn)
    ie = pyagrum.LazyPropagation(bn)
    try:
        ie.setEvidence({x: int(v) for x, v in evidence.items()})
        if goal is not None:
            ie.addTarget(goal)
        ie.makeInference()
        p_a = float(ie.evidenceProbability())
    except pyagrum.IncompatibleEvidence:   # pyAgrum refuses evidence of probability zero
        return 0.0, (None if goal is None else 0.0)
    if goal is None:
        return p_a, None
    if p_a == 0.0:
        return 0.0, 0.0
    return p_a, p_a * float(ie.posterior(goal)[1])


def import_pyagrum():
    """Import pyAgrum, or raise a one-line :class:`InputError` saying how to install it."""
    import warnings

    try:
        with warnings.catch_warnings():   # SWIG's "builtin type ... has no __module__" on first import
            warnings.simplefilter("ignore", DeprecationWarning)
            import pyagrum
    except ImportError:
        raise InputError('exact method \'agrum\' needs pyAgrum, which is not installed:'
                         ' pip install "olisipo_pgm[agrum]"') from None
    return pyagrum


def _einsum(dbn: PlanDBN, evidence: Mapping[str, int], goal: str | None) -> tuple[float, float | None]:
    """``P(evidence)`` and, with ``goal``, ``P(evidence, goal = 1)``: two contractions."""
    p = _joint_einsum(dbn, evidence)
    return p, (None if goal is None else _joint_einsum(dbn, {**evidence, goal: 1}))


@dataclass(frozen=True, slots=True)
class ExactMethod(Entry):
    """One exact inference method: its name, what it is, what it needs, and where its function lives.

    The target is a function ``f(network, evidence, goal)`` returning
    ``(P(evidence), P(evidence, goal = 1))`` (the second None when ``goal`` is
    None), imported on first use; ``network`` has the ``nodes``, ``parents``,
    ``tables`` and ``edges`` of a :class:`~olisipo_pgm.dbn.PlanDBN`.

    Attributes
    ----------
    needs : str or None
        The module it imports (an optional extra), or None for the core dependencies.
    extra : str or None
        The pip extra that installs ``needs``.
    """

    needs: str | None = None
    extra: str | None = None

    @property
    def description(self) -> str:
        """One line, for ``--help`` and the cross-check's table (the entry's summary)."""
        return self.summary

    def joint(self, dbn, evidence: Mapping[str, int]) -> float:
        """``P(evidence)``."""
        return self.resolve()(dbn, evidence, None)[0]

    def evaluate(self, dbn) -> tuple[float, float]:
        """``(P(A), P(A ∩ G))`` of a plan DBN."""
        return self.resolve()(dbn, dbn.evidence, dbn.goal)

    def available(self) -> bool:
        """Return whether what the method needs can be imported."""
        if self.needs is None:
            return True
        import importlib.util

        return importlib.util.find_spec(self.needs) is not None


#: The exact methods, by name: the one table the library, the CLI, the exports and the cross-check read.
METHODS: Registry[ExactMethod] = Registry("exact method", "olisipo_pgm.exact:METHODS")


def register_method(name: str, target: str, summary: str, *, needs: str | None = None,
                    extra: str | None = None) -> ExactMethod:
    """Register an exact method (``target``: ``f(network, evidence, goal) -> (P(e), P(e, goal) or None)``).

    Raises
    ------
    ValueError
        If ``name`` is taken by another target.
    """
    return METHODS.register(ExactMethod(name, target, summary, needs, extra))


register_method("ve", "olisipo_pgm.exact:_joint_ve", "pgmpy variable elimination (indicator chain, min-fill order)")
register_method("einsum", "olisipo_pgm.exact:_einsum", "opt_einsum contraction of the CPD tables sliced at the"
                " evidence", needs="opt_einsum", extra="test")
register_method("agrum", "olisipo_pgm.exact:_agrum_inference", "pyAgrum LazyPropagation (junction tree, C++)",
                needs="pyagrum", extra="agrum")


def exact_method(name: str) -> ExactMethod:
    """Return the exact method called ``name``.

    Raises
    ------
    InputError
        On an unknown name, or a method whose optional dependency is not installed.
    """
    if name not in METHODS:
        raise InputError(f"unknown exact method {name!r}; expected one of {', '.join(METHODS)}")
    m = METHODS[name]
    if not m.available():
        raise InputError(f"exact method {name!r} needs {m.needs}, which is not installed:"
                         f' pip install "olisipo_pgm[{m.extra}]"')
    return m


def available_methods() -> list[str]:
    """Return the names of the exact methods whose dependencies are installed."""
    return [n for n, m in METHODS.items() if m.available()]


def joint_probability(dbn: PlanDBN, evidence: Mapping[str, int], method: str = "ve") -> float:
    """Return the joint probability of ``evidence`` (``{node: 0 or 1}``) in the network.

    Raises
    ------
    InputError
        On an unknown method or a node not in the network.
    """
    for x in evidence:
        if x not in dbn.parents:
            raise InputError(f"evidence names node {x!r}, which is not in the network")
    return exact_method(method).joint(dbn, evidence)


def evaluate_dbn(dbn: PlanDBN, method: str = "ve", pruned: bool | None = None) -> ExactEvaluation:
    """Return ``P(A)`` and ``P(A ∩ G)`` of a plan DBN (pruned or not)."""
    p_a, p_g = exact_method(method).evaluate(dbn)
    return ExactEvaluation(p_a, p_g, len(dbn.nodes), sum(len(p) for p in dbn.parents.values()),
                           method, bool(pruned) if pruned is not None else _looks_pruned(dbn))


def _looks_pruned(dbn: PlanDBN) -> bool:
    return not any(dbn.parents[n] for n in dbn.nodes if dbn.kinds[n] == "happening")


def evaluate_exact(problem: GroundProblem, model: ProbabilityModel, order: Sequence[Happening],
                   belief: Mapping[str, float] | None = None, executing: Iterable[str] = (),
                   pruned: bool = True, method: str = "ve", overall: str = "chain",
                   direct: bool = True, release_open: bool = True) -> ExactEvaluation:
    """Build the plan DBN of ``order`` and evaluate it exactly.

    Parameters
    ----------
    release_open : bool
        Evaluate docs/MODEL.md's ``P(A)`` (actions left open carry no over-all
        requirement, :func:`olisipo_pgm.dbn.release_open_actions`), as
        :func:`olisipo_pgm.evaluator.evaluate_order` does; ``False`` keeps the
        prefix value of the network as built, which the incremental evaluator's
        pushes give.
    pruned : bool
        Evaluate the pruned network (built directly when ``direct``, else by
        :func:`olisipo_pgm.dbn.prune`) or the unpruned one.
    method : {"ve", "einsum", "agrum"}
        pgmpy variable elimination, an opt_einsum contraction, or pyAgrum's
        LazyPropagation (:data:`METHODS`).
    overall : {"chain", "direct"}
        See :mod:`olisipo_pgm.dbn`.
    """
    if release_open:
        problem, model, order, executing = release_open_actions(problem, model, order, executing)
    if pruned:
        if direct:
            dbn = build_pruned_dbn(problem, model, order, belief, executing, overall)
        else:
            dbn = prune(build_dbn(problem, model, order, belief, executing, overall))[0]
    else:
        dbn = build_dbn(problem, model, order, belief, executing, overall)
    return evaluate_dbn(dbn, method, pruned)
