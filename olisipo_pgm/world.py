"""The perturbed world: the simulator of docs/MODEL.md section 4.

The world holds a true state and the set of executing actions.  Dispatching a
happening decides its success, draws every fact of the next state (an effect
of the happening by its own draw, every other fact by spontaneous change) and
records over-all violations of the executing actions.  It implements exactly
the model the plan DBN assumes, so that for any fixed order the frequency of
"every happening succeeds and the goal holds" converges to the DBN's
``P(A ∩ G)`` (checked by ``tests/test_world.py`` and ``olisipo simulate``).

Each dispatch draws the same number of uniforms (one per fact plus one for
the success decision) whatever happens, which keeps random streams aligned
as far as possible when two dispatchers run on the same trial seed (common
random numbers).

Examples
--------
>>> import numpy as np
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem, Happening
>>> from olisipo_pgm.model import ProbabilityModel
>>> problem = load_problem(*bundled("sf3").pddl_paths())
>>> world = World(problem, ProbabilityModel.default(problem), np.random.default_rng(0))
>>> obs = world.dispatch(Happening.parse("start (go_maintain_machine m1)"))
>>> obs.succeeded, sorted(obs.executing)
(True, ['(go_maintain_machine m1)'])
>>> obs = world.dispatch(Happening.parse("end (go_maintain_machine m1)"))
>>> obs.succeeded, "(machine_is_maintained m1)" in obs.state
(True, True)
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from .compiled import compile_model
from .dispatch import Observation
from .errors import ExecutionError, InputError
from .identity import IdentityCache
from .model import ProbabilityModel
from .pddl import GroundProblem, Happening, HappeningKind

__all__ = ["World", "TraceEntry", "WorldTables", "world_tables", "run_open_loop", "simulate_open_loop",
           "OpenLoopResult"]


@dataclass(frozen=True, slots=True)
class TraceEntry:
    """One step of the world's history.

    A dispatch records the happening, its outcome, and the state and executing
    set after it.  An abandonment (a replan) has ``happening`` and
    ``succeeded`` None, an empty executing set, and lists in ``abandoned`` the
    actions that vanished.
    """

    happening: Happening | None
    succeeded: bool | None
    state: frozenset[str]
    executing: frozenset[str]
    abandoned: frozenset[str] = frozenset()


@dataclass(frozen=True, slots=True)
class _Compiled:
    """Index arrays of one happening, precomputed once per (problem, model).

    The numpy form of :class:`olisipo_pgm.compiled.CompiledHappening`: the same
    indices and the same ``P(f = T)`` after each effect, as arrays for the draws.
    """

    kind: HappeningKind
    action: str
    cond_pos: np.ndarray
    cond_neg: np.ndarray
    eff_idx: np.ndarray
    eff_p_true: np.ndarray
    p_success: float


class WorldTables:
    """Per-(problem, model) arrays shared by every world of an experiment.

    Attributes
    ----------
    facts : numpy.ndarray of object
        The problem's facts in ``problem.facts`` order.
    appear, disappear, belief : numpy.ndarray of float
        Per-fact spontaneous change and layer-0 belief.
    """

    def __init__(self, problem: GroundProblem, model: ProbabilityModel):
        self.problem = problem
        self.model = model
        facts = problem.facts
        self.n = len(facts)
        self.facts = np.array(facts, dtype=object)
        self.cm = cm = compile_model(problem, model)
        self.appear = np.array(cm.appear, dtype=float)
        self.disappear = np.array(cm.disappear, dtype=float)
        self.belief = np.array(cm.belief, dtype=float)
        self._happenings: dict[Happening, _Compiled] = {}
        self._invariants: dict[str, tuple[np.ndarray, np.ndarray]] = {}

    def happening(self, h: Happening) -> _Compiled:
        """Return the compiled arrays of ``h`` (validated against the problem once)."""
        c = self._happenings.get(h)
        if c is None:
            try:
                ch = self.cm.happening(h)
            except InputError as exc:
                raise ExecutionError(f"cannot dispatch {h}: {exc}") from None
            c = _Compiled(
                kind=ch.kind, action=ch.action,
                cond_pos=np.array([f for f, v in ch.conditions if v], dtype=np.intp),
                cond_neg=np.array([f for f, v in ch.conditions if not v], dtype=np.intp),
                eff_idx=np.array([f for f, _ in ch.effects], dtype=np.intp),
                eff_p_true=np.array([pt for _, pt in ch.effects], dtype=float),
                p_success=ch.success)
            self._happenings[h] = c
        return c

    def invariants(self, action: str) -> tuple[np.ndarray, np.ndarray]:
        """Return the (positive, negative) fact indices of the over-all literals of ``action``."""
        inv = self._invariants.get(action)
        if inv is None:
            lits = self.cm.invariants(action)
            inv = (np.array([f for f, v in lits if v], dtype=np.intp),
                   np.array([f for f, v in lits if not v], dtype=np.intp))
            self._invariants[action] = inv
        return inv

    def to_array(self, state: Iterable[str]) -> np.ndarray:
        """Return the boolean vector of a state given as its true facts."""
        s = np.zeros(self.n, dtype=bool)
        fi = self.problem.fact_index
        for f in state:
            try:
                s[fi[f]] = True
            except KeyError:
                raise ExecutionError(f"unknown fact {f} in a world state of problem {self.problem.name}") from None
        return s

    def to_state(self, s: np.ndarray) -> frozenset[str]:
        """Return the true facts of a boolean vector."""
        return frozenset(self.facts[s].tolist())


_TABLES = IdentityCache(16)


def world_tables(problem: GroundProblem, model: ProbabilityModel) -> WorldTables:
    """Return the (cached) :class:`WorldTables` of ``problem`` and ``model``.

    The cache holds the last few pairs, keyed by identity (both are immutable;
    :class:`~olisipo_pgm.identity.IdentityCache`), so that the thousands of
    worlds of an experiment compile each happening once.
    """
    return _TABLES.get_or_make((problem, model), (), lambda: WorldTables(problem, model))


class World:
    """The simulated, perturbed world of docs/MODEL.md section 4.

    Parameters
    ----------
    problem : GroundProblem
    model : ProbabilityModel
        The probabilities the world draws from (the same the executor believes).
    rng : numpy.random.Generator
        The only source of randomness.
    state : frozenset of str, optional
        The true initial state; None draws each fact independently from
        ``model.belief`` (which is ``:init`` unless the model overrides it).
    executing : iterable of str
        Actions already executing at the start (their over-all literals are
        checked on the initial state).
    keep_trace : bool
        Record a :class:`TraceEntry` per step (default True).

    Attributes
    ----------
    trace : list of TraceEntry
        Every happening dispatched and every abandonment, in order.
    happenings : int
        Happenings dispatched, failed ones included.
    initial_state : frozenset of str
        The true state the world started in.
    """

    __slots__ = ("problem", "model", "rng", "tables", "_s", "_state", "_executing", "_violated",
                 "trace", "keep_trace", "happenings", "_last", "_succeeded", "initial_state")

    def __init__(self, problem: GroundProblem, model: ProbabilityModel, rng: np.random.Generator,
                 state: frozenset[str] | None = None, executing: Iterable[str] = (), keep_trace: bool = True):
        self.problem = problem
        self.model = model
        self.rng = rng
        self.tables = t = world_tables(problem, model)
        if state is None:
            self._s = rng.random(t.n) < t.belief
        else:
            self._s = t.to_array(state)
        self._state: frozenset[str] | None = None
        self.initial_state = self.state
        self._executing: set[str] = set()
        for a in executing:
            if a not in problem.actions or not problem.actions[a].durative:
                raise ExecutionError(f"{a} is not a durative action of problem {problem.name}")
            self._executing.add(a)
        self._violated: set[str] = set()
        self._check_invariants()
        self.trace: list[TraceEntry] = []
        self.keep_trace = keep_trace
        self.happenings = 0
        self._last: Happening | None = None
        self._succeeded: bool | None = None

    # -- reading ----------------------------------------------------------------------------------

    @property
    def state(self) -> frozenset[str]:
        """The true facts of the current state."""
        if self._state is None:
            self._state = self.tables.to_state(self._s)
        return self._state

    @property
    def executing(self) -> frozenset[str]:
        """The actions executing now."""
        return frozenset(self._executing)

    @property
    def violated(self) -> frozenset[str]:
        """Executing actions whose over-all conditions failed at some layer (their end will fail)."""
        return frozenset(self._violated)

    def goal_holds(self) -> bool:
        """Return whether every goal literal holds in the true state."""
        return self.problem.goal_holds(self.state)

    def observe(self) -> Observation:
        """Return what the executor observes: the state, the executing actions, the last outcome."""
        return Observation(self.state, frozenset(self._executing), self._last, self._succeeded)

    # -- acting -----------------------------------------------------------------------------------

    def _check_invariants(self) -> None:
        s = self._s
        for a in self._executing:
            if a in self._violated:
                continue
            pos, neg = self.tables.invariants(a)
            if not (s[pos].all() and not s[neg].any()):
                self._violated.add(a)

    def dispatch(self, h: Happening) -> Observation:
        """Dispatch ``h`` and return the observation of the new state (docs/MODEL.md §4 steps 1-5).

        Raises
        ------
        ExecutionError
            For a start of an executing action, an end of an action that is not
            executing, or a happening the problem does not have.
        """
        c = self.tables.happening(h)
        a = c.action
        ex = self._executing
        if c.kind is HappeningKind.START and a in ex:
            raise ExecutionError(f"cannot dispatch {h}: {a} is already executing")
        if c.kind is HappeningKind.END and a not in ex:
            raise ExecutionError(f"cannot dispatch {h}: {a} is not executing")
        t = self.tables
        s = self._s
        u = self.rng.random(t.n + 1)
        # Step 1: success.
        ok = bool(s[c.cond_pos].all()) and not bool(s[c.cond_neg].any())
        if c.kind is HappeningKind.END:
            ok = ok and a not in self._violated
        elif ok:
            ok = bool(u[t.n] < c.p_success)
        # Step 2: next state; every fact changes spontaneously unless an effect of a successful h sets it.
        uf = u[:t.n]
        new = np.where(s, uf >= t.disappear, uf < t.appear)
        if ok and c.eff_idx.size:
            new[c.eff_idx] = uf[c.eff_idx] < c.eff_p_true
        self._s = new
        self._state = None
        # Step 3: executing set.
        if c.kind is HappeningKind.START:
            if ok:
                ex.add(a)
        elif c.kind is HappeningKind.END:
            ex.discard(a)
            self._violated.discard(a)
        # Step 4: over-all conditions of every executing action on the new state.
        self._check_invariants()
        self.happenings += 1
        self._last = h
        self._succeeded = ok
        obs = Observation(self.state, frozenset(ex), h, ok)
        if self.keep_trace:
            self.trace.append(TraceEntry(h, ok, obs.state, obs.executing))
        return obs

    def abandon(self) -> None:
        """Abandon every executing action (a replan): no effects, no happening counted."""
        gone = frozenset(self._executing)
        self._executing.clear()
        self._violated.clear()
        if self.keep_trace and gone:
            self.trace.append(TraceEntry(None, None, self.state, frozenset(), gone))


# ------------------------------------------------------------------------------------------------
# Open-loop simulation of one order (the world against the DBN)
# ------------------------------------------------------------------------------------------------


def run_open_loop(world: World, order: Sequence[Happening]) -> bool:
    """Dispatch ``order`` open-loop; return whether every happening succeeded and the goal holds.

    Stops at the first failed happening (the event ``A`` is then false).
    """
    for h in order:
        if not world.dispatch(h).succeeded:
            return False
    return world.goal_holds()


@dataclass(frozen=True, slots=True)
class OpenLoopResult:
    """Outcome of ``trials`` open-loop runs of one order."""

    order: tuple[Happening, ...]
    trials: int
    successes: int
    all_succeeded: int      # runs in which every happening succeeded (the event A)

    @property
    def p_success(self) -> float:
        return self.successes / self.trials if self.trials else float("nan")

    @property
    def p_actions(self) -> float:
        return self.all_succeeded / self.trials if self.trials else float("nan")


def simulate_open_loop(problem: GroundProblem, model: ProbabilityModel, order: Sequence[Happening],
                       trials: int, seed: int | np.random.SeedSequence | None = None,
                       state: frozenset[str] | None = None, executing: Iterable[str] = (),
                       world_out: list | None = None, progress=None) -> OpenLoopResult:
    """Run ``order`` open-loop ``trials`` times, each in a fresh world.

    Parameters
    ----------
    problem, model
    order : sequence of Happening
    trials : int
    seed : int or SeedSequence, optional
        Trial ``k`` uses a generator spawned from this seed, so results are reproducible.
    state : frozenset of str, optional
        A fixed initial state; None draws it from ``model.belief`` in every trial.
    executing : iterable of str
        Actions executing at the start.
    world_out : list, optional
        If given, every trial's world is appended to it with its trace kept
        (:func:`olisipo_pgm.fit.trace_records` turns one into trace lines); the
        draws, and so the results, are the same either way.
    progress : callable, optional
        ``progress(succeeded)`` after every trial (a progress bar); it sees, never changes, the draws.

    Returns
    -------
    OpenLoopResult
        ``p_success`` estimates the DBN's ``P(A ∩ G)``, ``p_actions`` its ``P(A)``.

    Examples
    --------
    >>> from olisipo_pgm.data import bundled
    >>> from olisipo_pgm.pddl import load_problem, Happening
    >>> from olisipo_pgm.model import ProbabilityModel
    >>> problem = load_problem(*bundled("sf3").pddl_paths())
    >>> order = [Happening.parse(f"{k} (go_maintain_machine m{i})") for i in (1, 2, 3) for k in ("start", "end")]
    >>> simulate_open_loop(problem, ProbabilityModel.default(problem), order, 10, seed=1).successes
    10
    """
    order = tuple(order)
    executing = tuple(executing)
    ss = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(seed)
    children = ss.spawn(trials)
    succ = allok = 0
    for child in children:
        w = World(problem, model, np.random.Generator(np.random.PCG64(child)), state=state,
                  executing=executing, keep_trace=world_out is not None)
        if world_out is not None:
            world_out.append(w)
        ok_all = True
        for h in order:
            if not w.dispatch(h).succeeded:
                ok_all = False
                break
        reached = False
        if ok_all:
            allok += 1
            if w.goal_holds():
                succ += 1
                reached = True
        if progress is not None:
            progress(reached)
    return OpenLoopResult(order, trials, succ, allok)
