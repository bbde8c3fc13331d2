"""The fast incremental evaluator of a total order of happenings (docs/MODEL.md section 3).

After the three pruning rules, the probability of a total order is the product
of the ``success`` factors of its starts and instantaneous actions and, for
every fact, the probability that the fact's two-state chain takes the values it
is required to take (conditions, over-all literals of open actions, the goal).
Given that every happening succeeds, facts are independent at layer 0 and
evolve independently, so each fact is tracked on its own:

- its distribution ``q = P(f = T | requirements so far)`` at the layer it was
  last *touched* (the mass of the requirements goes into one running scalar,
  ``P(A)``);
- an untouched fact is advanced lazily with the closed-form power of its
  spontaneous-change matrix ``M = [[1-a, a], [d, 1-d]]``:
  ``q_k = pi + (1-a-d)^k (q_0 - pi)`` with ``pi = a / (a+d)`` (``M^k = I`` when
  ``a + d = 0``; the formula is exact for ``a + d = 2`` as well);
- a requirement ``f = v`` multiplies ``P(A)`` by ``q_v`` and sets ``q`` to ``v``;
- an effect under ``H = T`` replaces ``q`` by ``effect(a, f)`` for an add and
  by ``1 - effect(a, f)`` for a delete (docs/MODEL.md's fix of the original);
- an over-all literal ``f = v`` of an open action is a *hold*: while it lasts
  the fact keeps ``v`` and loses ``stay_v = P(v -> v)`` per layer.  The product
  of ``stay_v`` over held facts is kept as one number, so a layer costs one
  multiplication whatever the number of invariants (an action executing at
  layer 0 holds from layer 0, docs/MODEL.md section 3).

Every push is O(conditions + effects + invariants of the happening) and is
undone by :meth:`IncrementalEvaluator.pop` from a log.  The chain parameters,
the closed form and the happenings' index forms are those of
:mod:`olisipo_pgm.compiled`, whose :class:`~olisipo_pgm.compiled.ReferenceEvaluator`
states each per-fact operation once; :meth:`IncrementalEvaluator.push_compiled`
writes them out for speed and is tested against it bit for bit.

``P(A)`` is a product of one factor per requirement, so it falls below the
smallest float on long or improbable plans while each fact's distribution does
not.  It is kept as a mantissa ``p`` and an integer scale ``s``:
``P(A) = p · 2^-s``.  ``s`` is 0 until ``p`` falls below ``2^-512``; from then
on, whenever ``p`` falls below 1 it is brought back into ``[2^511, 2^512)`` by a
power of two (exact: only the exponent moves).  Floating-point rounding does not
depend on the exponent away from subnormals, so whenever the plain product is a
normal float, ``p · 2^-s`` is that product bit for bit; below, the plain product
would be subnormal or 0 while ``p`` keeps its 53 bits.  A push whose own factors
take the mantissa below the normal floats is redone from the same value with its
mantissa near ``2^512`` (room for factors down to ``2^-1533``).
:attr:`IncrementalEvaluator.p_actions` and :meth:`~IncrementalEvaluator.p_success`
return the plain float (``ldexp``); :attr:`~IncrementalEvaluator.scaled_p_actions`
and :meth:`~IncrementalEvaluator.scaled_p_success` the pair,
:meth:`~IncrementalEvaluator.log_p_actions` and
:meth:`~IncrementalEvaluator.log_p_success` the natural log.
:class:`LogEvaluator` returns :class:`LogProb` values, for PGen's search in
log space (docs/MODEL.md section 9).

For a prefix that leaves actions open, ``P(A)`` also requires the over-all
literals of the open actions to have held at every layer so far (the end of an
open action will require it anyway).  On a complete order it is exactly
``P(H1 = ... = HN = T)`` of docs/MODEL.md; on a prefix it is the tighter bound the
search prunes with, and still never increases as happenings are appended
(Proposition 2).  :mod:`olisipo_pgm.dbn` builds the same quantity explicitly
through its over-all chain nodes.

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem, Happening
>>> from olisipo_pgm.model import load_model
>>> b = bundled("sf3/p1")
>>> problem = load_problem(*b.pddl_paths())
>>> model = load_model(b.model, problem)
>>> ev = IncrementalEvaluator(problem, model)
>>> ev.p_actions, round(ev.p_success(), 12)
(1.0, 0.0)
>>> round(ev.push(Happening.parse("start (go_maintain_machine m1)")), 6)  # 0.75 * (1 - 0.02): over-all in S1
0.735
>>> round(ev.push(Happening.parse("end (go_maintain_machine m1)")), 6)  # at-end in S1: already required
0.735
>>> ev.pop(); len(ev.order)
1
"""

from __future__ import annotations

from collections.abc import Hashable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from math import frexp, inf, ldexp, log, log10
from typing import NamedTuple

from .compiled import (CompiledHappening, ReferenceEvaluator, check_executing, compile_model, drift,
                       release_open_actions, resolve_belief)
from .errors import InputError
from .model import ProbabilityModel
from .pddl import GroundProblem, Happening, HappeningKind, Literal, open_sets

__all__ = ["IncrementalEvaluator", "LogEvaluator", "LogProb", "LOG_ZERO", "Underflow", "MIN_NORMAL",
           "Evaluation", "ChainState", "evaluate_order", "required_literals", "resolve_belief", "log10_of_scaled"]

#: Digits kept of each fact's distribution in :meth:`IncrementalEvaluator.key`, so that two
#: prefixes reaching the same distributions along different float paths share a key.
KEY_DIGITS = 12

_START, _END = HappeningKind.START, HappeningKind.END

#: The smallest positive normal float (``sys.float_info.min``): below it a plain product loses bits.
MIN_NORMAL = 2.0 ** -1022
#: The mantissa of ``P(A)`` is rescaled when it falls below ``2 ** -SCALE_BITS`` (and, once scaled,
#: below 1), to ``[2 ** (SCALE_BITS - 1), 2 ** SCALE_BITS)``.
SCALE_BITS = 512
_TINY = 2.0 ** -SCALE_BITS
_HIGH = 2.0 ** (SCALE_BITS - 1)


def _normalize(p: float, scale: int) -> tuple[float, int]:
    """``(p', s')`` with ``p' · 2^-s' = p · 2^-scale`` exactly and ``p'`` in ``[2^511, 2^512)`` (0 stays 0)."""
    if p == 0.0:
        return 0.0, scale
    m, e = frexp(p)
    return ldexp(m, SCALE_BITS), scale + SCALE_BITS - e
_LOG2 = log(2.0)
_LOG10_2 = log10(2.0)


class Underflow(ArithmeticError):
    """Raised by a guarded evaluator when a plain value would fall below :data:`MIN_NORMAL`.

    PGen's first pass runs guarded until it holds an incumbent of at least
    :data:`MIN_NORMAL`; on this it starts again in log space (docs/MODEL.md section 9).
    """


class LogProb(float):
    """A probability held as its natural log, for the search in log space.

    ``x * q``, with ``q`` a plain probability (a float), is the :class:`LogProb`
    of the product (``log q`` added; :data:`LOG_ZERO` for ``q = 0``), and two
    :class:`LogProb` compare as the probabilities they hold (the log is
    increasing).  These are the only operations PGen's branch and bound applies
    to a value, so the same loop runs on plain floats and on :class:`LogProb`.
    Anything else (``+``, ``-x``) is the float arithmetic of the logs.

    >>> x = LogProb(log(0.5)) * 0.5
    >>> type(x).__name__, round(float(x), 12) == round(log(0.25), 12), x > LogProb(log(0.2))
    ('LogProb', True, True)
    >>> LogProb(0.0) * 0.0 == LOG_ZERO
    True
    """

    __slots__ = ()

    def __mul__(self, q):
        if type(q) is LogProb:
            raise TypeError("a LogProb multiplies plain probabilities only")
        return LogProb(float(self) + log(q)) if q > 0.0 else LOG_ZERO

    __rmul__ = __mul__

    def __repr__(self) -> str:
        return f"LogProb({float(self)!r})"


#: ``log 0``.
LOG_ZERO = LogProb(-inf)


def log10_of_scaled(p: float, s: int) -> float:
    """Return ``log10(p · 2^-s)`` (``-inf`` for ``p = 0``) without forming the product.

    >>> log10_of_scaled(0.5, 0) == log10(0.5), round(log10_of_scaled(0.5, 1100), 6)
    (True, -331.434025)
    """
    return log10(p) - s * _LOG10_2 if p > 0.0 else -inf


@dataclass(frozen=True, slots=True)
class Evaluation:
    """``P(A)`` and ``P(A ∩ G)`` of a total order."""

    p_actions: float
    p_success: float
    #: ``log10`` of the two, kept beyond the smallest float (``-inf`` for 0; None when not computed)
    log10_p_actions: float | None = field(default=None, repr=False, compare=False)
    log10_p_success: float | None = field(default=None, repr=False, compare=False)


class ChainState(NamedTuple):
    """The evaluator's per-fact chain state, for a hot loop to read (never to write).

    ``P(f_i = T)`` at layer ``n`` is ``q[i]`` when ``n <= last[i]`` or the fact
    is held (``hold_t[i] or hold_f[i]``), otherwise
    :func:`olisipo_pgm.compiled.drift` of ``q[i]`` over ``n - last[i]`` layers
    with the chain's ``π`` and ``λ`` (:attr:`olisipo_pgm.compiled.CompiledModel.pi`,
    ``.lam``).  The lists are the evaluator's own, updated in place by push and pop.
    """

    q: list[float]
    last: list[int]
    hold_t: list[int]
    hold_f: list[int]


class IncrementalEvaluator:
    """``P(A)`` and ``P(A ∩ G)`` of a growing prefix of happenings, with push / pop.

    Parameters
    ----------
    problem : GroundProblem
    model : ProbabilityModel
    belief : Mapping[str, float], optional
        Layer-0 belief; ``None`` is the model's belief from ``:init``
        (see :func:`resolve_belief`).
    executing : iterable of str
        The actions already executing at layer 0 (their over-all literals hold
        from layer 0 on, and their ends may be pushed without a start).
    guard : bool
        Raise :class:`Underflow` when ``P(A)`` or ``P(A ∩ G)`` would fall
        below :data:`MIN_NORMAL` as a plain float (and is not 0); PGen's first
        pass sets it, and clears :attr:`guard` once it holds such an incumbent.

    Raises
    ------
    InputError
        On an unknown fact or action, or an instantaneous executing action.

    Notes
    -----
    The chain parameters and the happenings' index forms come from
    :func:`olisipo_pgm.compiled.compile_model`; the layer-0 state (belief and the
    holds of the executing actions) is set up by
    :class:`olisipo_pgm.compiled.ReferenceEvaluator`, whose per-fact operations
    :meth:`push_compiled` writes out.
    """

    __slots__ = ("problem", "model", "cm", "_known", "_q", "_last", "_hold_t", "_hold_f", "_a", "_d", "_pi",
                 "_lam", "_p", "_s", "_scales", "_r_prod", "_r_zero", "_open", "_order", "_log", "_goal", "guard")

    def __init__(self, problem: GroundProblem, model: ProbabilityModel,
                 belief: Mapping[str, float] | None = None, executing: Iterable[str] = (),
                 guard: bool = False):
        self.problem = problem
        self.model = model
        self.cm = cm = compile_model(problem, model)
        self._known = cm.known
        # Layer 0 through the reference's helpers (the executing actions' holds start there);
        # the evaluator takes its lists over.
        ref = ReferenceEvaluator(cm, belief, executing)
        self._q, self._last, self._hold_t, self._hold_f = ref.q, ref.last, ref.hold_t, ref.hold_f
        self._p, self._r_prod, self._r_zero = ref.p, ref.r_prod, ref.r_zero
        self._s = 0     # P(A) = _p * 2 ** -_s (see the module's docstring)
        self._scales: list[int] = []   # the scale before each push that left _s > 0 (for pop)
        self.guard = bool(guard)
        if self._p < _TINY:
            self._p, self._s = _normalize(self._p, 0)
        self._open: dict[str, int] = ref.open
        self._a, self._d, self._pi, self._lam = cm.appear, cm.disappear, cm.pi, cm.lam
        self._order: list[CompiledHappening] = []
        self._log: list[tuple] = []
        self._goal = cm.goal

    # -- the public interface --------------------------------------------------------------

    def push(self, h: Happening) -> float:
        """Append happening ``h`` as a new layer and return ``P(A)`` of the prefix.

        Raises
        ------
        InputError
            If ``h`` is not a happening of the problem, is the start of an open
            action or the end of an action that is not open.
        """
        c = self._known(h)     # the compiled model's cache, read without a call frame
        return self.push_compiled(self.cm.happening(h) if c is None else c)

    def compiled(self, h: Happening) -> CompiledHappening:
        """Return the compiled form of ``h`` for :meth:`push_compiled` (a hot loop's shortcut).

        Raises
        ------
        InputError
            If ``h`` is not a happening of the problem.
        """
        return self.cm.happening(h)

    def push_compiled(self, c: CompiledHappening) -> float:
        """:meth:`push` for a happening compiled by :meth:`compiled` (no lookup of ``h``).

        Written out for speed (PGen calls it once per child it evaluates): the
        per-fact operations of :class:`olisipo_pgm.compiled.ReferenceEvaluator`
        (``advance``, ``require``, the holds' ``r_remove`` / ``r_add``) and its
        :func:`~olisipo_pgm.compiled.drift` are inlined here in the same order
        and with the same floating-point operations, so the result is bit for bit
        the reference's (``tests/test_compiled.py`` checks it with ``==``).
        """
        q, last, ht, hf = self._q, self._last, self._hold_t, self._hold_f
        lam_of, pi_of = self._lam, self._pi
        order = self._order
        n = len(order)
        i = n + 1
        kind = c.kind
        action = c.action
        opened = self._open
        if kind is _END:
            if action not in opened:
                raise InputError(f"{c.happening}: {action} is not open")
        elif kind is _START and action in opened:
            raise InputError(f"{c.happening}: {action} is already open")
        facts_log: list[tuple[int, float, int, int, int]] = []
        log = facts_log.append
        p, r_prod, r_zero = self._p, self._r_prod, self._r_zero
        self._log.append((p, r_prod, r_zero, facts_log, opened.get(action)))
        # Conditions are required in S(i-1) (rule 2 fixes them).
        for f, v in c.conditions:
            qf, lf, tf, ff = q[f], last[f], ht[f], hf[f]
            log((f, qf, lf, tf, ff))
            k = n - lf
            if k > 0:   # advance to layer n
                if not (tf or ff):
                    lam = lam_of[f]
                    if lam != 1.0:
                        pf = pi_of[f]
                        x = pf + lam ** k * (qf - pf)
                        qf = 0.0 if x < 0.0 else (1.0 if x > 1.0 else x)
                last[f] = n
            if v:       # require
                p *= qf
                q[f] = 1.0
            else:
                p *= 1.0 - qf
                q[f] = 0.0
        d_of, a_of = self._d, self._a
        if kind is _END:
            # The end's over-all literals were held over S_k .. S_(i-1): release them there.
            for f, v in c.invariants:
                tf, ff = ht[f], hf[f]
                qf, lf = q[f], last[f]
                log((f, qf, lf, tf, ff))
                k = n - lf
                if k > 0:   # advance to layer n (a held fact's decay is already in P(A))
                    if not (tf or ff):
                        lam = lam_of[f]
                        if lam != 1.0:
                            pf = pi_of[f]
                            x = pf + lam ** k * (qf - pf)
                            q[f] = 0.0 if x < 0.0 else (1.0 if x > 1.0 else x)
                    last[f] = n
                # remove the old stay factor, change the hold, add the new one
                if tf and ff:
                    r_zero -= 1
                elif tf:
                    s = 1.0 - d_of[f]
                    if s == 0.0:
                        r_zero -= 1
                    else:
                        r_prod /= s
                elif ff:
                    s = 1.0 - a_of[f]
                    if s == 0.0:
                        r_zero -= 1
                    else:
                        r_prod /= s
                if v:
                    tf -= 1
                    ht[f] = tf
                else:
                    ff -= 1
                    hf[f] = ff
                if tf and ff:
                    r_zero += 1
                elif tf:
                    s = 1.0 - d_of[f]
                    if s == 0.0:
                        r_zero += 1
                    else:
                        r_prod *= s
                elif ff:
                    s = 1.0 - a_of[f]
                    if s == 0.0:
                        r_zero += 1
                    else:
                        r_prod *= s
            del opened[action]
        else:
            p *= c.success
        # A held fact with an effect in this layer follows the effect, not its stay factor.
        held_effects = None
        for f, _ in c.effects:
            tf, ff = ht[f], hf[f]
            log((f, q[f], last[f], tf, ff))
            if tf or ff:
                if n > last[f]:
                    last[f] = n
                if tf and ff:
                    r_zero -= 1
                elif tf:
                    s = 1.0 - d_of[f]
                    if s == 0.0:
                        r_zero -= 1
                    else:
                        r_prod /= s
                else:
                    s = 1.0 - a_of[f]
                    if s == 0.0:
                        r_zero -= 1
                    else:
                        r_prod /= s
                held_effects = True
        p *= 0.0 if r_zero else r_prod   # held facts through layer i
        if held_effects is None:
            for f, pt in c.effects:
                q[f] = pt       # rule 3: the effect replaces the fact's value under H = T
                last[f] = i
        else:
            for f, pt in c.effects:
                q[f] = pt
                last[f] = i
                tf, ff = ht[f], hf[f]
                if tf and ff:
                    r_zero += 1
                    p = 0.0     # held both ways
                elif tf:
                    s = 1.0 - d_of[f]
                    if s == 0.0:
                        r_zero += 1
                    else:
                        r_prod *= s
                    p *= q[f]
                    q[f] = 1.0
                elif ff:
                    s = 1.0 - a_of[f]
                    if s == 0.0:
                        r_zero += 1
                    else:
                        r_prod *= s
                    p *= 1.0 - q[f]
                    q[f] = 0.0
        if kind is _START:
            for f, v in c.invariants:
                qf, lf, tf, ff = q[f], last[f], ht[f], hf[f]
                log((f, qf, lf, tf, ff))
                k = i - lf
                if k > 0:   # advance to layer i
                    if not (tf or ff):
                        lam = lam_of[f]
                        if lam != 1.0:
                            pf = pi_of[f]
                            x = pf + lam ** k * (qf - pf)
                            qf = 0.0 if x < 0.0 else (1.0 if x > 1.0 else x)
                    last[f] = i
                if v:       # require
                    p *= qf
                    q[f] = 1.0
                else:
                    p *= 1.0 - qf
                    q[f] = 0.0
                # the hold: remove the old stay factor, add one, add the new stay factor
                if tf and ff:
                    r_zero -= 1
                elif tf:
                    s = 1.0 - d_of[f]
                    if s == 0.0:
                        r_zero -= 1
                    else:
                        r_prod /= s
                elif ff:
                    s = 1.0 - a_of[f]
                    if s == 0.0:
                        r_zero -= 1
                    else:
                        r_prod /= s
                if v:
                    tf += 1
                    ht[f] = tf
                else:
                    ff += 1
                    hf[f] = ff
                if tf and ff:
                    r_zero += 1
                elif tf:
                    s = 1.0 - d_of[f]
                    if s == 0.0:
                        r_zero += 1
                    else:
                        r_prod *= s
                else:
                    s = 1.0 - a_of[f]
                    if s == 0.0:
                        r_zero += 1
                    else:
                        r_prod *= s
            opened[action] = i
        if p > 1.0 and not self._s:
            # Round-off only: the product of stay factors is divided back out when holds are
            # released, and may come back a hair above 1 (e.g. 1.0000000000000002).
            p = 1.0
        if p < 2.0 ** -512 or self._s:   # (the constant is folded; _TINY)
            # Long or improbable prefixes only: P(A) is below 2^-512 (see the module's docstring).
            return self._push_scaled(c, p, r_prod, r_zero)
        self._p, self._r_prod, self._r_zero = p, r_prod, r_zero
        order.append(c)
        return p

    def _push_scaled(self, c: CompiledHappening, p: float, r_prod: float, r_zero: int) -> float:
        """Finish a push whose ``P(A)`` is ``p · 2^-s`` (``s = _s``) with ``p < 2^-512`` or ``s > 0``."""
        scale = self._s
        p_before = self._log[-1][0]
        if p < MIN_NORMAL and 0.0 < p_before < _HIGH:
            # The push's own factors may have taken the mantissa below the normal floats: redo it
            # from the same value with its mantissa in [2^511, 2^512) (exact), which leaves room
            # for factors down to 2^-1533.  The second push starts that high, so it does not come here.
            self._order.append(c)
            if scale:
                self._scales.append(scale)   # what this pop takes back
            self.pop()
            self._p, self._s = _normalize(p_before, scale)
            try:
                return self.push_compiled(c)
            finally:   # a pop restores the representation the prefix had, not the renormalized one
                self._log[-1] = (p_before, *self._log[-1][1:])
                self._scales[-1] = scale     # (the second push ends scaled, so it logged its scale)
        new_scale = scale
        if p < 1.0 and (scale or p < _TINY):
            p, new_scale = _normalize(p, scale)   # exact: the exponent moves, not the bits
        if new_scale:
            self._scales.append(scale)
        self._p, self._s, self._r_prod, self._r_zero = p, new_scale, r_prod, r_zero
        self._order.append(c)
        scale = new_scale
        plain = ldexp(p, -scale)
        if plain < MIN_NORMAL and p > 0.0 and self.guard:
            raise Underflow(f"P(A) = 10^{log10_of_scaled(p, scale):.3f} after {c.happening}")
        return plain

    def pop(self) -> None:
        """Remove the last happening, restoring the state before its push exactly.

        Raises
        ------
        IndexError
            If the prefix is empty.
        """
        if not self._order:
            raise IndexError("pop from an empty prefix")
        c = self._order.pop()
        p, r_prod, r_zero, facts_log, was_open = self._log.pop()
        self._p, self._r_prod, self._r_zero = p, r_prod, r_zero
        if self._s:     # the push left P(A) scaled: it logged the scale before it
            self._s = self._scales.pop()
        q, last, ht, hf = self._q, self._last, self._hold_t, self._hold_f
        for f, qf, lf, tf, ff in reversed(facts_log):
            q[f] = qf
            last[f] = lf
            ht[f] = tf
            hf[f] = ff
        kind = c.kind
        if kind is _START:
            del self._open[c.action]
        elif kind is _END:
            self._open[c.action] = was_open

    @property
    def p_actions(self) -> float:
        """``P(A)`` of the current prefix (1.0 for the empty prefix with nothing executing), a plain float."""
        return ldexp(self._p, -self._s) if self._s else self._p

    @property
    def scaled_p_actions(self) -> tuple[float, int]:
        """``(p, s)`` with ``P(A) = p · 2^-s``, exact beyond the smallest float (module docstring)."""
        return self._p, self._s

    def log_p_actions(self) -> float:
        """``log P(A)`` (natural; ``-inf`` for 0), computed from :attr:`scaled_p_actions`."""
        p = self._p
        return log(p) - self._s * _LOG2 if p > 0.0 else -inf

    @property
    def order(self) -> tuple[Happening, ...]:
        """The current prefix."""
        return tuple(c.happening for c in self._order)

    @property
    def layer(self) -> int:
        """The index of the last layer (the length of the prefix)."""
        return len(self._order)

    @property
    def open_actions(self) -> frozenset[str]:
        """The actions open after the prefix (executing at layer 0 or started, not ended)."""
        return frozenset(self._open)

    def _q_at(self, f: int, layer: int) -> float:
        """``P(f = T | requirements so far)`` at ``layer`` (a held fact keeps its value)."""
        k = layer - self._last[f]
        if k > 0 and not (self._hold_t[f] or self._hold_f[f]):   # else no call: key() runs this per fact
            return drift(self._q[f], k, self._pi[f], self._lam[f])
        return self._q[f]

    def p_fact(self, fact: str) -> float:
        """``P(fact = T | every requirement so far)`` at the last layer."""
        return self._q_at(self.problem.fact_index[fact], len(self._order))

    def chain_state(self) -> ChainState:
        """Return the live per-fact chain state for a hot loop to read (:class:`ChainState`).

        The static half of a fact's chain (``π``, ``λ``) is in :attr:`cm`.
        """
        return ChainState(self._q, self._last, self._hold_t, self._hold_f)

    def p_success(self) -> float:
        """``P(A ∩ G)`` of the current prefix: ``P(A)`` times the goal at the last layer, a plain float.

        Raises
        ------
        Underflow
            If :attr:`guard` is set and the value is positive but below :data:`MIN_NORMAL`.
        """
        p = self._p
        if not self._s:
            n = len(self._order)
            for f, v in self._goal:
                if v is None:
                    return 0.0
                q = self._q_at(f, n)
                x = q if v else 1.0 - q
                if x == 0.0:
                    return 0.0   # a goal literal that cannot hold: a true 0
                p *= x
            if p >= MIN_NORMAL:
                return p
            # below the smallest float, or 0 from a product of positive factors: the scaled value decides
        p, scale = self.scaled_p_success()
        if self.guard and p > 0.0 and ldexp(p, -scale) < MIN_NORMAL:
            raise Underflow(f"P(A ∩ G) = 10^{log10_of_scaled(p, scale):.3f}")
        return ldexp(p, -scale) if scale else p

    def scaled_p_success(self) -> tuple[float, int]:
        """``(p, s)`` with ``P(A ∩ G) = p · 2^-s``: the goal's factors multiplied into :attr:`scaled_p_actions`.

        Where :meth:`p_success` is a normal float, ``ldexp(p, -s)`` is it bit for bit.
        """
        p, scale = self._p, self._s
        n = len(self._order)
        for f, v in self._goal:
            if v is None:
                return 0.0, 0
            q = self._q_at(f, n)
            p *= q if v else 1.0 - q
            if p < 1.0 and (scale or p < _TINY):
                p, scale = _normalize(p, scale)
        return p, scale

    def log_p_success(self) -> float:
        """``log P(A ∩ G)`` (natural; ``-inf`` for 0), computed from :meth:`scaled_p_success`."""
        p, scale = self.scaled_p_success()
        return log(p) - scale * _LOG2 if p > 0.0 else -inf

    def key(self) -> Hashable:
        """Return a hashable of the per-fact distributions at the last layer and the open actions.

        Two prefixes with the same key have the same future: any continuation
        multiplies their ``P(A)`` by the same factor.  Distributions are
        rounded to ``KEY_DIGITS`` digits.
        """
        n = len(self._order)
        return (tuple(round(self._q_at(f, n), KEY_DIGITS) for f in range(len(self._q))),
                frozenset(self._open))


class LogEvaluator(IncrementalEvaluator):
    """The incremental evaluator whose values are :class:`LogProb`: ``log P(A)``, ``log P(A ∩ G)``.

    The arithmetic is the scaled one of :class:`IncrementalEvaluator` (the same
    mantissa and scale, push for push); only the values returned are logs, so
    that PGen's branch and bound compares values that no float could hold
    (docs/MODEL.md section 9).  Never guarded.

    >>> from olisipo_pgm.data import bundled
    >>> from olisipo_pgm.pddl import load_problem
    >>> from olisipo_pgm.model import load_model
    >>> b = bundled("sf3/p1")
    >>> problem = load_problem(*b.pddl_paths())
    >>> ev = LogEvaluator(problem, load_model(b.model, problem))
    >>> x = ev.push(Happening.parse("start (go_maintain_machine m1)"))
    >>> type(x).__name__, round(float(x), 12) == round(log(0.735), 12)
    ('LogProb', True)
    """

    __slots__ = ()

    def __init__(self, problem: GroundProblem, model: ProbabilityModel,
                 belief: Mapping[str, float] | None = None, executing: Iterable[str] = ()):
        super().__init__(problem, model, belief, executing, guard=False)

    def push_compiled(self, c: CompiledHappening) -> LogProb:
        """:meth:`IncrementalEvaluator.push_compiled`, returning ``log P(A)`` as a :class:`LogProb`."""
        IncrementalEvaluator.push_compiled(self, c)
        return LogProb(self.log_p_actions())

    @property
    def p_actions(self) -> LogProb:
        """``log P(A)`` as a :class:`LogProb`."""
        return LogProb(self.log_p_actions())

    def p_success(self) -> LogProb:
        """``log P(A ∩ G)`` as a :class:`LogProb`."""
        return LogProb(self.log_p_success())


def evaluate_order(problem: GroundProblem, model: ProbabilityModel, order: Iterable[Happening],
                   belief: Mapping[str, float] | None = None,
                   executing: Iterable[str] = ()) -> Evaluation:
    """Return ``P(A)`` and ``P(A ∩ G)`` of a total order of happenings, exactly as docs/MODEL.md section 3.

    The two floats are plain (0 or subnormal below the smallest float); their
    ``log10`` is kept beyond it (:attr:`Evaluation.log10_p_actions`, ``.log10_p_success``).

    An action the order leaves open puts no requirement on its over-all literals
    (:func:`olisipo_pgm.compiled.release_open_actions`); the incremental evaluator's
    prefix value, which requires them, is the search's bound.

    >>> from olisipo_pgm.data import bundled
    >>> from olisipo_pgm.pddl import load_problem
    >>> p = load_problem(*bundled("sf3").pddl_paths())
    >>> order = [p.happening(t) for t in ("start (go_maintain_machine m1)", "end (go_maintain_machine m1)")]
    >>> evaluate_order(p, ProbabilityModel.default(p), order)
    Evaluation(p_actions=1.0, p_success=0.0)
    """
    # docs/MODEL.md section 3: an action the order leaves open puts no requirement on its over-all
    # literals (the incremental evaluator, for the search's bound, requires them all the same).
    problem, model, order, executing = release_open_actions(problem, model, list(order), executing)
    ev = IncrementalEvaluator(problem, model, belief, executing)
    for h in order:
        ev.push(h)
    return Evaluation(ev.p_actions, ev.p_success(), log10_of_scaled(*ev.scaled_p_actions),
                      log10_of_scaled(*ev.scaled_p_success()))


def required_literals(problem: GroundProblem, order: Sequence[Happening],
                      executing: Iterable[str] = ()) -> tuple[frozenset[Literal], ...]:
    """Return ``R_0 .. R_N``: the literals the pruned DBN requires from layer ``i`` on (docs/MODEL.md §5).

    ``R_i`` holds every literal required at a layer ``j >= i`` (a condition of
    ``h(j+1)``, an over-all literal of an action open at layer ``j``, the goal
    at layer ``N``) whose fact no happening ``h(i+1) .. hj`` has an effect on.

    >>> from olisipo_pgm.data import bundled
    >>> from olisipo_pgm.pddl import load_problem
    >>> p = load_problem(*bundled("sf3").pddl_paths())
    >>> order = [p.happening(t) for t in ("start (go_maintain_machine m1)", "end (go_maintain_machine m1)")]
    >>> [sorted(map(str, r)) for r in required_literals(p, order)][1]
    ['(machine_is_maintained m2)', '(machine_is_maintained m3)', '(machine_is_working m1)']
    """
    order = list(order)
    n = len(order)
    required: list[set[Literal]] = [set() for _ in range(n + 1)]
    # an action open at layer j (executing, or started and not yet ended) requires its over-all
    # literals there: its end requires them, and so does an order that leaves it open
    for j, opened in enumerate(open_sets(order, check_executing(problem, executing))):
        for a in opened:
            required[j].update(problem.invariants(a))
    for i, h in enumerate(order, 1):
        required[i - 1].update(problem.conditions(h))
    required[n].update(problem.goal)
    out: list[frozenset[Literal]] = [frozenset()] * (n + 1)
    acc = set(required[n])
    out[n] = frozenset(acc)
    for i in range(n - 1, -1, -1):
        touched = {lit.fact for lit in problem.effects(order[i])}   # h(i+1) is order[i]
        acc = {lit for lit in acc if lit.fact not in touched} | required[i]
        out[i] = frozenset(acc)
    return tuple(out)
