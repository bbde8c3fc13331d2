"""The compiled model: docs/MODEL.md's arithmetic in fact indices, once per (problem, model).

This module is the floor below :mod:`olisipo_pgm.dbn`, :mod:`olisipo_pgm.evaluator`,
:mod:`olisipo_pgm.search` and :mod:`olisipo_pgm.world`.  Everything those four
compute from the model's numbers comes from here:

- the per-fact two-state chain of spontaneous change (docs/MODEL.md section 3):
  ``appear`` ``a``, ``disappear`` ``d``, its fixed point ``π = a / (a + d)``
  and its eigenvalue ``λ = 1 - a - d``, and one closed form for ``k`` layers
  of drift, :func:`drift`: ``π + λ^k (q - π)``;
- the per-happening index form (:class:`CompiledHappening`): conditions as
  ``(fact index, value)``, effects as ``(fact index, P(f = T) after the
  effect)`` (:func:`p_true_after`: add -> ``effect``, delete ->
  ``1 - effect``, the add wins), over-all literals, the success factor and
  the bit masks of PGen's deterministic successor;
- the layer-0 belief (:func:`resolve_belief`), the executing set
  (:func:`check_executing`) and the restatement of orders that leave actions
  open (:func:`release_open_actions`);
- :class:`ReferenceEvaluator`, the slow, readable statement of the fast
  evaluator's per-fact chain operations.  The written-out hot loops
  (:meth:`olisipo_pgm.evaluator.IncrementalEvaluator.push_compiled` and PGen's
  goal bound) are tested bit for bit against it and against :func:`drift`
  (``tests/test_compiled.py``).

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem, Happening
>>> from olisipo_pgm.model import load_model
>>> b = bundled("sf3/p1")
>>> problem = load_problem(*b.pddl_paths())
>>> cm = compile_model(problem, load_model(b.model, problem))
>>> c = cm.happening(Happening.parse("end (go_maintain_machine m1)"))
>>> [(problem.facts[f], p) for f, p in c.effects]
[('(machine_is_maintained m1)', 0.85)]
>>> i = problem.fact_index["(machine_is_working m1)"]
>>> cm.appear[i], cm.disappear[i], round(drift(1.0, 2, cm.pi[i], cm.lam[i]), 6)
(0.0, 0.02, 0.9604)
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType

from .errors import InputError
from .identity import IdentityCache
from .model import ProbabilityModel
from .pddl import GroundProblem, Happening, HappeningKind, Literal

__all__ = ["chain_parameters", "closed_form", "drift", "p_true_after", "literal_masks", "CompiledHappening",
           "CompiledModel", "compile_model", "resolve_belief", "check_executing",
           "release_open_actions", "ReferenceEvaluator"]


# ------------------------------------------------------------------------------------------------
# The per-fact chain of spontaneous change
# ------------------------------------------------------------------------------------------------


def chain_parameters(appear: float, disappear: float) -> tuple[float, float]:
    """Return ``(π, λ)`` of the chain ``M = [[1-a, a], [d, 1-d]]`` of one fact.

    ``π = a / (a + d)`` is the chain's fixed point (0 when ``a + d = 0``, where
    every state is fixed and ``λ = 1`` makes :func:`drift` the identity) and
    ``λ = 1 - a - d`` its second eigenvalue.

    >>> chain_parameters(0.0, 0.02)
    (0.0, 0.98)
    >>> chain_parameters(0.0, 0.0)
    (0.0, 1.0)
    """
    s = appear + disappear
    return (appear / s if s > 0.0 else 0.0), 1.0 - s


def closed_form(q: float, k: int, pi: float, lam: float) -> float:
    """Return ``π + λ^k (q - π)``, the chain's ``k``-th power applied to ``P(f = T) = q``, as written.

    The one statement of the closed form.  ``M^k`` of the chain
    ``M = [[1-a, a], [d, 1-d]]`` maps ``q`` to ``π + λ^k (q - π)``; the formula
    is exact for ``a + d = 2`` (``λ = -1``) too.  Evaluated as written, with no
    shortcut and no clipping: use :func:`drift` for a probability.  PGen's goal
    bound (:mod:`olisipo_pgm.bounds`) uses it directly for the literal ``f = v``
    (``q`` then ``P(f = v)``, ``pi`` the fixed point of ``v``): an upper bound
    needs no clipping, and evaluating it exactly as the bound always has keeps
    the search's decisions where they were, to the bit.

    >>> closed_form(1.0, 3, 0.0, 0.5)
    0.125
    """
    return pi + lam ** k * (q - pi)


def drift(q: float, k: int, pi: float, lam: float) -> float:
    """Return ``P(f = T)`` after ``k`` layers of spontaneous change from ``P(f = T) = q``.

    :func:`closed_form`, clipped to [0, 1]: round-off may step a hair outside
    (e.g. when ``a + d > 1``).  No change for ``k <= 0`` or ``λ = 1``
    (``M = I``): the formula is not evaluated, so ``q`` comes back bit for bit.

    Parameters
    ----------
    q : float
        ``P(f = T)`` at the fact's last layer.
    k : int
        Layers to advance.
    pi, lam : float
        The chain's ``π`` and ``λ`` (:func:`chain_parameters`).

    >>> drift(1.0, 3, 0.0, 0.5)
    0.125
    >>> drift(0.3, 5, 0.0, 1.0)
    0.3
    """
    if k <= 0 or lam == 1.0:
        return q
    # closed_form(q, k, pi, lam), inlined: the evaluator's key() and p_success() call drift per
    # fact, and the second call cost them ~10% (tests/test_compiled.py checks the two are equal)
    x = pi + lam ** k * (q - pi)
    return 0.0 if x < 0.0 else (1.0 if x > 1.0 else x)


def p_true_after(positive: bool, effect: float) -> float:
    """Return ``P(f = T)`` after an effect on ``f`` of probability ``effect`` (docs/MODEL.md section 3).

    An add effect makes ``f`` true with probability ``effect``; a delete effect
    makes it false with that probability, so ``P(f = T) = 1 - effect`` (the fix
    of the original code, which used ``effect`` for deletes too).

    >>> p_true_after(True, 0.8), round(p_true_after(False, 0.8), 12)
    (0.8, 0.2)
    """
    return effect if positive else 1.0 - effect


def literal_masks(literals: Iterable[Literal], fact_index: Mapping[str, int]) -> tuple[int, int]:
    """Return ``(positive, negative)``: the bit masks of the facts of positive and negative literals.

    >>> literal_masks([Literal("(p)", True), Literal("(q)", False)], {"(p)": 0, "(q)": 1})
    (1, 2)
    """
    pos = neg = 0
    for lit in literals:
        if lit.positive:
            pos |= 1 << fact_index[lit.fact]
        else:
            neg |= 1 << fact_index[lit.fact]
    return pos, neg


# ------------------------------------------------------------------------------------------------
# Belief, executing set, actions left open
# ------------------------------------------------------------------------------------------------


def resolve_belief(problem: GroundProblem, model: ProbabilityModel,
                   belief: Mapping[str, float] | None = None) -> dict[str, float]:
    """Return the layer-0 belief of every fact.

    ``None`` means the model's belief for a plan made from ``:init`` (its
    ``initial`` section over ``:init``); a mapping overrides it fact by fact
    (a fact it does not name keeps the model's belief).

    Raises
    ------
    InputError
        If the mapping names a fact the problem lacks or a value outside [0, 1].

    >>> from olisipo_pgm.data import bundled
    >>> from olisipo_pgm.pddl import load_problem
    >>> p = load_problem(*bundled("sf3").pddl_paths())
    >>> resolve_belief(p, ProbabilityModel.default(p), {"(machine_is_working m1)": 0.5})["(machine_is_working m1)"]
    0.5
    """
    out = model.initial_belief(problem.facts)
    if belief is not None:
        for f, v in belief.items():
            if f not in problem.fact_index:
                raise InputError(f"belief names unknown fact {f}")
            v = float(v)
            if not 0.0 <= v <= 1.0:
                raise InputError(f"belief of {f} must be in [0, 1], found {v}")
            out[f] = v
    return out


def check_executing(problem: GroundProblem, executing: Iterable[str]) -> tuple[str, ...]:
    """Return the actions executing at layer 0, sorted and checked.

    Raises
    ------
    InputError
        On an unknown or an instantaneous action.
    """
    out = []
    for a in executing:
        if a not in problem.actions:
            raise InputError(f"unknown executing action {a}")
        if not problem.actions[a].durative:
            raise InputError(f"executing action {a} is instantaneous")
        out.append(a)
    return tuple(sorted(set(out)))


def release_open_actions(problem: GroundProblem, model: ProbabilityModel, order: Sequence[Happening],
                         executing: Iterable[str] = ()):
    """Restate an order so that actions it leaves open carry no over-all requirement.

    In docs/MODEL.md section 3 an over-all literal constrains ``P(A)`` only through
    the end of its action.  An order that leaves an action open (started and
    never ended, or executing at layer 0 and never ended) therefore puts no
    requirement on that action's over-all literals.  The incremental evaluator
    and the network built for a prefix require them all the same (the tighter
    value the search prunes with, see :mod:`olisipo_pgm.evaluator`); evaluating
    the restated order gives docs/MODEL.md's ``P(H1 = … = HN = T)`` exactly.

    Returns ``(problem, model, order, executing)``: actions executing at layer 0
    that the order never touches are dropped, and each start left open is
    replaced by the start of a copy of its action without over-all literals
    (under the same name when the order has no other occurrence of the action,
    else under ``(name a1 … ~open)`` with the same success and effect
    probabilities).  An order that closes every action comes back unchanged.

    Raises
    ------
    InputError
        On an unknown or instantaneous executing action (:func:`check_executing`).

    >>> from olisipo_pgm.data import bundled
    >>> from olisipo_pgm.pddl import load_problem
    >>> p = load_problem(*bundled("sf3").pddl_paths())
    >>> h = p.happening("start (go_maintain_machine m1)")
    >>> p2, _, order, _ = release_open_actions(p, ProbabilityModel.default(p), [h])
    >>> p2.invariants(order[0].action), p.invariants(h.action) != ()
    ((), True)
    """
    order = list(order)
    executing = check_executing(problem, executing)
    touched = {h.action for h in order}
    kept_executing = tuple(a for a in executing if a in touched)
    open_at: dict[str, int] = {}
    for i, h in enumerate(order):
        if h.kind is HappeningKind.START:
            open_at[h.action] = i
        elif h.kind is HappeningKind.END:
            open_at.pop(h.action, None)
    if not open_at and len(kept_executing) == len(executing):
        return problem, model, order, executing
    actions = dict(problem.actions)
    successes, effects = dict(model.successes), dict(model.effects)
    for a, i in open_at.items():
        act = problem.actions[a]
        if not act.overall_conditions:
            continue
        alone = sum(1 for h in order if h.action == a) == 1 and a not in kept_executing
        name = a if alone else a[:-1] + " ~open)"
        actions[name] = dataclasses.replace(act, name=name, overall_conditions=())
        if name != a:
            if a in model.successes:
                successes[name] = model.successes[a]
            for (b, f), v in model.effects.items():
                if b == a:
                    effects[(name, f)] = v
            order[i] = Happening(HappeningKind.START, name)
    problem = dataclasses.replace(problem, actions=MappingProxyType(actions))
    model = dataclasses.replace(model, successes=MappingProxyType(successes),
                                effects=MappingProxyType(effects))
    return problem, model, order, kept_executing


# ------------------------------------------------------------------------------------------------
# The compiled model
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class CompiledHappening:
    """One happening in fact indices (docs/MODEL.md section 3), computed once per (problem, model).

    Attributes
    ----------
    kind : HappeningKind
    action : str
    happening : Happening
    success : float
        The factor the happening adds to ``P(A)``: ``success(a)`` for a start or
        an instantaneous action, 1 for an end (docs/MODEL.md section 2).
    conditions : tuple of (int, bool)
        Its condition literals as ``(fact index, value)``.
    effects : tuple of (int, float)
        ``(fact index, P(f = T) after the effect)`` (:func:`p_true_after`), one
        entry per fact, the add winning over a delete of the same fact.
    invariants : tuple of (int, bool)
        The over-all literals of a durative action's start or end (empty for an
        instantaneous action).
    cond_pos, cond_neg, add, delete : int
        Bit masks of the positive and negative conditions and of the facts the
        effects make true and false (a fact both added and deleted is in ``add``
        only): the deterministic successor is ``(s & ~delete) | add``.
    """

    kind: HappeningKind
    action: str
    happening: Happening
    success: float
    conditions: tuple[tuple[int, bool], ...]
    effects: tuple[tuple[int, float], ...]
    invariants: tuple[tuple[int, bool], ...]
    cond_pos: int
    cond_neg: int
    add: int
    delete: int


class CompiledModel:
    """The model's numbers of one (problem, model) pair in fact indices.

    Build it with :func:`compile_model`, which caches it.  Everything here is
    immutable once computed (tuples; happenings and invariants are compiled on
    first use and cached).

    Attributes
    ----------
    problem : GroundProblem
    model : ProbabilityModel
    appear, disappear : tuple of float
        Per fact index.
    pi, lam : tuple of float
        Per fact index, the chain's ``π`` and ``λ`` (:func:`chain_parameters`).
    belief : tuple of float
        The model's layer-0 belief per fact index (``initial`` over ``:init``).
    goal : tuple of (int, bool or None)
        The goal's facts, each with its required value (None when the goal
        requires both values, which no state satisfies).
    goal_pos, goal_neg : int
        Bit masks of the goal's positive and negative literals.
    """

    def __init__(self, problem: GroundProblem, model: ProbabilityModel):
        self.problem = problem
        self.model = model
        facts = problem.facts
        self.appear = tuple(model.appear(f) for f in facts)
        self.disappear = tuple(model.disappear(f) for f in facts)
        chains = [chain_parameters(a, d) for a, d in zip(self.appear, self.disappear)]
        self.pi = tuple(pi for pi, _ in chains)
        self.lam = tuple(lam for _, lam in chains)
        self.belief = tuple(model.belief(f) for f in facts)
        idx = problem.fact_index
        groups: dict[int, list[bool]] = {}
        for lit in problem.goal:
            groups.setdefault(idx[lit.fact], []).append(lit.positive)
        self.goal = tuple((f, vals[0] if len(set(vals)) == 1 else None) for f, vals in groups.items())
        self.goal_pos, self.goal_neg = literal_masks(problem.goal, idx)
        self._happenings: dict[Happening, CompiledHappening] = {}
        #: ``known(h)``: the compiled form of ``h`` if :meth:`happening` compiled it already, else
        #: None -- the cache's own ``dict.get``, so that a hot caller looks up without a Python frame
        self.known = self._happenings.get
        self._invariants: dict[str, tuple[tuple[int, bool], ...]] = {}
        self._invariant_masks: dict[str, tuple[int, int]] = {}

    def invariants(self, action: str) -> tuple[tuple[int, bool], ...]:
        """Return the over-all literals of ``action`` as ``(fact index, value)``."""
        got = self._invariants.get(action)
        if got is None:
            idx = self.problem.fact_index
            got = tuple((idx[lit.fact], lit.positive) for lit in self.problem.invariants(action))
            self._invariants[action] = got
        return got

    def invariant_masks(self, action: str) -> tuple[int, int]:
        """Return the (positive, negative) bit masks of the over-all literals of ``action``."""
        got = self._invariant_masks.get(action)
        if got is None:
            got = literal_masks(self.problem.invariants(action), self.problem.fact_index)
            self._invariant_masks[action] = got
        return got

    def effect_probabilities(self, h: Happening) -> tuple[tuple[int, float], ...]:
        """Return ``(fact index, P(f = T) after the effect)`` per fact ``h`` has an effect on.

        The add wins: a fact both added and deleted keeps the add's probability
        (``problem.effects`` is already normalised so; this keeps the rule in one place).
        """
        idx = self.problem.fact_index
        a = h.action
        out: dict[int, float] = {}
        added: set[int] = set()
        for lit in self.problem.effects(h):
            f = idx[lit.fact]
            if f in added:
                continue
            out[f] = p_true_after(lit.positive, self.model.effect(a, lit.fact))
            if lit.positive:
                added.add(f)
        return tuple(out.items())

    def happening(self, h: Happening | str) -> CompiledHappening:
        """Return the index form of ``h`` (checked against the problem on first use).

        Raises
        ------
        InputError
            If ``h`` is not a happening of the problem.
        """
        c = self._happenings.get(h)
        if c is None:
            p = self.problem
            try:
                hh = p.happening(h)
            except ValueError as exc:
                raise InputError(str(exc)) from None
            c = self._happenings.get(hh)
            if c is None:
                idx = p.fact_index
                a = hh.action
                conds = p.conditions(hh)
                cond_pos, cond_neg = literal_masks(conds, idx)
                add, delete = literal_masks(p.effects(hh), idx)
                c = CompiledHappening(
                    kind=hh.kind, action=a, happening=hh,
                    success=1.0 if hh.kind is HappeningKind.END else self.model.success(a),
                    conditions=tuple((idx[lit.fact], lit.positive) for lit in conds),
                    effects=self.effect_probabilities(hh),
                    invariants=self.invariants(a) if hh.kind is not HappeningKind.INSTANT else (),
                    cond_pos=cond_pos, cond_neg=cond_neg, add=add, delete=delete & ~add)
                self._happenings[hh] = c
            if isinstance(h, Happening):
                self._happenings[h] = c
        return c


_COMPILED = IdentityCache(16)


def compile_model(problem: GroundProblem, model: ProbabilityModel) -> CompiledModel:
    """Return the (cached) :class:`CompiledModel` of ``problem`` and ``model``.

    The cache holds the last few pairs by identity (:class:`~olisipo_pgm.identity.IdentityCache`):
    the thousands of evaluators and worlds of an experiment share one.
    """
    return _COMPILED.get_or_make((problem, model), (), lambda: CompiledModel(problem, model))


# ------------------------------------------------------------------------------------------------
# The slow reference of the fast evaluator's chain operations
# ------------------------------------------------------------------------------------------------


class ReferenceEvaluator:
    """The per-fact chain operations of the fast evaluator, one readable helper each.

    The state of docs/MODEL.md section 3's pruned DBN for a prefix, fact by fact:
    ``q[f] = P(f = T | requirements so far)`` at the fact's last touched layer
    ``last[f]``, and the over-all literals held on it by open actions
    (``hold_t[f]``, ``hold_f[f]`` counts).  A held fact keeps its value and
    loses ``stay_v = P(v -> v)`` per layer; the product of the stay factors of
    held facts is kept as one number ``r_prod`` (with ``r_zero`` counting
    factors that are 0).  :meth:`push` applies a happening as the sequence
    conditions, end's release of its holds, success, effects, start's holds —
    the order :meth:`olisipo_pgm.evaluator.IncrementalEvaluator.push_compiled`
    writes out inline.  The two are tested bit for bit against each other.

    Parameters
    ----------
    cm : CompiledModel
    belief : Mapping[str, float], optional
        Layer-0 belief (:func:`resolve_belief`).
    executing : iterable of str
        Actions executing at layer 0: their over-all literals hold from layer 0.
    """

    def __init__(self, cm: CompiledModel, belief: Mapping[str, float] | None = None,
                 executing: Iterable[str] = ()):
        self.cm = cm
        b = resolve_belief(cm.problem, cm.model, belief)
        n = len(cm.problem.facts)
        self.q = [b[f] for f in cm.problem.facts]
        self.last = [0] * n
        self.hold_t = [0] * n
        self.hold_f = [0] * n
        self.p = 1.0
        self.r_prod = 1.0
        self.r_zero = 0
        self.open: dict[str, int] = {}
        self.layer = 0
        for a in check_executing(cm.problem, executing):
            self.open[a] = 0
            for f, v in cm.invariants(a):
                self.require(f, v)
                self.add_hold(f, v)

    # -- one fact ----------------------------------------------------------------------------

    def held(self, f: int) -> bool:
        """Whether an over-all literal of an open action holds ``f``."""
        return bool(self.hold_t[f] or self.hold_f[f])

    def held_value(self, f: int) -> bool | None:
        """The value ``f`` is held to (None when held both ways, which no layer satisfies)."""
        t, fl = self.hold_t[f], self.hold_f[f]
        if t and fl:
            return None
        return bool(t)

    def advance(self, f: int, layer: int) -> None:
        """Bring fact ``f`` to ``layer``; a held fact's decay is already in ``r_prod``."""
        k = layer - self.last[f]
        if k > 0:
            if not self.held(f):
                self.q[f] = drift(self.q[f], k, self.cm.pi[f], self.cm.lam[f])
            self.last[f] = layer

    def p_true(self, f: int, layer: int) -> float:
        """``P(f = T | requirements so far)`` at ``layer`` (no state changes)."""
        if self.held(f):
            return self.q[f]
        return drift(self.q[f], layer - self.last[f], self.cm.pi[f], self.cm.lam[f])

    def require(self, f: int, value: bool) -> None:
        """Multiply ``P(A)`` by ``P(f = value)`` at the fact's current layer and fix it to ``value``."""
        q = self.q[f]
        self.p *= q if value else 1.0 - q
        self.q[f] = 1.0 if value else 0.0

    def stay(self, f: int) -> float | None:
        """Per-layer factor of a held fact (``P(v -> v)``), or None if the fact is not held."""
        t, fl = self.hold_t[f], self.hold_f[f]
        if t and fl:
            return 0.0
        if t:
            return 1.0 - self.cm.disappear[f]
        if fl:
            return 1.0 - self.cm.appear[f]
        return None

    def r_remove(self, f: int) -> None:
        """Take the stay factor of ``f`` out of the product."""
        s = self.stay(f)
        if s is not None:
            if s == 0.0:
                self.r_zero -= 1
            else:
                self.r_prod /= s

    def r_add(self, f: int) -> None:
        """Put the stay factor of ``f`` into the product."""
        s = self.stay(f)
        if s is not None:
            if s == 0.0:
                self.r_zero += 1
            else:
                self.r_prod *= s

    def add_hold(self, f: int, value: bool) -> None:
        """Hold ``f`` to ``value`` (an over-all literal of an action that opens)."""
        self.r_remove(f)
        if value:
            self.hold_t[f] += 1
        else:
            self.hold_f[f] += 1
        self.r_add(f)

    def release_hold(self, f: int, value: bool) -> None:
        """Release one hold of ``f`` to ``value`` (an over-all literal of an action that ends)."""
        self.r_remove(f)
        if value:
            self.hold_t[f] -= 1
        else:
            self.hold_f[f] -= 1
        self.r_add(f)

    # -- one happening -----------------------------------------------------------------------

    def push(self, c: CompiledHappening) -> float:
        """Append ``c`` as layer ``i = n + 1`` and return ``P(A)`` of the prefix.

        Raises
        ------
        InputError
            For the end of an action that is not open or the start of one that is.
        """
        n = self.layer
        i = n + 1
        if c.kind is HappeningKind.END and c.action not in self.open:
            raise InputError(f"{c.happening}: {c.action} is not open")
        if c.kind is HappeningKind.START and c.action in self.open:
            raise InputError(f"{c.happening}: {c.action} is already open")
        # Conditions are required in S(i-1) (rule 2 fixes them).
        for f, v in c.conditions:
            self.advance(f, n)
            self.require(f, v)
        if c.kind is HappeningKind.END:
            # The end's over-all literals were held over S_k .. S_(i-1): release them there.
            for f, v in c.invariants:
                self.advance(f, n)
                self.release_hold(f, v)
            del self.open[c.action]
        else:
            self.p *= c.success
        # A held fact with an effect in this layer follows the effect, not its stay factor.
        for f, _ in c.effects:
            if self.held(f):
                self.advance(f, n)
                self.r_remove(f)
        self.p *= 0.0 if self.r_zero else self.r_prod   # held facts through layer i
        for f, pt in c.effects:
            self.q[f] = pt          # rule 3: the effect replaces the fact's value under H = T
            self.last[f] = i
            if self.held(f):
                self.r_add(f)
                v = self.held_value(f)
                if v is None:
                    self.p = 0.0    # held both ways
                else:
                    self.require(f, v)
        if c.kind is HappeningKind.START:
            for f, v in c.invariants:
                self.advance(f, i)
                self.require(f, v)
                self.add_hold(f, v)
            self.open[c.action] = i
        if self.p > 1.0:
            self.p = 1.0            # round-off of dividing stay factors back out
        self.layer = i
        return self.p

    def p_success(self) -> float:
        """``P(A ∩ G)``: ``P(A)`` times the goal literals at the last layer."""
        p = self.p
        for f, v in self.cm.goal:
            if v is None:
                return 0.0
            q = self.p_true(f, self.layer)
            p *= q if v else 1.0 - q
        return p
