"""The ceiling: exact finite-horizon value iteration of the world of docs/MODEL.md section 4 (section 7).

The optimal closed-loop policy observes, after every happening, the true
facts, the executing actions and which of them carry a recorded over-all
violation, and may dispatch any happening the world allows, whether or not
its conditions hold.  Its success probability within ``max_happenings``
happenings bounds every executor of the project (docs/MODEL.md section 7).  This
module computes it exactly for problems small enough to enumerate, keeps the
policy, and offers it as the ``optimal`` dispatcher.

It shares no code with :mod:`olisipo_pgm.world` or
:mod:`olisipo_pgm.evaluator` (only :class:`~olisipo_pgm.pddl.GroundProblem`
and :class:`~olisipo_pgm.model.ProbabilityModel`), so that it checks them.

The state and the recursion
---------------------------
A state is ``(x, c)``: ``x`` the vector of true facts, ``c = (E, V)`` the
*configuration*, ``E`` the executing actions and ``V ⊆ E`` those with a
recorded over-all violation.  ``V_k(x, c)`` is the best success probability
with ``k`` happenings left:

* ``V_k = 1`` when every goal literal holds in ``x`` and ``E`` is empty
  (success is absorbing: the run stops, docs/MODEL.md section 5);
* in the give-up variant ``V_k = 0`` in a dead end (below);
* ``V_0 = 0`` otherwise, and ``V_k = max_h Q_k(h, x, c)`` over the
  happenings available in ``c``: the start of every durative action not in
  ``E``, the end of every action in ``E``, every instantaneous action.

``Q_k(h, x, c) = p_h(x) · S_h W(c⁺) (x) + (1 - p_h(x)) · F W(c⁻) (x)``, with
``p_h`` the success probability of section 4 step 1, ``c⁺``/``c⁻`` the
configuration after success / failure *before* the over-all check (section 4
step 3), ``W(c')(x') = V_{k-1}(x', E', V' ∪ {b ∈ E' : an over-all literal of
b fails in x'})`` (step 4), ``F`` the spontaneous change of every fact and
``S_h`` the effect draws of ``h`` on its effect facts with the spontaneous
change of every other fact (step 2).  Both are products of per-fact 2x2
operators: the expectation over next fact vectors is a sequence of mode
products on ``W`` reshaped to ``(2,)*n``, never an enumeration of successors.

How it is computed (the hot loop: :class:`_Tables`, :func:`_backup`, :func:`_iterate`)
------------------------------------------------------------------------------------
* Configurations are a product: each durative action that can start
  (``success > 0``, consistent at-start literals) has an axis of statuses
  idle / running / running-violated (the last only with over-all literals).
  From nothing executing every combination is reachable at the configuration
  level, so the product is exactly the reachable set.  Values are float64
  arrays ``statuses + (variant,) + (2,)*n``; a happening of action ``a``
  changes axis ``a`` only, so every successor configuration is a *slice*
  (a view), never a gather.  Fact axes are ordered by how often a happening
  cuts them (most often outermost) to keep contiguous runs long.
* ``W``: the over-all check is, per violable action ``b``, "running becomes
  violated where ``b``'s over-all cube fails": one masked copy per ``b``.
* ``F W`` (shared by every happening with the same next configuration) is
  computed once per step, as Kronecker blocks of the per-fact transition
  matrices applied by matrix products.
* ``S_h W = E_h K_e⁻¹ F W``: the effect draw ``E_f`` of a fact is rank one,
  so ``E_f K_f⁻¹`` is one row ``[1-p-d, p-a] / (1-a-d)`` applied on the
  effect's axis of ``F W``.  Where ``|1-a-d| < 0.5`` (a fact nearly
  forgetting its value every layer) the inverse is not used: ``S_h W`` is
  then computed directly from ``W``.
* Conditions are cubes: a start is evaluated on its conditions' cube only;
  off it the start fails and leaves the configuration unchanged ("waiting"),
  whose value ``F W`` of the configuration itself is entered once for all.
* A variant whose values repeat bit for bit from one step to the next has
  reached the fixpoint of the (deterministic) backup: later steps would
  repeat it exactly, so it stops being iterated (an exact shortcut, taken
  only when the repetition is bit for bit).
* ``tests/test_optimal.py`` checks both paths for ``S_h W``, and the whole
  recursion, the policy and the dead ends, against a slow reference that
  enumerates successor states one by one, on five problems.

Decisions where docs/MODEL.md section 7 is silent
--------------------------------------------
* The horizon counts every happening dispatched, failed ones included
  (docs/MODEL.md section 5); success is checked before each decision and after
  the last happening.
* Every ground action is available, the moves of AF3 from a machine to
  itself included (``(go_to_machine m1 m1)``: success and effect 1, as the
  probability file leaves them at the default): the world allows them.  AF3
  thus has 2**9 × 3**3 = 13,824 configurations × 512 fact vectors.
* ``states`` counts the pairs ``(x, c)`` consistent with the over-all check
  (every running, non-violated action's over-all literals hold in ``x``),
  the only ones a run can be in; values elsewhere are computed but never read.
* Dead ends (give-up variant): ``(x, E)`` is a dead end when, under the
  deterministic semantics (every effect takes place, nothing changes on its
  own, a start or instantaneous action succeeds exactly when its conditions
  hold, whatever its ``success``; an end needs its action executing and its
  at-end literals; over-all literals and recorded violations ignored), no
  sequence of happenings reaches a state where the goal holds and nothing
  executes, neither from ``(x, E)`` nor from ``(x, ∅)``.  It is computed
  exactly by a backward fixpoint over every ``(x, E)`` and does not depend on
  the violations.
* Ties: a happening sure to fail without changing the configuration
  (waiting) is entered first, as the first such happening in the order of
  ``problem.actions`` (sorted canonical names; each action has exactly one
  happening available in a configuration); then the others in that order,
  each replacing the best only when better by more than ``1e-12``.  The
  values reported are those of this tie-broken policy (within ``1e-12`` per
  step of the exact maximum), which the dispatcher's success rate estimates.
  A variant whose policy is not kept takes the exact maximum.
* The policy is kept for the give-up variant (the one the ``optimal``
  dispatcher follows) when it is computed, else for the other; layers that
  differ little from the previous one are stored as their changes.
* Size limit: the value arrays have ``configurations × 2**n`` entries per
  variant; above :data:`MAX_STATES` (``2**23`` = 8,388,608, 64 MiB of float64
  per variant) the problem is refused with :class:`OptimumTooLargeError`.
  Measured on AF3 (7,077,888 dense states): about 720 MB resident with both
  variants, about 535 MB with the give-up variant alone (the dispatcher's),
  of which 45 MB are the policy at horizon 200.
* The initial value is the expectation of ``V_H(x, ∅)`` under the layer-0
  belief (independent facts, ``model.belief``).

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem
>>> from olisipo_pgm.model import load_model
>>> b = bundled("sf3/p1")
>>> problem = load_problem(*b.pddl_paths())
>>> r = solve_optimum(problem, load_model(b.model, problem), horizon=50)
>>> r.configurations, r.fact_vectors
(27, 64)
>>> round(r.p_optimal, 4), round(r.p_optimal_give_up, 4)
(0.7769, 0.5547)
>>> str(r.policy.decide(problem.init, frozenset(), frozenset(), 50))
'start (go_maintain_machine m3)'
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

import numpy as np

from .dispatch import DEFAULT_MAX_HAPPENINGS, DEFAULT_MAX_REPLANS, Decision, Observation
from .errors import InputError
from .identity import IdentityCache
from .model import ProbabilityModel, world_actions
from .pddl import GroundProblem, Happening, HappeningKind, Literal

__all__ = ["MAX_STATES", "REPORTED_HORIZONS", "OptimumTooLargeError", "HorizonValue", "OptimalPolicy",
           "OptimumResult", "solve_optimum", "OptimalDispatcher", "cached_optimum", "NominalStep",
           "nominal_decisions"]

#: Largest ``configurations × 2**n`` the value iteration accepts (per variant: 16 MiB of float64).
MAX_STATES = 1 << 23
#: Horizons at which the initial value is reported (those not above the horizon, and the horizon).
REPORTED_HORIZONS = (20, 50, 100, 200)
#: Backups run at most: a longer horizon stops at the values' fixpoint, or here with lower bounds
#: of its values (they never decrease with the horizon: a longer one allows every shorter policy).
MAX_ITERATIONS = 100_000
#: A later happening replaces the best one only when it is better by more than this.
TIE_TOLERANCE = 1e-12
# The inverse of a fact's spontaneous-change matrix is used only when its determinant 1-a-d is at
# least this (the inverse then amplifies rounding errors by at most 1/_INVERSE_MIN).
_INVERSE_MIN = 0.5
# Largest number of facts per Kronecker block of the spontaneous-change operator.
_BLOCK = 6
# Give-up variant first, then the variant without stopping rule.
GIVE_UP, NO_GIVE_UP = 0, 1


class OptimumTooLargeError(InputError):
    """The problem's state space is above the documented limit of the exact ceiling."""


@dataclass(frozen=True, slots=True)
class HorizonValue:
    """The ceiling from the initial belief with a given number of happenings.

    Attributes
    ----------
    p_optimal, p_optimal_give_up : float or None
        None for a variant that was not computed.
    """

    p_optimal: float | None
    p_optimal_give_up: float | None


# ------------------------------------------------------------------------------------------------
# Tables: statuses, happenings, masks (built once per problem and model)
# ------------------------------------------------------------------------------------------------

IDLE, RUNNING, VIOLATED = 0, 1, 2


def _consistent(lits: Iterable[Literal]) -> bool:
    """Whether a conjunction of literals can hold (no fact required both true and false)."""
    pos = {lit.fact for lit in lits if lit.positive}
    return not any(lit.fact in pos for lit in lits if not lit.positive)


@dataclass(frozen=True, slots=True)
class _Happening:
    """One happening compiled: its success probability, conditions and effects."""

    happening: Happening
    action: int                              # index into the action list
    p: float                                 # success probability when the conditions hold
    cube: tuple[tuple[int, int], ...] | None  # conditions as (fact index, value); None: inconsistent
    effects: tuple[tuple[int, float], ...]   # (fact index, P(f = T) after success)
    add_mask: int                            # deterministic semantics, on fact-vector indices
    del_mask: int


def _cube(lits: Iterable[Literal], fi: Mapping[str, int]) -> tuple[tuple[int, int], ...] | None:
    lits = tuple(lits)
    if not _consistent(lits):
        return None
    return tuple(sorted({(fi[lit.fact], int(lit.positive)) for lit in lits}))


class _Tables:
    """Everything the value iteration needs (built once per problem and model).

    The configuration space is the product, over the durative actions that can
    start (``success > 0`` and consistent at-start literals), of their status:
    idle, running, and (for an action with over-all literals) running with a
    recorded violation.  From nothing executing every combination is
    reachable at the configuration level, so the product is the reachable set.
    Value arrays have shape ``statuses + (variants,) + (2,)*n``: a happening of
    action ``a`` changes only axis ``a`` and the fact axes, so every
    successor configuration is a slice, never a gather.

    Attributes
    ----------
    n : int
        Number of facts; fact ``order[k]`` is axis ``k`` of ``(2,)*n`` and bit
        ``n-1-k`` of a fact-vector index.
    order : list of str
        The facts in axis order (most often cut by a happening first).
    axes : list of int
        The action index of each status axis.
    shape_s : tuple of int
        The number of statuses of each axis (2 or 3).
    """

    def __init__(self, problem: GroundProblem, model: ProbabilityModel, limit: int = MAX_STATES):
        self.problem = problem
        self.model = model
        facts = problem.facts
        n = self.n = len(facts)
        # Fact axes: the facts most often cut by a happening's cube or effects go outermost, so
        # that the views the sweep works on keep long contiguous runs.
        use = {f: 0 for f in facts}
        actions = world_actions(problem, model)
        for a in actions:
            for lits in (a.start_conditions, a.end_conditions, a.start_effects, a.end_effects):
                for lit in lits:
                    use[lit.fact] += 1
        self.order = sorted(facts, key=lambda f: (-use[f], problem.fact_index[f]))
        fi = self.fact_axis = {f: k for k, f in enumerate(self.order)}
        if n > 40 or (1 << n) > limit:
            raise OptimumTooLargeError(
                f"problem {problem.name}: {n} facts give 2**{n} fact vectors, above the exact ceiling's"
                f" limit of {limit:,} states (configurations × fact vectors)")
        X = self.X = 1 << n
        self.actions = acts = actions
        self.action_index = {a.name: i for i, a in enumerate(acts)}
        self.appear = np.array([model.appear(f) for f in self.order], dtype=float)
        self.disappear = np.array([model.disappear(f) for f in self.order], dtype=float)
        self.belief = np.array([model.belief(f) for f in self.order], dtype=float)

        def compile_h(h: Happening, i: int) -> _Happening:
            a = acts[i]
            p = 1.0 if h.kind is HappeningKind.END else model.success(a.name)
            lits = problem.effects(h)
            adds = {lit.fact for lit in lits if lit.positive}
            effs: dict[int, float] = {}
            add = dele = 0
            for lit in lits:
                if not lit.positive and lit.fact in adds:
                    continue                      # the add wins (docs/MODEL.md section 3)
                j = fi[lit.fact]
                e = model.effect(a.name, lit.fact)
                effs[j] = e if lit.positive else 1.0 - e
                if lit.positive:
                    add |= 1 << (n - 1 - j)
                else:
                    dele |= 1 << (n - 1 - j)
            return _Happening(h, i, p, _cube(problem.conditions(h), fi), tuple(sorted(effs.items())), add, dele)

        self.start_h = [compile_h(a.start, i) for i, a in enumerate(acts)]
        self.end_h = [compile_h(a.end, i) if a.durative else None for i, a in enumerate(acts)]
        self.axes: list[int] = []
        shape: list[int] = []
        self.axis_of: dict[int, int] = {}
        for i, a in enumerate(acts):
            if a.durative and model.success(a.name) > 0 and self.start_h[i].cube is not None:
                self.axis_of[i] = len(self.axes)
                self.axes.append(i)
                shape.append(3 if a.overall_conditions else 2)
        self.m = len(self.axes)
        self.shape_s = tuple(shape)
        self.C = math.prod(shape)
        if len(acts) > 254:      # the policy stores an action index per state in one byte
            raise OptimumTooLargeError(
                f"problem {problem.name}: {len(acts)} ground actions, above the exact ceiling's limit of 254")
        if self.C * X > limit:
            raise OptimumTooLargeError(
                f"problem {problem.name}: {self.C:,} configurations × {X:,} fact vectors ="
                f" {self.C * X:,} states, above the exact ceiling's limit of {limit:,}")
        # The over-all literals of each violable axis, as a cube (None: they can never hold).
        self.inv = {j: _cube(acts[i].overall_conditions, fi) for j, i in enumerate(self.axes)
                    if shape[j] == 3}
        xs = np.arange(X, dtype=np.int64)
        self.bits = ((xs[:, None] >> (n - 1 - np.arange(n))[None, :]) & 1).astype(bool)   # (X, n)
        self.goal = self.holds(_cube(problem.goal, fi))
        self.p0 = np.prod(np.where(self.bits, self.belief[None, :], 1.0 - self.belief[None, :]), axis=1)
        self.K = [np.array([[1 - a_, a_], [d_, 1 - d_]]) for a_, d_ in zip(self.appear, self.disappear)]
        # Kronecker blocks of the spontaneous change: the last _BLOCK facts as one matrix product on
        # contiguous rows, the others in blocks of 3 (a batched product over inner runs of 64 or more;
        # measured the fastest split on AF3).
        self.blocks: list[tuple[int, int, np.ndarray]] = []   # (first fact, number of facts, matrix)
        tail = max(0, n - _BLOCK)
        bounds = [(s_, min(3, tail - s_)) for s_ in range(0, tail, 3)] + ([(tail, n - tail)] if n else [])
        for start, size in bounds:
            if all(self.appear[j] == 0 and self.disappear[j] == 0 for j in range(start, start + size)):
                continue
            M = np.ones((1, 1))
            for j in range(start, start + size):
                M = np.kron(M, self.K[j])
            self.blocks.append((start, size, M))
        self.parts: dict[int | None, list[tuple[dict, tuple]]] = {}
        self._waiting()
        self._dead_ends()

    # -- masks ------------------------------------------------------------------------------------

    def holds(self, cube: tuple[tuple[int, int], ...] | None) -> np.ndarray:
        """Boolean mask over fact-vector indices: the literals of ``cube`` hold."""
        if cube is None:
            return np.zeros(self.X, dtype=bool)
        ok = np.ones(self.X, dtype=bool)
        for f, v in cube:
            ok &= self.bits[:, f] == bool(v)
        return ok

    def fact_nd(self, mask: np.ndarray) -> np.ndarray:
        return mask.reshape((2,) * self.n)

    def _status_axis(self, j: int, values: np.ndarray) -> np.ndarray:
        """Reshape per-status values of axis ``j`` to broadcast over the status axes."""
        shape = [1] * self.m
        shape[j] = self.shape_s[j]
        return values.reshape(shape)

    def _waiting(self) -> None:
        """Where some happening is sure to fail without changing the configuration, and the first such.

        A start of an idle action (or an instantaneous action) whose conditions do not
        hold, or that can never succeed, fails and leaves the configuration as it was:
        its value is the "wait" value ``F W`` of the configuration itself.
        """
        X, m = self.X, self.m
        first = np.full(self.shape_s + (X,), 255, dtype=np.uint8)
        for i, a in enumerate(self.actions):
            h = self.start_h[i]
            fails = ~self.holds(h.cube) if h.p > 0 else np.ones(X, dtype=bool)
            if i in self.axis_of:
                j = self.axis_of[i]
                idle = self._status_axis(j, np.arange(self.shape_s[j]) == IDLE)
                where = idle[..., None] & fails.reshape((1,) * m + (X,))
            else:
                where = np.broadcast_to(fails.reshape((1,) * m + (X,)), first.shape)
            np.copyto(first, np.uint8(i), where=where & (first == 255))
        self.wait_first = first                      # 255 where no happening is sure to fail
        self.waitable = first != 255
        self.not_waitable_index = np.divmod(np.flatnonzero(~self.waitable.reshape(-1)), X)

    def consistent_count(self) -> int:
        """States consistent with the over-all check (running, non-violated actions' over-all literals hold)."""
        counts = np.ones(self.X, dtype=np.int64)
        for j, size in enumerate(self.shape_s):
            if size == 3:
                counts *= 2 + self.holds(self.inv[j]).astype(np.int64)
            else:
                counts *= size
        return int(counts.sum())

    # -- deterministic semantics ------------------------------------------------------------------

    def _dead_ends(self) -> None:
        """Backward fixpoint on the deterministic graph over ``(E, x)`` (module docstring).

        The executing sets range over every durative action with consistent at-start
        literals (deterministically a start succeeds whenever its conditions hold).
        """
        acts, X, n = self.actions, self.X, self.n
        det = [i for i, a in enumerate(acts) if a.durative and self.start_h[i].cube is not None]
        md = len(det)
        if (1 << md) * X > 4 * MAX_STATES:
            raise OptimumTooLargeError(
                f"problem {self.problem.name}: 2**{md} executing sets × {X:,} fact vectors for the"
                f" dead-end check, above the exact ceiling's limit")
        xs = np.arange(X, dtype=np.int64)
        R = np.zeros((2,) * md + (X,), dtype=bool)
        R[(0,) * md] = self.goal
        moves = []      # (index of the source slice, index of the target slice, condition, successor)
        for i, a in enumerate(acts):
            hs = []
            if not a.durative:
                hs.append((self.start_h[i], (Ellipsis,), (Ellipsis,)))
            elif i in det:
                k = det.index(i)
                src = (slice(None),) * k + (0,)
                dst = (slice(None),) * k + (1,)
                hs.append((self.start_h[i], src, dst))
                hs.append((self.end_h[i], dst, src))
            for h, src, dst in hs:
                cond = self.holds(h.cube)
                if cond.any():
                    moves.append((src, dst, cond, (xs & ~h.del_mask) | h.add_mask))
        changed = True
        while changed:
            changed = False
            for src, dst, cond, succ in moves:
                old = R[src]
                new = old | (R[dst][..., succ] & cond)
                if not np.array_equal(new, old):
                    R[src] = new
                    changed = True
        dead = ~(R | R[(0,) * md])
        # Map the status axes onto the executing bits: idle -> 0, running / violated -> 1.
        index = []
        for k, i in enumerate(det):
            if i in self.axis_of:
                j = self.axis_of[i]
                index.append(self._status_axis(j, np.minimum(np.arange(self.shape_s[j]), 1)))
            else:
                index.append(np.zeros([1] * self.m, dtype=np.int64))
        self.det_actions = det
        self.dead_det = dead
        full = dead[tuple(index)] if md else dead
        self.dead = np.broadcast_to(full, self.shape_s + (X,)).reshape(self.shape_s + (2,) * n)

    # -- conversions ------------------------------------------------------------------------------

    def index_of_state(self, state: Iterable[str]) -> int:
        fi, n = self.fact_axis, self.n
        out = 0
        for f in state:
            try:
                out |= 1 << (n - 1 - fi[f])
            except KeyError:
                raise ValueError(f"unknown fact {f} of problem {self.problem.name}") from None
        return out

    def actions_of(self, names: Iterable[str]) -> set[int]:
        out = set()
        for a in names:
            try:
                out.add(self.action_index[a])
            except KeyError:
                raise ValueError(f"unknown action {a} of problem {self.problem.name}") from None
        return out

    def statuses(self, executing: Iterable[str], violated: Iterable[str]) -> tuple[int, ...]:
        """The status index of a configuration; ``ValueError`` if it cannot be reached."""
        ex, vi = self.actions_of(executing), self.actions_of(violated)
        out = []
        for j, i in enumerate(self.axes):
            if i in ex:
                out.append(VIOLATED if (i in vi and self.shape_s[j] == 3) else RUNNING)
            else:
                out.append(IDLE)
        if ex - set(self.axes):
            raise ValueError(f"executing {sorted(self.actions[i].name for i in ex - set(self.axes))}: cannot"
                             f" be started in problem {self.problem.name}")
        return tuple(out)


# ------------------------------------------------------------------------------------------------
# The hot loop
# ------------------------------------------------------------------------------------------------


class _Scratch:
    """Named work buffers reused across the sweep (fresh large arrays cost page faults every step)."""

    def __init__(self) -> None:
        self._buf: dict[str, np.ndarray] = {}

    def get(self, name: str, shape: tuple[int, ...], dtype=np.float64) -> np.ndarray:
        size = int(np.prod(shape, dtype=np.int64))
        buf = self._buf.get(name)
        if buf is None or buf.size < size or buf.dtype != dtype:
            buf = self._buf[name] = np.empty(max(size, 1), dtype=dtype)
        return buf[:size].reshape(shape)


def _spontaneous(t: _Tables, W: np.ndarray, scratch: _Scratch) -> np.ndarray:
    """Apply the spontaneous change of every fact to ``W`` (shape ``(rows, 2**n)``); returns a scratch array."""
    n = t.n
    out = W
    for k, (start, size, M) in enumerate(t.blocks):
        B = 1 << size
        Rr = 1 << (n - start - size)
        dst = scratch.get("spont%d" % (k % 2), W.shape)
        if Rr == 1:
            np.matmul(out.reshape(-1, B), M.T, out=dst.reshape(-1, B))
        else:
            np.matmul(M, out.reshape(-1, B, Rr), out=dst.reshape(-1, B, Rr))
        out = dst
    if out is W:
        out = scratch.get("spont0", W.shape)
        np.copyto(out, W)
    return out


class _Sweep:
    """One backup ``V_{k-1} -> V_k`` over every state, as views of the value arrays.

    Indices are tuples over ``statuses + (variant,) + facts``; cubes are written
    as slices of length one so that every view keeps every axis and
    broadcasting lines the views up.
    """

    def __init__(self, t: _Tables, nv: int, keep: int | None, scratch: _Scratch):
        self.t, self.nv, self.keep, self.scratch = t, nv, keep, scratch
        self.m, self.n = t.m, t.n

    def at(self, status: Mapping[int, int], cube: Iterable[tuple[int, int]] = ()) -> tuple:
        idx: list[Any] = [slice(None)] * (self.m + 1 + self.n)
        for j, s in status.items():
            idx[j] = s if isinstance(s, slice) else slice(s, s + 1)
        for f, v in cube:
            idx[self.m + 1 + f] = slice(v, v + 1)
        return tuple(idx)

    def policy_at(self, index: tuple) -> tuple:
        return index[:self.m] + index[self.m + 1:]

    def accumulate(self, B: np.ndarray, arg: np.ndarray | None, index: tuple, q: np.ndarray, i: int) -> None:
        """``B[index] = max(B[index], q)``; the kept variant moves only on a gain above the tolerance."""
        m = self.m
        Bv = B[index]
        for k in range(self.nv):
            sel = (slice(None),) * m + (slice(k, k + 1),)
            b = Bv[sel]
            qq = np.broadcast_to(q[sel], b.shape)
            if k == self.keep and arg is not None:
                tmp = self.scratch.get("acc", b.shape)
                better = self.scratch.get("better", b.shape, bool)
                np.add(b, TIE_TOLERANCE, out=tmp)
                np.greater(qq, tmp, out=better)
                np.copyto(b, qq, where=better)
                av = arg[self.policy_at(index)]
                np.copyto(av, np.uint8(i), where=better.reshape(av.shape))
            else:
                np.maximum(b, qq, out=b)


def _reduce_axis(G: np.ndarray, ax: int, c0: float, c1: float, out: np.ndarray, tmp: np.ndarray) -> np.ndarray:
    """``c0 G[x_f=0] + c1 G[x_f=1]`` along axis ``ax`` (kept with length one), into ``out``."""
    lo = [slice(None)] * G.ndim
    hi = [slice(None)] * G.ndim
    lo[ax], hi[ax] = slice(0, 1), slice(1, 2)
    np.multiply(G[tuple(lo)], c0, out=out)
    np.multiply(G[tuple(hi)], c1, out=tmp)
    out += tmp
    return out


def _effects(t: _Tables, h: _Happening, G: np.ndarray, m: int, scratch: _Scratch, scale: float = 1.0) -> np.ndarray:
    """``scale`` times the effect draws of ``h`` applied to ``G`` (a view of ``F W``; module docstring).

    Each effect fact ``f`` is the row ``[1-p-d, p-a] / (1-a-d)`` (the draw after undoing the
    spontaneous change of ``f`` in ``F W``).  Returns a scratch array with a length-one axis on
    every effect fact (the result no longer depends on it).
    """
    out = G
    for k, (f, p) in enumerate(h.effects):
        a, d = t.appear[f], t.disappear[f]
        det = 1.0 - a - d
        ax = m + 1 + f
        shape = out.shape[:ax] + (1,) + out.shape[ax + 1:]
        dst = scratch.get("eff%d" % (k % 2), shape)
        c = scale if k == 0 else 1.0
        out = _reduce_axis(out, ax, c * (1.0 - p - d) / det, c * (p - a) / det, dst, scratch.get("efftmp", shape))
    if out is G and scale != 1.0:
        dst = scratch.get("eff0", G.shape)
        np.multiply(G, scale, out=dst)
        out = dst
    return out


def _effects_direct(t: _Tables, h: _Happening, W: np.ndarray, m: int) -> np.ndarray:
    """``S_h W`` without the inverse: spontaneous change on every other fact, then the effect draws."""
    eff = dict(h.effects)
    out = np.array(W, copy=True)
    for f in range(t.n):
        ax = m + 1 + f
        lo = [slice(None)] * out.ndim
        hi = [slice(None)] * out.ndim
        lo[ax], hi[ax] = slice(0, 1), slice(1, 2)
        a0, a1 = out[tuple(lo)], out[tuple(hi)]
        if f in eff:
            out = (1.0 - eff[f]) * a0 + eff[f] * a1
        elif t.appear[f] or t.disappear[f]:
            K = t.K[f]
            out = np.concatenate([K[0, 0] * a0 + K[0, 1] * a1, K[1, 0] * a0 + K[1, 1] * a1], axis=ax)
    return out


def _success_value(t: _Tables, sw: _Sweep, h: _Happening, FW: np.ndarray, W: np.ndarray, status: dict,
                   cube: tuple, p: float = 1.0, fail: np.ndarray | None = None) -> np.ndarray:
    """``p S_h W + (1 - p) fail`` on the successor slice ``status``, on the non-effect facts of ``cube``."""
    eff = {f for f, _ in h.effects}
    free_cube = tuple((f, v) for f, v in cube if f not in eff)
    if all(abs(1 - t.appear[f] - t.disappear[f]) >= _INVERSE_MIN for f in eff):
        out = _effects(t, h, FW[sw.at(status, free_cube)], sw.m, sw.scratch, p)
    else:
        full = _effects_direct(t, h, W[sw.at(status)], sw.m)
        idx = list(sw.at({}, free_cube))
        for f in eff:
            idx[sw.m + 1 + f] = slice(None)
        out = p * full[tuple(idx)]
    if p < 1.0:
        tmp = sw.scratch.get("mix", fail.shape)
        np.multiply(fail, 1.0 - p, out=tmp)
        out = out + tmp if out.shape != tmp.shape else np.add(out, tmp, out=tmp)
    return out


def _merge(*cubes: Iterable[tuple[int, int]] | None) -> tuple[tuple[int, int], ...] | None:
    """The conjunction of cubes (None if it is contradictory)."""
    out: dict[int, int] = {}
    for cube in cubes:
        if cube is None:
            return None
        for f, v in cube:
            if out.setdefault(f, v) != v:
                return None
    return tuple(sorted(out.items()))


def _consistent_parts(t: _Tables, exclude: int | None) -> list[tuple[dict, tuple]]:
    """Split the status axes of violable actions other than ``exclude`` into the parts a run can be in.

    For each such action: idle or violated (every fact vector), or running on its
    over-all cube.  States outside these parts are never read (module docstring).
    """
    parts: list[tuple[dict, tuple]] = [({}, ())]
    for b, cube in t.inv.items():
        if b == exclude:
            continue
        nxt = []
        for st, cu in parts:
            nxt.append(({**st, b: slice(0, 3, 2)}, cu))
            merged = _merge(cu, cube)
            if merged is not None:
                nxt.append(({**st, b: slice(1, 2)}, merged))
        parts = nxt
    return parts


def _overall_check(t: _Tables, sw: _Sweep, V: np.ndarray) -> None:
    """Turn ``V_{k-1}`` into ``W`` in place (step 4 of the world).

    A running action whose over-all literals fail in the next facts becomes
    violated: on its running slice, where its over-all cube fails, take the
    value of its violated slice.  The updates of different actions commute.
    """
    for j, cube in t.inv.items():
        # Where the cube fails: the disjoint cubes "the first i literals hold, literal i fails".
        pieces = [()] if cube is None else [cube[:i] + ((cube[i][0], 1 - cube[i][1]),) for i in range(len(cube))]
        for off in pieces:
            np.copyto(V[sw.at({j: RUNNING}, off)], V[sw.at({j: VIOLATED}, off)])


def _backup(t: _Tables, sw: _Sweep, V: np.ndarray, B: np.ndarray, arg: np.ndarray | None) -> None:
    """Write ``V_k`` into ``B`` (and the kept variant's best happening into ``arg``) from ``W`` in ``V``."""
    X = t.X
    W = V                       # already through the over-all check (_overall_check)
    FW = _spontaneous(t, W.reshape(-1, X), sw.scratch).reshape(W.shape)
    # Waiting (a happening sure to fail): the configuration's own F W; elsewhere below every value.
    np.copyto(B, FW)
    if t.not_waitable_index[0].size:
        c, x = t.not_waitable_index
        B.reshape(t.C, -1, t.X)[c, :, x] = -1.0
    if arg is not None:
        arg[...] = t.wait_first.reshape(arg.shape)
    for i, a in enumerate(t.actions):
        j = t.axis_of.get(i)
        if a.durative and j is None:
            continue                                  # it can never start: waiting only
        parts = t.parts.get(j)
        if parts is None:
            parts = t.parts[j] = _consistent_parts(t, j)
        h = t.start_h[i]
        if h.p > 0 and h.cube is not None:
            # On the conditions' cube: success with h.p; off it the start fails (waiting).
            for st, cu in parts:
                cube = _merge(h.cube, cu)
                if cube is None:
                    continue
                src = st if j is None else {**st, j: IDLE}
                dst = st if j is None else {**st, j: RUNNING}
                q = _success_value(t, sw, h, FW, W, dst, cube, h.p, FW[sw.at(src, cube)])
                sw.accumulate(B, arg, sw.at(src, cube), q, i)
        if j is None:
            continue
        h = t.end_h[i]
        own = t.inv.get(j, ())            # running, not violated: its over-all cube holds
        for st, cu in parts:
            src, dst = {**st, j: RUNNING}, {**st, j: IDLE}
            # The end of a violated action fails: every fact changes spontaneously, the action leaves.
            if t.shape_s[j] == 3:
                sw.accumulate(B, arg, sw.at({**st, j: VIOLATED}, cu), FW[sw.at(dst, cu)], i)
            if own is None:
                continue
            if h.cube is not None:
                cube = _merge(h.cube, cu, own)
                if cube is not None:
                    q = _success_value(t, sw, h, FW, W, dst, cube)
                    sw.accumulate(B, arg, sw.at(src, cube), q, i)
            # Off the at-end cube the end fails.
            cond = h.cube or ()
            offs = [cond[:k] + ((cond[k][0], 1 - cond[k][1]),) for k in range(len(cond))] \
                if h.cube is not None else [()]
            for off in offs:
                cube = _merge(off, cu, own)
                if cube is not None:
                    sw.accumulate(B, arg, sw.at(src, cube), FW[sw.at(dst, cube)], i)


def _iterate(t: _Tables, horizon: int, variants: Sequence[int], keep_policy: int | None,
             report: Sequence[int], progress: Callable[[int, Callable[[], list[float]]], None] | None = None,
             ) -> tuple[dict[int, list[float]], "_PolicyLayers | None", int | None]:
    """Run the value iteration; return the initial values at ``report``, the kept policy and the fixpoint.

    A variant whose values come out bitwise equal to the previous step's has
    reached the fixpoint of the (deterministic) backup: every later step would
    repeat it exactly, so it leaves the arrays and its values and policy are
    carried forward unchanged.  Once every variant has, the iteration stops:
    the values of every longer horizon are those (so a horizon of 10**30 costs
    what the fixpoint costs), and the policy's last layer stands for every
    later one.  The third value is the horizon from which nothing changes
    (None if the iteration reached ``horizon`` first).

    ``progress``, if given, is called after every step ``k`` with ``k`` and a
    function returning the initial values at horizon ``k`` (computed only if
    called: a progress display reads them now and then); it changes nothing.
    """
    m, n = t.m, t.n
    zero = (0,) * m
    goal = t.fact_nd(t.goal)
    active = list(range(len(variants)))             # positions in ``variants`` still iterated
    frozen: dict[int, float] = {}
    keep = keep_policy
    scratch = _Scratch()

    def fresh(nv: int) -> np.ndarray:
        return np.zeros(t.shape_s + (nv,) + (2,) * n)

    V = fresh(len(active))
    V[zero][:, goal] = 1.0
    sw = _Sweep(t, len(active), keep, scratch)

    def initial(Vk: np.ndarray) -> list[float]:
        out = []
        for pos in range(len(variants)):
            if pos in frozen:
                out.append(frozen[pos])
            else:
                out.append(float(t.p0 @ Vk[zero][active.index(pos)].reshape(-1)))
        return out

    values: dict[int, list[float]] = {}
    if 0 in report:
        values[0] = initial(V)
    layers = _PolicyLayers(t.shape_s + (2,) * n) if keep_policy is not None else None
    B = np.empty_like(V)
    arg = np.empty(t.shape_s + (2,) * n, dtype=np.uint8) if keep_policy is not None else None
    _overall_check(t, sw, V)                        # V holds W_0 from here on
    fixpoint = None
    for k in range(1, horizon + 1):
        if not active:   # every variant at its fixpoint: every later horizon has these values
            fixpoint = k - 1
            for h in report:
                if h >= k:
                    values[h] = initial(V)
            break
        _backup(t, sw, V, B, arg if keep is not None else None)
        # B = V_k; V = W_{k-1}
        B[zero][:, goal] = 1.0
        for kpos, pos in enumerate(active):
            if variants[pos] == GIVE_UP:
                B[(slice(None),) * m + (kpos,)][t.dead] = 0.0
        if layers is not None:
            if keep is not None:
                layers.append(arg)
            else:
                layers.append_same()
        if k in report:
            values[k] = initial(B)
        _overall_check(t, sw, B)                    # B = W_k
        if progress is not None:
            progress(k, lambda B=B: initial(B))
        # W_k == W_{k-1} bit for bit: V_{k+1} = V_k for ever after (the backup is deterministic).
        done = [kpos for kpos in range(len(active)) if np.array_equal(
            V[(slice(None),) * m + (kpos,)], B[(slice(None),) * m + (kpos,)])]
        V, B = B, V
        if done:
            for kpos in done:
                frozen[active[kpos]] = float(t.p0 @ V[zero][kpos].reshape(-1))   # W = V on nothing executing
            still = [kpos for kpos in range(len(active)) if kpos not in done]
            if keep is not None:
                keep = None if keep in done else still.index(keep)
            active = [active[kpos] for kpos in still]
            V = np.ascontiguousarray(V[(slice(None),) * m + (still,)]) if still else V
            B = np.empty_like(V)
            sw = _Sweep(t, len(active), keep, scratch)
    return values, layers, fixpoint


class _PolicyLayers:
    """The best happening per state for ``1 … horizon`` steps left, stored compactly.

    A layer is kept whole when it differs from the previous one in more than an
    eighth of its entries, else as the sorted flat indices and new values of
    its changes; a look-up walks back to the nearest whole layer.
    """

    def __init__(self, shape: tuple[int, ...]):
        self.shape = shape
        self.full: dict[int, np.ndarray] = {}
        self.diffs: dict[int, tuple[np.ndarray, np.ndarray]] = {}
        self._last: np.ndarray | None = None
        self.count = 0

    def append(self, arg: np.ndarray) -> None:
        flat = arg.reshape(-1)
        k = self.count
        if self._last is None:
            self.full[k] = flat.copy()
        else:
            changed = np.flatnonzero(flat != self._last)
            if changed.size > flat.size // 8:
                self.full[k] = flat.copy()
            elif changed.size:
                self.diffs[k] = (changed.astype(np.int64 if flat.size > 2**31 - 1 else np.int32),
                                 flat[changed].copy())
        self._last = flat.copy()
        self.count += 1

    def append_same(self) -> None:
        """Record a layer equal to the previous one."""
        self.count += 1

    def finish(self) -> None:
        self._last = None

    def lookup(self, k: int, flat_index: int) -> int:
        """The entry ``flat_index`` of layer ``k`` (0-based: ``k + 1`` steps left).

        Layers past the last one recorded (the iteration stopped at its fixpoint) are the last one.
        """
        for j in range(min(k, self.count - 1), -1, -1):
            if j in self.full:
                return int(self.full[j][flat_index])
            d = self.diffs.get(j)
            if d is not None:
                pos = int(np.searchsorted(d[0], flat_index))
                if pos < d[0].size and int(d[0][pos]) == flat_index:
                    return int(d[1][pos])
        raise AssertionError("no whole policy layer below a diff")   # layer 0 is always whole

    @property
    def nbytes(self) -> int:
        return (sum(a.nbytes for a in self.full.values())
                + sum(a.nbytes + b.nbytes for a, b in self.diffs.values()))


# ------------------------------------------------------------------------------------------------
# Results and the policy
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True, eq=False)
class OptimalPolicy:
    """The optimal policy of one variant, by steps left.

    Attributes
    ----------
    give_up : bool
        True for the give-up variant (it stops in dead ends).
    horizon : int
        The largest number of steps left it knows.
    """

    tables: _Tables = field(repr=False)
    give_up: bool
    horizon: int
    layers: _PolicyLayers = field(repr=False)

    def is_success(self, state: Iterable[str], executing: Iterable[str]) -> bool:
        """Return whether every goal literal holds and nothing is executing."""
        t = self.tables
        return not frozenset(executing) and bool(t.goal[t.index_of_state(state)])

    def is_dead_end(self, state: Iterable[str], executing: Iterable[str]) -> bool:
        """Return whether ``(state, executing)`` is a dead end (module docstring).

        Raises
        ------
        ValueError
            For an unknown fact or action, or an action that can never execute.
        """
        t = self.tables
        ex = t.actions_of(executing)
        det = t.det_actions
        if ex - set(det):
            raise ValueError(f"executing {sorted(t.actions[i].name for i in ex - set(det))}: cannot be"
                             f" started in problem {t.problem.name}")
        index = tuple(int(i in ex) for i in det)
        return bool(t.dead_det[index + (t.index_of_state(state),)])

    def decide(self, state: Iterable[str], executing: Iterable[str], violated: Iterable[str],
               steps_left: int) -> Happening | None:
        """Return the best happening, or None in success, in a dead end (give-up) or with no step left.

        Parameters
        ----------
        state : iterable of str
            The true facts.
        executing, violated : iterable of str
            The executing actions, and those of them with a recorded over-all violation.
        steps_left : int
            Happenings that may still be dispatched (at most ``horizon``).

        Raises
        ------
        ValueError
            For unknown facts or actions, an action that can never execute, or
            ``steps_left`` above the horizon.
        """
        t = self.tables
        executing = frozenset(executing)
        if self.is_success(state, executing) or steps_left <= 0:
            return None
        if steps_left > self.horizon:
            raise ValueError(f"steps_left {steps_left} is above the policy's horizon {self.horizon}")
        if self.give_up and self.is_dead_end(state, executing):
            return None
        status = t.statuses(executing, violated)
        cfg = int(np.ravel_multi_index(status, t.shape_s)) if t.m else 0
        i = self.layers.lookup(steps_left - 1, cfg * t.X + t.index_of_state(state))
        a = t.actions[i]
        if not a.durative:
            return a.start
        return a.end if i in t.actions_of(executing) else a.start

    @property
    def nbytes(self) -> int:
        """Memory held by the policy layers."""
        return self.layers.nbytes


@dataclass(frozen=True, slots=True)
class OptimumResult:
    """The ceiling of one problem and model.

    Attributes
    ----------
    problem : str
        The problem's name.
    horizon : int
        ``max_happenings``.
    p_optimal, p_optimal_give_up : float or None
        The optimal success probability without stopping rule, and with the
        run failing in dead ends (None for a variant not computed).
    by_horizon : Mapping[int, HorizonValue]
        Both values with fewer happenings (``REPORTED_HORIZONS`` up to ``horizon``, and ``horizon``).
    states : int
        States ``(x, configuration)`` consistent with the over-all check.
    configurations : int
        ``(executing, violated)`` configurations.
    fact_vectors : int
        ``2**n``.
    seconds : float
        Wall-clock time of the solution, tables included.
    policy : OptimalPolicy or None
        The kept policy (give-up variant when computed).
    fixpoint : int or None
        The horizon from which the values no longer change, bit for bit, when the iteration
        reached it before ``horizon`` (it stopped there: every longer horizon has these values).
    iterations : int or None
        Backups run.  Below ``horizon`` without a ``fixpoint``, the iteration stopped at
        :data:`MAX_ITERATIONS` and the values are lower bounds of the horizon's.
    """

    problem: str
    horizon: int
    p_optimal: float | None
    p_optimal_give_up: float | None
    by_horizon: Mapping[int, HorizonValue]
    states: int
    configurations: int
    fact_vectors: int
    seconds: float
    policy: OptimalPolicy | None = field(default=None, repr=False, compare=False)
    fixpoint: int | None = None
    iterations: int | None = None

    def to_json(self) -> dict[str, Any]:
        """The machine-readable form (the keys of ``olisipo optimum --json``)."""
        return {"problem": self.problem, "horizon": self.horizon, "p_optimal": self.p_optimal,
                "p_optimal_give_up": self.p_optimal_give_up,
                "by_horizon": {str(k): {"p_optimal": v.p_optimal, "p_optimal_give_up": v.p_optimal_give_up}
                               for k, v in self.by_horizon.items()},
                "states": self.states, "configurations": self.configurations,
                "fact_vectors": self.fact_vectors, "seconds": self.seconds}


def solve_optimum(problem: GroundProblem, model: ProbabilityModel, horizon: int = DEFAULT_MAX_HAPPENINGS,
                  give_up: bool | str = "both", keep_policy: bool = True,
                  limit: int = MAX_STATES,
                  progress: Callable[[int, int, Callable[[], list[float]]], None] | None = None) -> OptimumResult:
    """Compute the ceiling of docs/MODEL.md section 7 by exact value iteration.

    Parameters
    ----------
    problem : GroundProblem
    model : ProbabilityModel
    horizon : int
        ``max_happenings``: happenings that may be dispatched, failed ones included.
    give_up : bool or "both"
        True: only ``p_optimal_give_up``; False: only ``p_optimal``; "both" (default).
    keep_policy : bool
        Keep the policy (of the give-up variant when it is computed).
    limit : int
        Largest ``configurations × 2**n`` accepted (default :data:`MAX_STATES`).
    progress : callable, optional
        Called after every step of the iteration as ``progress(k, steps, values)``:
        ``k`` steps done of ``steps`` (the iteration may stop earlier, at its
        fixpoint), and ``values()`` the initial values at horizon ``k`` in the
        order of ``give_up``'s variants (give-up first with "both"), lower
        bounds of the final ones, valid during the call only.  For a progress display; it
        changes nothing.

    Returns
    -------
    OptimumResult

    Raises
    ------
    OptimumTooLargeError
        Above ``limit``.
    InputError
        For a negative horizon or an unknown ``give_up``.

    Examples
    --------
    >>> from olisipo_pgm.data import bundled
    >>> from olisipo_pgm.pddl import load_problem
    >>> from olisipo_pgm.model import load_model
    >>> b = bundled("sf3/p1")
    >>> problem = load_problem(*b.pddl_paths())
    >>> r = solve_optimum(problem, load_model(b.model, problem), horizon=50)
    >>> sorted(r.by_horizon)
    [20, 50]
    """
    t0 = time.perf_counter()
    if not isinstance(horizon, (int, np.integer)) or isinstance(horizon, bool) or horizon < 0:
        raise InputError(f"horizon: expected a non-negative number of happenings, found {horizon!r}")
    if give_up == "both":
        variants = [GIVE_UP, NO_GIVE_UP]
    elif give_up is True:
        variants = [GIVE_UP]
    elif give_up is False:
        variants = [NO_GIVE_UP]
    else:
        raise InputError(f"give_up: expected True, False or 'both', found {give_up!r}")
    t = _tables(problem, model, limit)
    steps = min(int(horizon), MAX_ITERATIONS)
    report = sorted({h for h in REPORTED_HORIZONS if h <= steps} | {steps})
    step = None if progress is None else (lambda k, values: progress(k, steps, values))
    values, layers, fixpoint = _iterate(t, steps, variants, 0 if keep_policy else None, report, step)
    if steps < horizon:   # the values at ``steps``: exact at a fixpoint, else lower bounds
        values[int(horizon)] = values.pop(steps) if steps not in REPORTED_HORIZONS else values[steps]
        report = [h for h in report if h != steps or h in REPORTED_HORIZONS] + [int(horizon)]

    def value(k: int, variant: int) -> float | None:
        return values[k][variants.index(variant)] if variant in variants else None

    by_h = MappingProxyType({k: HorizonValue(value(k, NO_GIVE_UP), value(k, GIVE_UP)) for k in report})
    policy = None
    if layers is not None:
        layers.finish()
        policy = OptimalPolicy(t, variants[0] == GIVE_UP, int(horizon), layers)
    return OptimumResult(problem=problem.name, horizon=int(horizon), p_optimal=value(horizon, NO_GIVE_UP),
                         p_optimal_give_up=value(horizon, GIVE_UP), by_horizon=by_h,
                         states=t.consistent_count(), configurations=t.C, fact_vectors=t.X,
                         seconds=time.perf_counter() - t0, policy=policy, fixpoint=fixpoint,
                         iterations=steps if fixpoint is None else fixpoint)


_TABLE_CACHE = IdentityCache(2)


def _tables(problem: GroundProblem, model: ProbabilityModel, limit: int) -> _Tables:
    """The tables of ``(problem, model)``, cached by identity (both are immutable)."""
    return _TABLE_CACHE.get_or_make((problem, model), (limit,), lambda: _Tables(problem, model, limit))


# ------------------------------------------------------------------------------------------------
# The dispatcher
# ------------------------------------------------------------------------------------------------

#: Solved policies kept per process (an experiment builds a fresh dispatcher per trial).
CACHED_OPTIMA = 4
_OPTIMA = IdentityCache(CACHED_OPTIMA)


def cached_optimum(problem: GroundProblem, model: ProbabilityModel, horizon: int) -> OptimumResult:
    """Return the give-up ceiling of ``(problem, model, horizon)``, solved once per process.

    The cache holds the last :data:`CACHED_OPTIMA` triples, keyed by the
    identity of the problem and the model (both immutable).
    """
    return _OPTIMA.get_or_make((problem, model), (int(horizon),),
                               lambda: solve_optimum(problem, model, horizon, give_up=True))


class OptimalDispatcher:
    """Follow the optimal give-up policy of docs/MODEL.md section 7 (the ceiling as a dispatcher).

    It observes the state and the executing actions and keeps the violated set
    itself: after every observation, an executing action whose over-all literals
    fail in the observed state is violated until it leaves the executing set
    (the world records violations the same way, on the initial state too).  It
    declares success when the goal holds with nothing executing, fails in a
    dead end, and otherwise dispatches the policy's happening for
    ``max_happenings - happenings`` steps left.  It never replans.

    Parameters
    ----------
    problem : GroundProblem
    model : ProbabilityModel
    max_happenings : int
        The horizon of the policy.

    Examples
    --------
    >>> from olisipo_pgm.data import bundled
    >>> from olisipo_pgm.pddl import load_problem
    >>> from olisipo_pgm.model import load_model
    >>> b = bundled("sf3/p1")
    >>> problem = load_problem(*b.pddl_paths())
    >>> d = OptimalDispatcher(problem, load_model(b.model, problem), max_happenings=30)
    >>> dec = d.next(Observation(problem.init, frozenset()))
    >>> dec.kind, str(dec.happening), d.happenings
    ('dispatch', 'start (go_maintain_machine m3)', 1)
    """

    name = "optimal"
    @classmethod
    def create(cls, problem: GroundProblem, model: ProbabilityModel, planner: Any = None, *,
               max_replans: int = DEFAULT_MAX_REPLANS,
               max_happenings: int = DEFAULT_MAX_HAPPENINGS) -> OptimalDispatcher:
        """The registry's factory (:mod:`olisipo_pgm.dispatch`); the planner and replan budget are unused."""
        return cls(problem, model, max_happenings=max_happenings)

    def __init__(self, problem: GroundProblem, model: ProbabilityModel,
                 max_happenings: int = DEFAULT_MAX_HAPPENINGS):
        self.problem = problem
        self.model = model
        self.max_happenings = int(max_happenings)
        self.policy = cached_optimum(problem, model, self.max_happenings).policy
        self.happenings = 0
        self.replans = 0
        self.plans = 0
        self._violated: frozenset[str] = frozenset()

    def next(self, observation: Observation) -> Decision:
        """Return the next decision given what the world shows after the last dispatch."""
        obs = observation
        state, executing = frozenset(obs.state), frozenset(obs.executing)
        inv = self.problem.invariants
        self._violated = frozenset(a for a in executing
                                   if a in self._violated or not all(lit.holds(state) for lit in inv(a)))
        if self.problem.goal_holds(state) and not executing:
            return Decision("success")
        if self.policy.is_dead_end(state, executing):
            return Decision("failure", reason="dead end: no sequence of happenings reaches the goal"
                                              " from the observed state")
        left = self.max_happenings - self.happenings
        if left <= 0:
            return Decision("failure", reason=f"more than {self.max_happenings} happenings needed")
        h = self.policy.decide(state, executing, self._violated, left)
        if h is None:       # only at success or in a dead end, both handled above
            raise RuntimeError(f"the optimal policy has no happening for {sorted(state)}, {sorted(executing)}")
        self.happenings += 1
        return Decision("dispatch", h)


@dataclass(frozen=True, slots=True)
class NominalStep:
    """One decision of :func:`nominal_decisions`."""

    happening: Happening
    steps_left: int
    succeeded: bool


def nominal_decisions(problem: GroundProblem, policy: OptimalPolicy, state: Iterable[str] | None = None,
                      limit: int = 30) -> tuple[tuple[NominalStep, ...], str]:
    """Follow the policy from ``state`` assuming every happening takes all its effects.

    The start is the most likely initial state (every fact whose layer-0 belief
    is at least 0.5) unless ``state`` is given.  A happening whose conditions do
    not hold fails (and nothing changes: no spontaneous change here).

    Returns
    -------
    (tuple of NominalStep, str)
        The decisions and why they stop: ``"success"``, ``"dead end"``,
        ``"horizon"`` or ``"limit"`` (``limit`` decisions shown).
    """
    t = policy.tables
    if state is None:
        state = frozenset(f for f in problem.facts if t.model.belief(f) >= 0.5)
    s, ex, vi = frozenset(state), frozenset(), frozenset()
    out: list[NominalStep] = []
    for k in range(policy.horizon, 0, -1):
        if len(out) >= limit:
            return tuple(out), "limit"
        h = policy.decide(s, ex, vi, k)
        if h is None:
            break
        ok = all(lit.holds(s) for lit in problem.conditions(h))
        if h.kind is HappeningKind.END:
            ok = ok and h.action not in vi
            ex, vi = ex - {h.action}, vi - {h.action}
        elif ok and h.kind is HappeningKind.START:
            ex = ex | {h.action}
        if ok:
            s = problem.successor(s, h)
        vi = vi | {a for a in ex if not all(lit.holds(s) for lit in problem.invariants(a))}
        out.append(NominalStep(h, k, ok))
    if policy.is_success(s, ex):
        return tuple(out), "success"
    if policy.give_up and policy.is_dead_end(s, ex):
        return tuple(out), "dead end"
    return tuple(out), "horizon"
