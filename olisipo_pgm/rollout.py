"""Closed-loop value of an order: PExec over Γ in the believed world, by vectorised Monte Carlo.

PGen values an order open-loop: ``P(A ∩ G)`` is the probability that every
happening succeeds *the first time* and the goal holds at the end.  The
executor does better than that -- PExec retries a failed start, redoes an
undone effect and skips work found done -- so two orders can rank
differently open-loop and closed-loop.  :func:`pexec_value` estimates the
closed-loop quantity directly: the probability that PExec, following Γ alone
(no new order, no replan), reaches the goal with nothing executing within a
number of happenings, when the world behaves as the model says (docs/MODEL.md
section 4).  It is a lower bound on what the executor achieves with Γ, since
leaving Γ counts as a failure here while the executor would search again.

``n`` runs advance together as numpy arrays (one row per run): at every step
each run's lattermost compatible layer is found with two boolean matrix
products, and the runs are grouped by the happening they dispatch.  Each step
draws one row of ``n_facts + 1`` uniforms per run, laid out as
:class:`olisipo_pgm.world.World` lays out its draws (facts, then the success
draw), so a run here and a world fed the same uniforms take the same path --
which the tests check step by step, the written-out transition against the
world's.

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem
>>> from olisipo_pgm.model import load_model
>>> b = bundled("sf3/p1")
>>> problem = load_problem(*b.pddl_paths())
>>> order = [problem.happening(f"{k} (go_maintain_machine m{i})") for i in (3, 2, 1) for k in ("start", "end")]
>>> v = pexec_value(problem, load_model(b.model, problem), order, problem.init, runs=400, seed=1)
>>> 0.4 < v.p_success < 0.8, v.runs
(True, 400)
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from .compiled import compile_model
from .evaluator import required_literals
from .model import ProbabilityModel, world_actions
from .pddl import GroundProblem, Happening, HappeningKind, open_sets

__all__ = ["RolloutValue", "pexec_value", "CompiledOrder"]


@dataclass(frozen=True, slots=True)
class RolloutValue:
    """The closed-loop estimate of one order.

    Attributes
    ----------
    p_success : float
        Fraction of runs in which PExec over Γ reached the goal with nothing executing.
    runs : int
    left : int
        Runs that left Γ (no compatible layer: the executor would search again).
    happenings : float
        Mean happenings dispatched in the successful runs (nan if none).
    leaves : tuple of (frozenset, frozenset, int)
        Where the runs that left Γ were: ``(state, executing, runs)``, most frequent first
        (filled with ``leaves=True``).
    """

    p_success: float
    runs: int
    left: int
    happenings: float
    leaves: tuple = ()


class CompiledOrder:
    """Γ in arrays: per layer the required literals and open actions, per happening its transition.

    Parameters
    ----------
    problem, model
    order : sequence of Happening
    executing : iterable of str
        The actions executing when Γ was made (PExec's opens start from them).
    """

    def __init__(self, problem: GroundProblem, model: ProbabilityModel, order: Sequence[Happening],
                 executing: Iterable[str] = ()):
        self.problem = problem
        self.order = tuple(order)
        facts = problem.facts
        fi = problem.fact_index
        n = len(facts)
        self.n = n
        durative = sorted(a.name for a in world_actions(problem, model) if a.durative)
        self.actions = durative
        ai = {a: k for k, a in enumerate(durative)}
        self.action_index = ai
        m = len(durative)
        executing = frozenset(executing)
        req = required_literals(problem, self.order, executing)
        L = len(self.order)
        self.req_pos = np.zeros((L + 1, n), dtype=np.int32)
        self.req_neg = np.zeros((L + 1, n), dtype=np.int32)
        for i, r in enumerate(req):
            for lit in r:
                (self.req_pos if lit.positive else self.req_neg)[i, fi[lit.fact]] = 1
        opens = np.zeros((L + 1, m), dtype=bool)
        for i, o in enumerate(open_sets(self.order, executing)):
            for a in o:
                opens[i, ai[a]] = True
        self.opens = opens
        # the world's parameters, fact by fact, from the compiled floor (docs/MODEL.md sections 2 and 4)
        cm = compile_model(problem, model)
        self.appear = np.array(cm.appear)
        self.disappear = np.array(cm.disappear)
        self.goal_pos = np.array([fi[g.fact] for g in problem.goal if g.positive], dtype=np.intp)
        self.goal_neg = np.array([fi[g.fact] for g in problem.goal if not g.positive], dtype=np.intp)
        inv_pos = np.zeros((m, n), dtype=np.int32)
        inv_neg = np.zeros((m, n), dtype=np.int32)
        for a, k in ai.items():
            for f, v in cm.invariants(a):
                (inv_pos if v else inv_neg)[k, f] = 1
        self.inv_pos, self.inv_neg = inv_pos, inv_neg
        self.steps = []
        for h in self.order:
            c = cm.happening(h)
            self.steps.append((
                c.kind,
                ai.get(c.action, -1),
                np.array([f for f, v in c.conditions if v], dtype=np.intp),
                np.array([f for f, v in c.conditions if not v], dtype=np.intp),
                np.array([f for f, _ in c.effects], dtype=np.intp),
                np.array([p for _, p in c.effects]),
                c.success,
            ))

    def state_array(self, state: Iterable[str]) -> np.ndarray:
        s = np.zeros(self.n, dtype=bool)
        for f in state:
            s[self.problem.fact_index[f]] = True
        return s

    def executing_array(self, executing: Iterable[str]) -> np.ndarray:
        e = np.zeros(len(self.actions), dtype=bool)
        for a in executing:
            e[self.action_index[a]] = True
        return e

    def layers(self, s: np.ndarray, ex: np.ndarray) -> np.ndarray:
        """The lattermost compatible layer of every run (-1: none), PExec's rule (docs/MODEL.md section 5)."""
        si = s.astype(np.int32)
        ok = ((1 - si) @ self.req_pos.T == 0) & (si @ self.req_neg.T == 0)
        ok &= (ex[:, None, :] == self.opens[None, :, :]).all(axis=2)
        L1 = ok.shape[1]
        rev = ok[:, ::-1]
        first = rev.argmax(axis=1)
        return np.where(rev.any(axis=1), L1 - 1 - first, -1)

    def dispatch(self, k: int, s: np.ndarray, ex: np.ndarray, viol: np.ndarray, u: np.ndarray):
        """Dispatch happening ``k`` of Γ in every run of ``s`` (rows); return ``(s, ex, viol, ok)``.

        ``u`` holds one row of ``n + 1`` uniforms per run: the facts' draws,
        then the success draw, as :meth:`olisipo_pgm.world.World.dispatch` uses them.
        """
        kind, a, cpos, cneg, eidx, p_true, p_succ = self.steps[k]
        n = self.n
        ok = s[:, cpos].all(axis=1) & ~s[:, cneg].any(axis=1)
        if kind is HappeningKind.END:
            ok &= ~viol[:, a]
        else:
            ok &= u[:, n] < p_succ
        uf = u[:, :n]
        new = np.where(s, uf >= self.disappear, uf < self.appear)
        if eidx.size:
            eff = uf[:, eidx] < p_true
            new[:, eidx] = np.where(ok[:, None], eff, new[:, eidx])
        ex = ex.copy()
        viol = viol.copy()
        if kind is HappeningKind.START:
            ex[:, a] |= ok
        elif kind is HappeningKind.END:
            ex[:, a] = False
            viol[:, a] = False
        ni = new.astype(np.int32)
        broken = ((1 - ni) @ self.inv_pos.T > 0) | (ni @ self.inv_neg.T > 0)
        viol |= ex & broken
        return new, ex, viol, ok

    def goal_holds(self, s: np.ndarray) -> np.ndarray:
        return s[:, self.goal_pos].all(axis=1) & ~s[:, self.goal_neg].any(axis=1)


def pexec_value(problem: GroundProblem, model: ProbabilityModel, order: Sequence[Happening],
                state: Iterable[str], executing: Iterable[str] = (), violated: Iterable[str] = (),
                horizon: int = 200, runs: int = 256, seed: int = 0,
                compiled: CompiledOrder | None = None, leaves: bool = False) -> RolloutValue:
    """Estimate the probability that PExec over ``order`` alone reaches the goal.

    Parameters
    ----------
    problem, model
    order : sequence of Happening
        Γ, made from ``state`` with ``executing`` open.
    state : iterable of str
        The observed state the runs start from.
    executing, violated : iterable of str
        Executing actions, and those of them whose over-all literals already failed.
    horizon : int
        Happenings a run may dispatch (the executor's remaining budget).
    runs : int
    seed : int
        The runs' random stream; the same seed gives every order the same
        draws (common random numbers), so that orders are compared, not noise.
    compiled : CompiledOrder, optional
        ``CompiledOrder(problem, model, order, executing)``, when the caller keeps one.
    leaves : bool
        Also count the observations at which runs left Γ (:attr:`RolloutValue.leaves`),
        for a caller that values what the executor does there.

    Returns
    -------
    RolloutValue
    """
    c = compiled if compiled is not None else CompiledOrder(problem, model, order, executing)
    rng = np.random.Generator(np.random.PCG64(seed))
    s = np.tile(c.state_array(state), (runs, 1))
    ex = np.tile(c.executing_array(executing), (runs, 1))
    viol = np.tile(c.executing_array(violated), (runs, 1)) & ex
    active = np.arange(runs)
    succeeded = 0
    left = 0
    spent = []
    gone: dict[tuple[bytes, bytes], int] = {}
    L = len(c.order)
    for t in range(horizon + 1):
        if active.size == 0:
            break
        done = c.goal_holds(s) & ~ex.any(axis=1)
        if done.any():
            succeeded += int(done.sum())
            spent.extend([t] * int(done.sum()))
            keep = ~done
            s, ex, viol, active = s[keep], ex[keep], viol[keep], active[keep]
            if active.size == 0:
                break
        if t == horizon:
            break
        layer = c.layers(s, ex)
        stuck = (layer < 0) | (layer >= L)
        if stuck.any():
            left += int(stuck.sum())
            if leaves:
                for r in np.flatnonzero(stuck):
                    key = (s[r].tobytes(), ex[r].tobytes())
                    gone[key] = gone.get(key, 0) + 1
            keep = ~stuck
            s, ex, viol, active, layer = s[keep], ex[keep], viol[keep], active[keep], layer[keep]
            if active.size == 0:
                break
        # One row per run whether or not it is still going, so that run r sees the same draws
        # whatever order is evaluated (common random numbers).
        u = rng.random((runs, c.n + 1))[active]
        for k in np.unique(layer):
            rows = layer == k
            s_k, ex_k, viol_k, _ = c.dispatch(int(k), s[rows], ex[rows], viol[rows], u[rows])
            s[rows], ex[rows], viol[rows] = s_k, ex_k, viol_k
    out_leaves = ()
    if gone:
        facts, acts = np.array(problem.facts, dtype=object), np.array(c.actions, dtype=object)
        decoded = []
        for (sb, eb), k in gone.items():
            sv = np.frombuffer(sb, dtype=bool)
            ev = np.frombuffer(eb, dtype=bool)
            decoded.append((frozenset(facts[sv].tolist()), frozenset(acts[ev].tolist()), k))
        decoded.sort(key=lambda x: (-x[2], sorted(x[0]), sorted(x[1])))
        out_leaves = tuple(decoded)
    return RolloutValue(succeeded / runs if runs else float("nan"), runs, left,
                        float(np.mean(spent)) if spent else float("nan"), out_leaves)
