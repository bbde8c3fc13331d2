"""The explicit plan DBN of one total order (docs/MODEL.md section 3) and the paper's three pruning rules.

A plan DBN is unrolled: every layer has its own happening, so it is a
:class:`pgmpy.models.DiscreteBayesianNetwork` over nodes named

- ``(pred a b)@i``: fact ``(pred a b)`` in layer ``S_i``;
- ``start (name a)@i``, ``end (name a)@i``, ``(name a)@i``: the happening ``H_i``;
- ``overall (name a)@j``: "every over-all literal of ``(name a)`` has held in
  ``S_k .. S_j``" (``k`` its start layer, 0 for an action executing at layer 0),
  an auxiliary deterministic chain, ``O_j = O_(j-1) AND literals in S_j``.  The
  end of the action depends on ``O_(i-1)`` instead of on every over-all fact of
  every layer, which keeps its CPD small; marginalising the chain out gives
  docs/MODEL.md's CPD exactly.  ``overall="direct"`` builds docs/MODEL.md's parent sets
  literally instead (exponential CPDs: for small networks and for tests);
- ``goal@N``: every goal literal holds in ``S_N`` (deterministic).

Every node is binary, state 0 = false, 1 = true.  :attr:`PlanDBN.evidence` is
what ``A`` means: every happening node and every over-all node true (for a
complete order this is ``P(H1 = … = HN = T)``, the over-all nodes being implied
by the ends; for a prefix it also requires the open actions' over-all literals
to have held so far, as :mod:`olisipo_pgm.evaluator` does).  ``A ∩ G`` adds
``goal@N = 1``.

The three pruning rules of the paper are separate transformations, each
returning a new network and a :class:`Pruning` record of what it did:

1. :func:`prune_barren` — a node that is not evidence, not the goal node and
   has no children is marginalised away (its CPD sums to one);
2. :func:`prune_conditions` — the condition parents of a happening (and of an
   over-all node) are fixed to their required value: the edge goes, the
   child's CPD is sliced there, and the parent becomes evidence;
3. :func:`prune_effects` — a fact node with a happening parent loses its fact
   parent: under ``H = T`` an effect sets the fact whatever it was.  The node
   keeps its happening parent; both columns of its CPD are the ``H = T`` one
   (the ``H = F`` column is never used, since ``H = T`` is evidence).

:func:`prune` applies them to a fixed point; :func:`build_pruned_dbn` builds
the same network directly, layer by layer.  Neither changes ``P(A)`` or
``P(A ∩ G)`` (see :mod:`olisipo_pgm.exact`).

Conflicting requirements on one fact node (a condition ``f`` and an over-all
``(not f)`` in the same layer) cannot all be met; rule 2 then fixes the node to
true, and the children requiring false get a zero CPD: ``P(A) = 0`` either way.

pgmpy is imported only when :attr:`PlanDBN.network` is first used.

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem, Happening
>>> from olisipo_pgm.model import load_model
>>> b = bundled("sf3/p1")
>>> problem = load_problem(*b.pddl_paths())
>>> model = load_model(b.model, problem)
>>> order = [Happening.parse(t) for t in ("start (go_maintain_machine m1)", "end (go_maintain_machine m1)")]
>>> dbn = build_dbn(problem, model, order)
>>> len(dbn.nodes), dbn.parents["end (go_maintain_machine m1)@2"]
(22, ('(machine_is_working m1)@1', 'start (go_maintain_machine m1)@1', 'overall (go_maintain_machine m1)@1'))
>>> pruned, records = prune(dbn)
>>> [r.name for r in records], len(pruned.nodes)
(['conditions', 'effects', 'barren'], 13)
>>> pruned.same_as(build_pruned_dbn(problem, model, order))
True
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

# Belief, executing-set checks and open-action release live in the compiled-model floor; they are
# re-exported here, where they used to be defined, so that ``dbn.resolve_belief`` keeps working.
from .compiled import check_executing, compile_model, release_open_actions, resolve_belief
from .model import ProbabilityModel
from .pddl import GroundProblem, Happening, HappeningKind, open_sets

__all__ = ["PlanDBN", "Pruning", "release_open_actions", "build_dbn", "build_pruned_dbn", "prune", "prune_barren",
           "prune_conditions", "prune_effects", "RULES", "import_pgmpy", "to_pgmpy", "resolve_belief",
           "check_executing", "fact_node",
           "happening_node", "overall_node", "goal_node"]

FACT, HAPPENING, OVERALL, GOAL = "fact", "happening", "overall", "goal"


def fact_node(fact: str, layer: int) -> str:
    """Name of fact ``fact`` in layer ``layer``: ``(pred a)@3``."""
    return f"{fact}@{layer}"


def happening_node(h: Happening, layer: int) -> str:
    """Name of the happening node of layer ``layer``: ``start (name a)@1``."""
    return f"{h}@{layer}"


def overall_node(action: str, layer: int) -> str:
    """Name of the over-all node of ``action`` in layer ``layer``: ``overall (name a)@2``."""
    return f"overall {action}@{layer}"


def goal_node(layer: int) -> str:
    """Name of the goal node over layer ``layer``: ``goal@6``."""
    return f"goal@{layer}"


@dataclass(frozen=True, slots=True, eq=False)
class PlanDBN:
    """An unrolled plan DBN: our description of the network and the pgmpy model built from it.

    Attributes
    ----------
    order : tuple of Happening
        The total order ``h1 … hN``.
    nodes : tuple of str
        Every node, layer by layer (a topological order).
    parents : Mapping[str, tuple of str]
        Parents of each node, in the order of the CPD's axes.
    tables : Mapping[str, numpy.ndarray]
        ``tables[n][v, p1, p2, …] = P(n = v | parents = p1, p2, …)``.
    kinds : Mapping[str, str]
        ``"fact"``, ``"happening"``, ``"overall"`` or ``"goal"``.
    layers : Mapping[str, int]
        Layer of each node (a happening node is in the layer it produces).
    labels : Mapping[str, str]
        The fact, happening or action each node stands for.
    evidence : Mapping[str, int]
        The values ``A`` requires (happening and over-all nodes true, plus
        the facts rule 2 fixed).
    requires : Mapping[str, Mapping[str, int or None]]
        For each happening and over-all node, the value each of its parents
        must take for it to be true (``None``: the node's literals want both);
        rule 2 reads it.
    goal : str
        The goal node.
    overall : str
        ``"chain"`` or ``"direct"`` (see the module docstring).
    """

    order: tuple[Happening, ...]
    nodes: tuple[str, ...]
    parents: Mapping[str, tuple[str, ...]]
    tables: Mapping[str, np.ndarray]
    kinds: Mapping[str, str]
    layers: Mapping[str, int]
    labels: Mapping[str, str]
    evidence: Mapping[str, int]
    goal: str
    overall: str = "chain"
    requires: Mapping[str, Mapping[str, int | None]] = field(default_factory=dict)
    # A one-element cache for the pgmpy model: the dataclass is frozen, the list is not.
    _network: list = field(default_factory=list, repr=False)

    @property
    def network(self):
        """The pgmpy ``DiscreteBayesianNetwork`` (built on first use)."""
        if not self._network:
            self._network.append(to_pgmpy(self))
        return self._network[0]

    @property
    def edges(self) -> tuple[tuple[str, str], ...]:
        """Every edge ``(parent, child)``."""
        return tuple((p, n) for n in self.nodes for p in self.parents[n])

    def children(self) -> dict[str, list[str]]:
        """Children of every node."""
        out: dict[str, list[str]] = {n: [] for n in self.nodes}
        for n in self.nodes:
            for p in self.parents[n]:
                out[p].append(n)
        return out

    def evidence_success(self) -> dict[str, int]:
        """The evidence of ``A ∩ G``: :attr:`evidence` plus the goal node true."""
        return {**self.evidence, self.goal: 1}

    def same_as(self, other: PlanDBN, tol: float = 0.0) -> bool:
        """Return whether two networks have the same nodes, edges, CPDs and evidence."""
        if (set(self.nodes) != set(other.nodes) or dict(self.parents) != dict(other.parents)
                or dict(self.evidence) != dict(other.evidence) or self.goal != other.goal
                or dict(self.kinds) != dict(other.kinds)):
            return False
        return all(self.tables[n].shape == other.tables[n].shape
                   and np.allclose(self.tables[n], other.tables[n], rtol=0.0, atol=tol)
                   for n in self.nodes)

    def difference(self, other: PlanDBN) -> list[str]:
        """Describe how two networks differ (for test failures)."""
        out = []
        a, b = set(self.nodes), set(other.nodes)
        if a - b:
            out.append(f"only in the first: {sorted(a - b)}")
        if b - a:
            out.append(f"only in the second: {sorted(b - a)}")
        for n in sorted(a & b):
            if self.parents[n] != other.parents[n]:
                out.append(f"{n}: parents {self.parents[n]} vs {other.parents[n]}")
            elif not np.array_equal(self.tables[n], other.tables[n]):
                out.append(f"{n}: CPD {self.tables[n].tolist()} vs {other.tables[n].tolist()}")
        ev_a, ev_b = dict(self.evidence), dict(other.evidence)
        if ev_a != ev_b:
            out.append(f"evidence differs: {sorted(set(ev_a.items()) ^ set(ev_b.items()))}")
        return out



@dataclass(frozen=True, slots=True)
class Pruning:
    """What one pruning rule did: the nodes it removed, the edges it cut, the facts it fixed."""

    rule: int
    name: str
    removed_nodes: tuple[str, ...] = ()
    removed_edges: tuple[tuple[str, str], ...] = ()
    fixed: Mapping[str, int] = field(default_factory=dict)

    @property
    def changed(self) -> bool:
        return bool(self.removed_nodes or self.removed_edges or self.fixed)


# ------------------------------------------------------------------------------------------------
# Building the network
# ------------------------------------------------------------------------------------------------


def _table(n_parents: int, p_true) -> np.ndarray:
    """A binary CPD from ``p_true(parent_values) -> P(node = 1)``."""
    t = np.empty((2,) * (n_parents + 1))
    for vals in itertools.product((0, 1), repeat=n_parents):
        p = float(p_true(vals))
        t[(1,) + vals] = p
        t[(0,) + vals] = 1.0 - p
    return t


def _spontaneous(a: float, d: float) -> np.ndarray:
    return _table(1, lambda v: a if v[0] == 0 else 1.0 - d)


def _root(p: float) -> np.ndarray:
    return np.array([1.0 - p, p])


def _open_intervals(problem: GroundProblem, order: Sequence[Happening], executing: Iterable[str]):
    """Return (start layer by position of each end, interval (k, last layer, action) of each open span).

    Read from :func:`~olisipo_pgm.pddl.open_sets`: a span of ``a`` is a maximal run of layers
    ``k .. last`` whose open sets hold ``a``.  The spans of actions an end closes come in the order of
    their ends, then those still open at the last layer, in the order they began (executing ones first,
    by name).
    """
    first = check_executing(problem, executing)
    opens = open_sets(order, first)
    n = len(order)

    def began(a: str, j: int) -> int:
        while j > 0 and a in opens[j - 1]:
            j -= 1
        return j

    start_layer: dict[int, int | None] = {}
    spans: list[tuple[int, int, str]] = []
    for i, h in enumerate(order, 1):
        if h.kind is HappeningKind.END:
            k = start_layer[i] = began(h.action, i - 1)
            spans.append((k, i - 1, h.action))
    left = sorted(((began(a, n), a) for a in opens[n]),
                  key=lambda ka: (ka[0], first.index(ka[1]) if ka[0] == 0 else 0))
    spans.extend((k, n, a) for k, a in left)
    return start_layer, spans


class _Builder:
    def __init__(self, problem, model, order, belief, executing, overall):
        if overall not in ("chain", "direct"):
            raise ValueError(f"overall must be 'chain' or 'direct', found {overall!r}")
        self.problem = problem
        self.model = model
        # checked against the problem (InputError on a happening it lacks)
        self.order = tuple(compile_model(problem, model).happening(h).happening for h in order)
        self.belief = resolve_belief(problem, model, belief)
        self.executing = check_executing(problem, executing)
        self.overall = overall
        self.n = len(self.order)
        self.start_layer, self.spans = _open_intervals(problem, self.order, self.executing)
        self.nodes: list[str] = []
        self.parents: dict[str, tuple[str, ...]] = {}
        self.tables: dict[str, np.ndarray] = {}
        self.kinds: dict[str, str] = {}
        self.layers: dict[str, int] = {}
        self.labels: dict[str, str] = {}
        self.evidence: dict[str, int] = {}
        self.requires: dict[str, dict[str, int | None]] = {}

    def add(self, name, kind, layer, label, parents, table, req=None):
        if req is not None:
            self.requires[name] = {x: (int(vs[0]) if len(set(vs)) == 1 else None) for x, vs in req.items()}
        self.nodes.append(name)
        self.kinds[name] = kind
        self.layers[name] = layer
        self.labels[name] = label
        self.parents[name] = tuple(parents)
        self.tables[name] = table

    def effect_p(self, h: Happening) -> dict[str, float]:
        """``{fact: P(f = T) after the effect}`` of ``h`` (the compiled model's, by fact name)."""
        facts = self.problem.facts
        return {facts[f]: pt for f, pt in compile_model(self.problem, self.model).effect_probabilities(h)}

    def goal_facts(self) -> list[str]:
        return list(dict.fromkeys(lit.fact for lit in self.problem.goal))

    def result(self) -> PlanDBN:
        return PlanDBN(order=self.order, nodes=tuple(self.nodes),
                       parents=MappingProxyType(self.parents), tables=MappingProxyType(self.tables),
                       kinds=MappingProxyType(self.kinds), layers=MappingProxyType(self.layers),
                       labels=MappingProxyType(self.labels), evidence=MappingProxyType(self.evidence),
                       goal=goal_node(self.n), overall=self.overall,
                       requires=MappingProxyType(self.requires))


def _literal_test(parents: Sequence[str], required: Mapping[str, list[bool]]):
    """``P = 1`` iff every parent takes every value required of it (a deterministic AND)."""
    def ok(vals):
        for p, v in zip(parents, vals):
            for want in required.get(p, ()):
                if v != int(want):
                    return False
        return True
    return ok


def build_dbn(problem: GroundProblem, model: ProbabilityModel, order: Sequence[Happening],
              belief: Mapping[str, float] | None = None, executing: Iterable[str] = (),
              overall: str = "chain") -> PlanDBN:
    """Compile a total order into its unpruned plan DBN (docs/MODEL.md section 3).

    Parameters
    ----------
    problem, model
        The ground problem and its probability model.
    order : sequence of Happening
        ``h1 … hN``; every end must close an open action.
    belief : Mapping[str, float], optional
        Layer-0 belief (default: the model's, from ``:init``).
    executing : iterable of str
        Actions executing at layer 0.
    overall : {"chain", "direct"}
        How an end depends on its over-all literals (see the module docstring).

    Raises
    ------
    InputError
        On an unknown happening, a start of an open action or an end of one that is not open.
    ValueError
        On an ``overall`` other than "chain" or "direct" (a caller's argument, not input).
    """
    b = _Builder(problem, model, order, belief, executing, overall)
    p, n = problem, b.n
    facts = p.facts
    spans_by_end = {last + 1: (k, a) for k, last, a in b.spans if last < n}
    open_at_end = [(k, a) for k, last, a in b.spans if last == n]
    chain_at: dict[int, list[tuple[str, int]]] = {}     # layer -> over-all chain nodes to add there
    if overall == "chain":
        for k, last, a in b.spans:
            if p.invariants(a):
                for j in range(k, last + 1):
                    chain_at.setdefault(j, []).append((a, k))

    def add_chain(j):
        for a, k in chain_at.get(j, ()):
            inv: dict[str, list[bool]] = {}
            for lit in p.invariants(a):
                inv.setdefault(fact_node(lit.fact, j), []).append(lit.positive)
            parents = ([overall_node(a, j - 1)] if j > k else []) + list(inv)
            req = {**inv, **({overall_node(a, j - 1): [True]} if j > k else {})}
            name = overall_node(a, j)
            b.add(name, OVERALL, j, a, parents, _table(len(parents), _literal_test(parents, req)), req)
            b.evidence[name] = 1

    for f in facts:
        b.add(fact_node(f, 0), FACT, 0, f, (), _root(b.belief[f]))
    add_chain(0)
    for i, h in enumerate(b.order, 1):
        # The happening node H_i, over S_(i-1).
        req: dict[str, list[bool]] = {}
        for lit in p.conditions(h):
            req.setdefault(fact_node(lit.fact, i - 1), []).append(lit.positive)
        parents = list(req)
        if h.kind is HappeningKind.END:
            k, a = spans_by_end[i]
            if b.start_layer[i] > 0:
                s = happening_node(b.order[b.start_layer[i] - 1], b.start_layer[i])
                parents.append(s)
                req[s] = [True]
            if p.invariants(a):
                if overall == "chain":
                    o = overall_node(a, i - 1)
                    parents.append(o)
                    req[o] = [True]
                else:
                    for j in range(k, i):
                        for lit in p.invariants(a):
                            node = fact_node(lit.fact, j)
                            if node not in req:
                                parents.append(node)
                            req.setdefault(node, []).append(lit.positive)
            success = 1.0
        else:
            success = model.success(h.action)
        test = _literal_test(parents, req)
        name = happening_node(h, i)
        b.add(name, HAPPENING, i, str(h), parents,
              _table(len(parents), lambda v, t=test, s=success: s if t(v) else 0.0), req)
        b.evidence[name] = 1
        # Facts of S_i.
        eff = b.effect_p(h)
        for f in facts:
            prev = fact_node(f, i - 1)
            a_, d_ = model.appear(f), model.disappear(f)
            if f in eff:
                pt = eff[f]
                table = _table(2, lambda v, a_=a_, d_=d_, pt=pt:
                               pt if v[1] == 1 else (a_ if v[0] == 0 else 1.0 - d_))
                b.add(fact_node(f, i), FACT, i, f, (prev, name), table)
            else:
                b.add(fact_node(f, i), FACT, i, f, (prev,), _spontaneous(a_, d_))
        add_chain(i)
    if overall == "direct":
        for k, a in open_at_end:
            if not p.invariants(a):
                continue
            req = {}
            parents = []
            for j in range(k, n + 1):
                for lit in p.invariants(a):
                    node = fact_node(lit.fact, j)
                    if node not in req:
                        parents.append(node)
                    req.setdefault(node, []).append(lit.positive)
            name = overall_node(a, n)
            b.add(name, OVERALL, n, a, parents, _table(len(parents), _literal_test(parents, req)), req)
            b.evidence[name] = 1
    greq: dict[str, list[bool]] = {}
    for lit in p.goal:
        greq.setdefault(fact_node(lit.fact, n), []).append(lit.positive)
    gparents = list(greq)
    b.add(goal_node(n), GOAL, n, "goal", gparents, _table(len(gparents), _literal_test(gparents, greq)))
    return b.result()


# ------------------------------------------------------------------------------------------------
# The three pruning rules
# ------------------------------------------------------------------------------------------------


def _replace(dbn: PlanDBN, nodes=None, parents=None, tables=None, evidence=None,
             requires=None) -> PlanDBN:
    nodes = dbn.nodes if nodes is None else tuple(nodes)
    keep = set(nodes)

    def sub(m):
        return MappingProxyType({k: v for k, v in m.items() if k in keep})

    return PlanDBN(order=dbn.order, nodes=nodes,
                   parents=sub(dbn.parents if parents is None else parents),
                   tables=sub(dbn.tables if tables is None else tables),
                   kinds=sub(dbn.kinds), layers=sub(dbn.layers), labels=sub(dbn.labels),
                   evidence=sub(dbn.evidence if evidence is None else evidence),
                   goal=dbn.goal, overall=dbn.overall,
                   requires=sub(dbn.requires if requires is None else requires))


def prune_barren(dbn: PlanDBN) -> tuple[PlanDBN, Pruning]:
    """Rule 1: marginalise away every node that is not evidence, not the goal node and has no children.

    Repeated until no such node is left (removing a leaf can make its parents leaves).
    """
    children = {n: set() for n in dbn.nodes}
    for n in dbn.nodes:
        for p in dbn.parents[n]:
            children[p].add(n)
    removed: list[str] = []
    alive = set(dbn.nodes)
    stack = [n for n in reversed(dbn.nodes) if not children[n]]
    while stack:
        n = stack.pop()
        if n not in alive or children[n] or n in dbn.evidence or n == dbn.goal:
            continue
        alive.discard(n)
        removed.append(n)
        for p in dbn.parents[n]:
            children[p].discard(n)
            if not children[p]:
                stack.append(p)
    out = _replace(dbn, nodes=[n for n in dbn.nodes if n in alive])
    return out, Pruning(1, "barren", removed_nodes=tuple(removed))


def prune_conditions(dbn: PlanDBN) -> tuple[PlanDBN, Pruning]:
    """Rule 2: fix the condition parents of every happening and over-all node to their required value.

    Every parent of a happening node (its condition facts, the start of an
    end, the over-all node of an end) and of an over-all node is a condition
    parent: the node can be true only if the parent takes the value
    :attr:`PlanDBN.requires` names.  Since the node is evidence, the parent
    becomes evidence with that value, the edge goes and the node's CPD is
    sliced there.  A fact that two nodes require with opposite values, or
    that one node's literals require both ways, is fixed to true: the CPDs
    wanting false become zero, and ``P(A) = 0`` as before.
    """
    targets = [n for n in dbn.nodes if dbn.kinds[n] in (HAPPENING, OVERALL) and n in dbn.evidence
               and dbn.parents[n]]
    wants: dict[str, set[int]] = {}
    for e in targets:
        for x in dbn.parents[e]:
            v = dbn.requires[e].get(x)
            prefs = wants.setdefault(x, set())
            if v is not None:
                prefs.add(v)
    fixed: dict[str, int] = {}
    evidence = dict(dbn.evidence)
    for x, vals in wants.items():
        if x in evidence:
            continue
        fixed[x] = next(iter(vals)) if len(vals) == 1 else 1
        evidence[x] = fixed[x]
    parents = dict(dbn.parents)
    tables = dict(dbn.tables)
    requires = dict(dbn.requires)
    removed_edges = []
    for e in targets:
        t = tables[e]
        for x in reversed(parents[e]):      # slice the last axes first: earlier axes keep their index
            t = np.take(t, evidence[x], axis=parents[e].index(x) + 1)
            removed_edges.append((x, e))
        tables[e] = t
        parents[e] = ()
        requires[e] = {}
    out = _replace(dbn, parents=parents, tables=tables, evidence=evidence, requires=requires)
    return out, Pruning(2, "conditions", removed_edges=tuple(removed_edges), fixed=fixed)


def prune_effects(dbn: PlanDBN) -> tuple[PlanDBN, Pruning]:
    """Rule 3: a fact node whose happening parent is evidence loses its fact parent.

    Under ``H = T`` an effect sets the fact whatever its previous value, so
    ``P(f_i | f_(i-1), H_i = T)`` does not depend on ``f_(i-1)``: the edge goes
    and both columns of the new CPD ``P(f_i | H_i)`` are the ``H_i = T`` column.
    """
    parents = dict(dbn.parents)
    tables = dict(dbn.tables)
    removed_edges = []
    for n in dbn.nodes:
        if dbn.kinds[n] != FACT:
            continue
        ps = parents[n]
        hs = [p for p in ps if dbn.kinds.get(p) == HAPPENING and p in dbn.evidence]
        fs = [p for p in ps if dbn.kinds.get(p) == FACT]
        if len(hs) != 1 or not fs:
            continue
        h = hs[0]
        t = tables[n]
        col = np.take(t, dbn.evidence[h], axis=ps.index(h) + 1)   # axes: node, the fact parent
        # Under H = T the effect sets the fact: both columns of the fact parent are equal.
        first = np.take(col, 0, axis=1)
        tables[n] = np.stack([first, first], axis=-1)              # P(f_i | H_i), both columns H = T's
        parents[n] = (h,)
        removed_edges.append((fs[0], n))
    out = _replace(dbn, parents=parents, tables=tables)
    return out, Pruning(3, "effects", removed_edges=tuple(removed_edges))


#: The rules in the order :func:`prune` applies them.
RULES = (prune_conditions, prune_effects, prune_barren)


def prune(dbn: PlanDBN) -> tuple[PlanDBN, tuple[Pruning, ...]]:
    """Apply the three rules to a fixed point; return the pruned network and what each step did."""
    records: list[Pruning] = []
    while True:
        changed = False
        for rule in RULES:
            dbn, rec = rule(dbn)
            if rec.changed:
                records.append(rec)
                changed = True
        if not changed:
            return dbn, tuple(records)


# ------------------------------------------------------------------------------------------------
# The pruned network, built directly
# ------------------------------------------------------------------------------------------------


def build_pruned_dbn(problem: GroundProblem, model: ProbabilityModel, order: Sequence[Happening],
                     belief: Mapping[str, float] | None = None, executing: Iterable[str] = (),
                     overall: str = "chain") -> PlanDBN:
    """Build the pruned plan DBN directly, layer by layer (the paper's construction).

    Happening and over-all nodes are roots whose CPD is the probability of
    success given their required values; a fact node exists in layer ``i``
    when it is required there, is a goal fact in ``S_N``, or its value in
    ``S_(i+1)`` exists and is not set by an effect of ``h(i+1)``.  The result
    is the same network as ``prune(build_dbn(...))[0]``.
    """
    b = _Builder(problem, model, order, belief, executing, overall)
    p, n = problem, b.n
    facts = p.facts
    # Rule 2's choice, node by node: each happening / over-all node wants a value of each of its
    # condition facts (none if its own literals want both); a fact is fixed to the value all its
    # requiring nodes agree on, else to true.
    wants: dict[tuple[str, int], set[int]] = {}

    def child(lits_by_layer):
        req: dict[tuple[str, int], set[bool]] = {}
        for j, lits in lits_by_layer:
            for lit in lits:
                req.setdefault((lit.fact, j), set()).add(lit.positive)
        for key, vals in req.items():
            prefs = wants.setdefault(key, set())
            if len(vals) == 1:
                prefs.add(int(next(iter(vals))))

    spans_by_end = {last + 1: (k, a) for k, last, a in b.spans if last < n}
    for k, last, a in b.spans:
        inv = p.invariants(a)
        if inv and overall == "chain":
            for j in range(k, last + 1):
                child([(j, inv)])
        elif inv and last == n:
            child([(j, inv) for j in range(k, n + 1)])
    for i, h in enumerate(b.order, 1):
        lits = [(i - 1, p.conditions(h))]
        if h.kind is HappeningKind.END and overall == "direct":
            k, a = spans_by_end[i]
            lits += [(j, p.invariants(a)) for j in range(k, i)]
        child(lits)
    fixed = {key: (next(iter(v)) if len(v) == 1 else 1) for key, v in wants.items()}

    def sat(lits, j):
        return all(fixed[(lit.fact, j)] == int(lit.positive) for lit in lits)

    effects = [b.effect_p(h) for h in b.order]
    goal_facts = set(b.goal_facts())
    alive: dict[tuple[str, int], bool] = {}
    for f in facts:
        alive[(f, n)] = (f, n) in fixed or f in goal_facts
        for j in range(n - 1, -1, -1):
            alive[(f, j)] = ((f, j) in fixed
                             or (alive[(f, j + 1)] and f not in effects[j]))

    def add_fact(f, j):
        if not alive[(f, j)]:
            return
        name = fact_node(f, j)
        if j == 0:
            b.add(name, FACT, 0, f, (), _root(b.belief[f]))
        elif f in effects[j - 1]:
            pt = effects[j - 1][f]
            b.add(name, FACT, j, f, (happening_node(b.order[j - 1], j),),
                  np.array([[1.0 - pt, 1.0 - pt], [pt, pt]]))
        else:
            b.add(name, FACT, j, f, (fact_node(f, j - 1),),
                  _spontaneous(model.appear(f), model.disappear(f)))
        if (f, j) in fixed:
            b.evidence[name] = fixed[(f, j)]

    def add_overall(j):
        if overall != "chain":
            return
        for k, last, a in b.spans:
            if p.invariants(a) and k <= j <= last:
                name = overall_node(a, j)
                b.add(name, OVERALL, j, a, (), _root(1.0 if sat(p.invariants(a), j) else 0.0))
                b.evidence[name] = 1

    for f in facts:
        add_fact(f, 0)
    add_overall(0)
    for i, h in enumerate(b.order, 1):
        ok = sat(p.conditions(h), i - 1)
        if h.kind is HappeningKind.END:
            k, a = spans_by_end[i]
            if overall == "direct":
                ok = ok and all(sat(p.invariants(a), j) for j in range(k, i))
            pt = 1.0 if ok else 0.0
        else:
            pt = model.success(h.action) if ok else 0.0
        name = happening_node(h, i)
        b.add(name, HAPPENING, i, str(h), (), _root(pt))
        b.evidence[name] = 1
        for f in facts:
            add_fact(f, i)
        add_overall(i)
    if overall == "direct":
        for k, last, a in b.spans:
            if last == n and p.invariants(a):
                name = overall_node(a, n)
                ok = all(sat(p.invariants(a), j) for j in range(k, n + 1))
                b.add(name, OVERALL, n, a, (), _root(1.0 if ok else 0.0))
                b.evidence[name] = 1
    greq: dict[str, list[bool]] = {}
    for lit in p.goal:
        greq.setdefault(fact_node(lit.fact, n), []).append(lit.positive)
    gparents = list(greq)
    b.add(goal_node(n), GOAL, n, "goal", gparents, _table(len(gparents), _literal_test(gparents, greq)))
    return b.result()


# ------------------------------------------------------------------------------------------------
# pgmpy
# ------------------------------------------------------------------------------------------------


def import_pgmpy():
    """Import pgmpy (slow: about two seconds) without its deprecation warnings; return the module."""
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", FutureWarning)
        warnings.simplefilter("ignore", DeprecationWarning)
        import pgmpy
        import pgmpy.estimators  # noqa: F401  (warns on first import)
        import pgmpy.inference  # noqa: F401
        import pgmpy.models  # noqa: F401
    return pgmpy


def to_pgmpy(dbn) -> Any:
    """The pgmpy ``DiscreteBayesianNetwork`` of a network's ``nodes``, ``edges``, ``parents`` and ``tables``."""
    import_pgmpy()
    from pgmpy.factors.discrete import TabularCPD
    from pgmpy.models import DiscreteBayesianNetwork

    net = DiscreteBayesianNetwork()
    net.add_nodes_from(dbn.nodes)
    net.add_edges_from(dbn.edges)
    cpds = []
    for node in dbn.nodes:
        ps = list(dbn.parents[node])
        t = dbn.tables[node]
        cpds.append(TabularCPD(node, 2, t.reshape(2, -1), evidence=ps or None,
                               evidence_card=[2] * len(ps) or None))
    net.add_cpds(*cpds)
    return net
