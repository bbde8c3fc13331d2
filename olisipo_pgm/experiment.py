"""The paper's experiment (the harness): trials of dispatchers in the perturbed world, run in parallel.

A *trial* runs one dispatcher (``olisipo``, ``esterel`` or any registered one) in a
fresh :class:`~olisipo_pgm.world.World` until the dispatcher declares success
or failure (docs/MODEL.md §5).  An *experiment* (:func:`run_experiment`) runs
``N`` trials of every dispatcher on every problem configuration and summarises
them with :mod:`olisipo_pgm.statistics` (M1-M3, Wilson intervals, Table 1's
improvement interval); its outcomes live in the results store of
:mod:`olisipo_pgm.results`.  The names of both are re-exported here.

Reproducibility
---------------
Trial ``k`` of problem ``name`` uses the random stream
``SeedSequence(seed, spawn_key=(crc32(name), k))``, whatever the number of
workers or the order trials finish in.  Every dispatcher gets the same stream
for the same trial (common random numbers): the initial state and, as long as
two dispatchers dispatch alike, the same outcomes.

Parallel runs
-------------
Trials are grouped into chunks (one task per chunk, so process overhead is
small) and run through joblib (``loky`` processes by default, or a Dask cluster
with ``backend="dask"``).  Each worker process loads a problem once and keeps a
:class:`~olisipo_pgm.planning.CachedPlanner`: the planners are deterministic, so
a plan depends only on the observed state and is computed once per state and
worker.  The registry entries of dispatchers and planners registered outside
the package go with every task, so that each worker registers them
(:func:`olisipo_pgm.registry.adopt`).  Every finished chunk is appended to the
results file, so an interrupt loses nothing, and :func:`run_experiment` with
``resume=True`` runs only the trials missing from it.
"""

from __future__ import annotations

import json
import math
import os
import threading
import time
import zlib
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
import dataclasses
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .dispatch import (DISPATCHERS, check_options, make_dispatcher, oracle_base, oracle_label, options_for,
                       trial_options)
from .errors import ExecutionError, InputError, PlannerError
from .files import check_regular
from .model import ProbabilityModel
from .pddl import GroundProblem
from .registry import adopt
from .results import (LOCK_NAME, TrialOutcome, _outcome_key, _read_settings, _ResultsWriter, atomic_path, read_outcomes,
                      results_lock, write_atomic)
from .statistics import (Z_PAPER, DispatcherSummary, improvement_interval, summarise_outcomes, wilson_interval)
from .supervision import dask_task_cancelled, watch_parent
from .world import World

__all__ = [
    "Z_PAPER", "DISPATCHERS", "ProblemConfig", "TrialOutcome", "DispatcherSummary", "ProblemSummary",
    "ExperimentResult", "Timing", "wilson_interval", "improvement_interval", "trial_seed", "run_trial",
    "make_dispatcher", "summarise", "summarise_outcomes", "run_experiment", "read_outcomes",
    "bundled_config", "file_config", "chunked", "Ceiling", "compute_ceiling", "check_config",
    "results_lock", "write_atomic", "atomic_path", "LOCK_NAME",
]

# ------------------------------------------------------------------------------------------------
# Problems, seeds, trials
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class ProblemConfig:
    """A problem with its probability file and planner, as plain paths (picklable to workers).

    ``planner`` is a unified-planning engine name (``tamer``), ``plan_file`` a
    fixed plan, ``planner_cmd`` an external command (see :func:`olisipo_pgm.planning.make_planner`);
    ``planner_timeout`` (seconds, None: none; by default
    :data:`olisipo_pgm.planning.DEFAULT_PLANNER_TIMEOUT`, as on the command line) and
    ``planner_memory`` (MiB, None: none; by default :data:`olisipo_pgm.planning.DEFAULT_PLANNER_MEMORY`)
    limit each call.

    ``model`` is what the dispatchers believe; ``world_model`` the probability file the world
    follows (docs/MODEL.md section 10), None for the believed one (every run before it).  ``stream``
    names the trials' random streams (:func:`trial_seed`), None for ``name``: configurations that
    differ only in their belief share it, so that their trials see the same draws.
    """

    name: str
    domain: str
    problem: str
    model: str | None
    planner: str | None = "tamer"
    plan_file: str | None = None
    planner_cmd: str | None = None
    planner_timeout: float | None = 60.0   # olisipo_pgm.planning.DEFAULT_PLANNER_TIMEOUT (not imported here)
    planner_memory: float | None = 2048   # olisipo_pgm.planning.DEFAULT_PLANNER_MEMORY (not imported here)
    world_model: str | None = None
    stream: str | None = None


def bundled_config(name: str, planner: str | None = None) -> ProblemConfig:
    """The :class:`ProblemConfig` of a bundled name such as ``sf3/p1``."""
    from .data import bundled

    b = bundled(name)
    return ProblemConfig(b.name, str(b.domain), str(b.problem), None if b.model is None else str(b.model),
                         planner or b.planner)


def file_config(domain: str, problem: str, model: str | None, name: str | None = None,
                planner: str | None = None, plan_file: str | None = None,
                planner_cmd: str | None = None) -> ProblemConfig:
    """A :class:`ProblemConfig` of files; the default name is ``<problem stem>/<model stem>``."""
    if name is None:
        name = Path(problem).stem + ("" if model is None else "/" + Path(model).stem)
    if planner is None and plan_file is None and planner_cmd is None:
        planner = "tamer"
    return ProblemConfig(name, str(domain), str(problem), None if model is None else str(model),
                         planner, plan_file, planner_cmd)


def trial_seed(seed: int, name: str, trial: int) -> np.random.SeedSequence:
    """The random stream of trial ``trial`` of problem ``name`` under master seed ``seed``.

    The same for every dispatcher (common random numbers) and independent of
    workers and completion order.

    >>> a = trial_seed(7, "sf3/p1", 3).generate_state(2)
    >>> b = trial_seed(7, "sf3/p1", 3).generate_state(2)
    >>> bool((a == b).all()), bool((a == trial_seed(7, "sf3/p1", 4).generate_state(2)).all())
    (True, False)
    """
    return np.random.SeedSequence(int(seed), spawn_key=(zlib.crc32(name.encode()), int(trial)))


@dataclass(slots=True)
class Timing:
    """Where the time of a set of trials went (seconds, summed over trials)."""

    trials: int = 0
    total: float = 0.0
    dispatcher: float = 0.0     # inside Dispatcher.next, the planner excluded (PGen, PExec, bookkeeping)
    planner: float = 0.0        # inside the planner (cache misses and lookups)
    world: float = 0.0          # inside World (construction and dispatch)
    pgen: float = 0.0           # of ``dispatcher``: inside PGen (dispatchers with ``pgen_seconds``)
    planner_calls: int = 0
    planner_misses: int = 0
    pgen_calls: int = 0         # PGen calls (dispatchers with ``pgen_calls``)
    pgen_nodes: int = 0         # prefixes PGen expanded (dispatchers with ``pgen_nodes``)
    planner_retries: int = 0    # reruns of a stochastic planner with another seed (Planner.retries)
    planner_rejected: int = 0   # planner calls answered by an invalid plan or a failure (Planner.rejected)

    _FIELDS = ("trials", "total", "dispatcher", "planner", "world", "pgen", "planner_calls", "planner_misses",
               "pgen_calls", "pgen_nodes", "planner_retries", "planner_rejected")

    def add(self, other: Timing) -> None:
        for f in self._FIELDS:
            setattr(self, f, getattr(self, f) + getattr(other, f))

    def to_json(self) -> dict[str, float]:
        return {f: getattr(self, f) for f in self._FIELDS}


class _TimedPlanner:
    """Wrap a (cached) planner to count calls and time them; serialises calls across threads."""

    def __init__(self, planner):
        self.inner = planner
        self.name = getattr(planner, "name", "planner")
        self.seconds = 0.0
        self.calls = 0
        self._lock = threading.Lock()

    def plan(self, problem, state=None):
        with self._lock:
            t0 = time.perf_counter()
            try:
                return self.inner.plan(problem, state)
            finally:
                self.seconds += time.perf_counter() - t0
                self.calls += 1

    @property
    def last_failure(self) -> str | None:
        return getattr(self.inner, "last_failure", None)

    @property
    def last_error(self) -> str | None:
        return getattr(self.inner, "last_error", None)

    @property
    def misses(self) -> int:
        return getattr(self.inner, "misses", self.calls)

    def close(self) -> None:
        """End the planner's child processes (its cached plans are kept), between calls, never during one."""
        close = getattr(self.inner, "close", None)
        if callable(close):
            with self._lock:   # a trial of another thread (Dask) may be in a call of this planner
                close()

    @property
    def retries(self) -> int:
        return getattr(self.inner, "retries", 0)

    @property
    def rejected(self) -> int:
        return getattr(self.inner, "rejected", 0)


def run_trial(problem: GroundProblem, model: ProbabilityModel, make: Callable[[], Any],
              seed: np.random.SeedSequence | int, *, name: str = "", trial: int = 0, master_seed: int = 0,
              timing: Timing | None = None, planner: Any = None, keep_trace: bool = False,
              world_out: list | None = None, stop: Callable[[], bool] | None = None) -> TrialOutcome:
    """Run one trial: a fresh world and a fresh dispatcher, step by step until it stops.

    Parameters
    ----------
    problem, model
    make : callable
        ``make()`` returns a fresh dispatcher (the step-wise Dispatcher interface).
    seed : SeedSequence or int
        The world's random stream (see :func:`trial_seed`).
    name, trial, master_seed
        Recorded in the outcome.
    timing : Timing, optional
        Accumulates where the time went.
    planner : object, optional
        The dispatcher's planner, if it counts its time in an attribute ``seconds``
        (to tell planner time from the dispatcher's own time in ``timing``).
    keep_trace : bool
        Keep the world's trace (appended to ``world_out`` with the world).
    stop : callable, optional
        Asked after every happening; true ends the trial with an :class:`ExecutionError`
        (a Dask task whose client is gone, see :func:`olisipo_pgm.supervision.dask_task_cancelled`).

    Returns
    -------
    TrialOutcome
        ``success`` is the world's truth (goal holds, nothing executing) at the
        dispatcher's "success"; a "failure" decision is a failed trial.

    Raises
    ------
    RuntimeError
        If a dispatcher declares success while the world shows otherwise (a bug).
    """
    ss = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(seed)
    t_start = time.perf_counter()
    rng = np.random.Generator(np.random.PCG64(ss))
    t_world = 0.0
    t0 = time.perf_counter()
    world = World(problem, model, rng, keep_trace=keep_trace)
    obs = world.observe()
    t_world += time.perf_counter() - t0
    disp = make()
    p_before = getattr(planner, "seconds", 0.0)
    t_disp = 0.0
    reason = None
    while True:
        t0 = time.perf_counter()
        dec = disp.next(obs)
        t1 = time.perf_counter()
        t_disp += t1 - t0
        if dec.abandon:
            world.abandon()
        if dec.kind == "dispatch":
            obs = world.dispatch(dec.happening)
            t_world += time.perf_counter() - t1
            if stop is not None and stop():
                raise ExecutionError(f"trial {trial} of {name} stopped: its task was cancelled")
            continue
        if dec.kind == "success":
            if not (world.goal_holds() and not world.executing):
                raise RuntimeError(f"{getattr(disp, 'name', disp)} declared success but the world's goal"
                                   f" holds: {world.goal_holds()}, executing: {sorted(world.executing)}")
            success = True
        elif dec.kind == "failure":
            success = False
            reason = dec.reason
        else:
            raise ExecutionError(f"unknown decision kind {dec.kind!r}")
        break
    if timing is not None:
        t_plan = getattr(planner, "seconds", 0.0) - p_before
        timing.trials += 1
        timing.total += time.perf_counter() - t_start
        timing.world += t_world
        timing.planner += t_plan
        timing.dispatcher += t_disp - t_plan
        timing.pgen += float(getattr(disp, "pgen_seconds", 0.0))
        timing.pgen_calls += int(getattr(disp, "pgen_calls", 0))
        timing.pgen_nodes += int(getattr(disp, "pgen_nodes", 0))
    if world_out is not None:
        world_out.append(world)
    return TrialOutcome(name, getattr(disp, "name", "?"), trial, success, int(disp.replans), world.happenings,
                        reason, int(master_seed))


# ------------------------------------------------------------------------------------------------
# Workers
# ------------------------------------------------------------------------------------------------

_WORKER: dict[ProblemConfig, tuple[GroundProblem, ProbabilityModel, _TimedPlanner]] = {}
_WORKER_LOCK = threading.Lock()

#: How many configurations' planners keep their child processes in a worker (the most recently used).
#: A unified-planning engine plans in a forked child of 100-150 MB resident; a worker keeps every
#: configuration's planner, with its cached plans, for the whole run, so without this bound a run over
#: 18 configurations held 36 idle processes.  An older planner's next call forks its child again.
LIVE_PLANNERS = 2


def _load(config: ProblemConfig):
    """Load a problem, its model and a cached planner once per worker process.

    Inside trials the planner is tolerant (docs/MODEL.md section 8): an invalid plan,
    a crash or a timeout is "no plan" for that call, its reason recorded in the
    trial's outcome, and the run goes on.
    """
    with _WORKER_LOCK:
        hit = _WORKER.get(config)
        if hit is None:
            from .model import load_model
            from .pddl import load_problem
            from .planning import CachedPlanner, make_planner

            problem = load_problem(config.domain, config.problem)
            model = (ProbabilityModel.default(problem) if config.model is None
                     else load_model(config.model, problem))
            inner = make_planner(name=config.planner, plan_file=config.plan_file, command=config.planner_cmd,
                                 timeout=config.planner_timeout, memory_mib=config.planner_memory)
            planner = _TimedPlanner(CachedPlanner(inner.tolerant() if hasattr(inner, "tolerant") else inner))
            hit = (problem, model, planner)
        _WORKER.pop(config, None)
        _WORKER[config] = hit   # most recently used last
        older = [p for _, _, p in list(_WORKER.values())[:-LIVE_PLANNERS]]
    for p in older:   # outside the lock: a close waits for a call under way in another thread
        p.close()
    return hit


_WORLDS: dict[ProblemConfig, ProbabilityModel] = {}


def _load_world(config: ProblemConfig) -> ProbabilityModel:
    """The model the world of ``config`` follows: its ``world_model``, else the believed one (cached)."""
    problem, model, _ = _load(config)
    if config.world_model is None:
        return model
    with _WORKER_LOCK:
        hit = _WORLDS.get(config)
        if hit is None:
            from .model import load_model

            hit = _WORLDS[config] = (ProbabilityModel.default(problem) if config.world_model == "deterministic"
                                     and not Path(config.world_model).exists()
                                     else load_model(config.world_model, problem))
        return hit


def check_config(config: ProblemConfig) -> str | None:
    """Load ``config`` and plan it once from ``:init``: any error is the user's input, before a trial.

    Returns
    -------
    str or None
        Why the planner found no plan from ``:init``; None when it found one.

    Raises
    ------
    OlisipoError
        The files cannot be read, the model does not fit the problem, or the
        planner cannot plan the problem (an error, or an invalid plan).
    """
    problem, _, _ = _load(config)
    _load_world(config)
    from .planning import make_planner

    planner = make_planner(name=config.planner, plan_file=config.plan_file, command=config.planner_cmd,
                           timeout=config.planner_timeout, memory_mib=config.planner_memory)
    try:
        plan = planner.plan(problem)
    finally:
        planner.close()
    return None if plan is not None else (planner.last_failure or f"planner {planner.name} found no plan")


def starts_at_init(problem: GroundProblem, world: ProbabilityModel) -> bool:
    """Whether every trial's world starts in ``:init`` (its layer-0 belief is certain and agrees with it)."""
    return all(v in (0.0, 1.0) and (v == 1.0) == (f in problem.init) for f, v in world.initial.items())


def _run_chunk(config: ProblemConfig, dispatcher: str, trials: Sequence[int], seed: int,
               max_replans: int, max_happenings: int, options: tuple = (),
               plugins: tuple = ()) -> tuple[list[dict], dict]:
    """Run a chunk of trials in a worker; return their outcomes (as JSON) and the timing.

    ``options`` are the dispatcher's own; ``plugins`` the registry entries of the
    user's own modules that the task needs (:meth:`olisipo_pgm.registry.Registry.plugins`),
    registered here first: a worker process imports the package, not the user's modules.
    The world follows the configuration's world model; the dispatcher believes its model, or,
    for an oracle label (``olisipo@oracle``), the world's.
    """
    adopt(plugins)
    problem, believed, planner = _load(config)
    world = _load_world(config)
    base = oracle_base(dispatcher)
    model = world if base is not None else believed
    name = base or dispatcher
    stop = dask_task_cancelled()   # on a Dask worker: the client gone, the trial stops at its next happening
    timing = Timing()
    calls0, miss0, retries0, rejected0 = planner.calls, planner.misses, planner.retries, planner.rejected
    out = []
    stream = config.stream or config.name
    for k in trials:
        def make():
            return make_dispatcher(name, problem, model, planner, max_replans, max_happenings,
                                   **trial_options(name, dict(options), seed, stream, k))
        o = run_trial(problem, world, make, trial_seed(seed, stream, k), name=config.name,
                      trial=k, master_seed=seed, timing=timing, planner=planner, stop=stop)
        if base is not None:
            o = dataclasses.replace(o, dispatcher=dispatcher)
        out.append(o.to_json())
    timing.planner_calls = planner.calls - calls0
    timing.planner_misses = planner.misses - miss0
    timing.planner_retries = planner.retries - retries0
    timing.planner_rejected = planner.rejected - rejected0
    return out, timing.to_json()


def chunked(items: Sequence[int], size: int) -> list[list[int]]:
    """Split ``items`` into lists of at most ``size``.

    >>> chunked([1, 2, 3, 4, 5], 2)
    [[1, 2], [3, 4], [5]]
    """
    size = max(1, int(size))
    return [list(items[i:i + size]) for i in range(0, len(items), size)]


# ------------------------------------------------------------------------------------------------
# Summaries
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class ProblemSummary:
    """Every dispatcher's summary on one problem, and the ceiling where it was computed.

    Attributes
    ----------
    name : str
    dispatchers : Mapping[str, DispatcherSummary]
    ceiling : Ceiling or None
        The optimal policy's success probability on this problem (docs/MODEL.md section 7).
    """

    name: str
    dispatchers: Mapping[str, DispatcherSummary]
    ceiling: Ceiling | None = None

    def ratio(self, dispatcher: str) -> float | None:
        """The dispatcher's observed success rate over ``p_optimal_give_up`` (None without a ceiling)."""
        c = self.ceiling
        d = self.dispatchers.get(dispatcher)
        if c is None or c.p_optimal_give_up is None or not c.p_optimal_give_up or d is None or not d.trials:
            return None
        return d.rate / c.p_optimal_give_up

    def improvement(self, baseline: str = "esterel", ours: str = "olisipo") -> tuple[float, float] | None:
        """Table 1's improvement interval of ``ours`` over ``baseline`` (None if either is missing)."""
        if ours not in self.dispatchers or baseline not in self.dispatchers:
            return None
        return improvement_interval(self.dispatchers[ours].wilson, self.dispatchers[baseline].wilson)

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"name": self.name,
                               "dispatchers": {k: v.to_json() for k, v in self.dispatchers.items()}}
        imp = self.improvement()
        if imp is not None:
            out["improvement"] = list(imp)
        if self.ceiling is not None:
            out["ceiling"] = self.ceiling.to_json()
            out["ratio_to_ceiling"] = {d: self.ratio(d) for d in self.dispatchers}
        return out


@dataclass(frozen=True, slots=True)
class Ceiling:
    """The ceiling of one configuration (:func:`olisipo_pgm.optimal.solve_optimum`), or why there is none.

    Attributes
    ----------
    p_optimal_give_up : float or None
        The best success probability of a policy that fails in dead ends, as every executor here does.
    horizon : int
        ``max_happenings``.
    states : int or None
    seconds : float
    error : str or None
        Why it was not computed (e.g. the problem is above the size limit).
    """

    p_optimal_give_up: float | None
    horizon: int
    states: int | None = None
    seconds: float = 0.0
    error: str | None = None

    def to_json(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_json(cls, obj: Mapping[str, Any]) -> Ceiling:
        return cls(obj.get("p_optimal_give_up"), int(obj["horizon"]), obj.get("states"),
                   float(obj.get("seconds", 0.0)), obj.get("error"))


def compute_ceiling(config: ProblemConfig, horizon: int) -> Ceiling:
    """Solve the give-up ceiling of ``config`` (in this process); a problem too large gets its reason.

    Raises
    ------
    OlisipoError
        On a file that cannot be read (a problem above the size limit is not an error).
    """
    from .optimal import OptimumTooLargeError, solve_optimum

    problem, _, _ = _load(config)
    model = _load_world(config)   # the ceiling is the optimum of the world, whatever the dispatchers believe
    try:
        r = solve_optimum(problem, model, horizon=horizon, give_up=True, keep_policy=False)
    except OptimumTooLargeError as exc:
        return Ceiling(None, horizon, None, 0.0, str(exc))
    return Ceiling(r.p_optimal_give_up, horizon, r.states, r.seconds)


def summarise(outcomes: Iterable[TrialOutcome], problems: Sequence[str] | None = None,
              dispatchers: Sequence[str] | None = None,
              ceilings: Mapping[str, Ceiling] | None = None) -> list[ProblemSummary]:
    """Group outcomes by problem and dispatcher (in the given orders, else first-seen) and summarise them.

    ``ceilings`` (by problem name) are attached to the summaries they belong to.
    """
    groups: dict[str, dict[str, list[tuple[bool, int, int]]]] = {}
    for o in outcomes:
        groups.setdefault(o.problem, {}).setdefault(o.dispatcher, []).append((o.success, o.replans, o.happenings))
    names = list(problems) if problems is not None else list(groups)
    out = []
    for n in names:
        g = groups.get(n, {})
        ds = list(dispatchers) if dispatchers is not None else list(g)
        out.append(ProblemSummary(n, {d: summarise_outcomes(g.get(d, [])) for d in ds},
                                  None if ceilings is None else ceilings.get(n)))
    return out


@dataclass(frozen=True, slots=True)
class ExperimentResult:
    """What :func:`run_experiment` returns: the summaries, the outcomes file and the timing."""

    summaries: tuple[ProblemSummary, ...]
    outcomes: tuple[TrialOutcome, ...]
    results_file: Path
    ran: int                 # trials run now (the others came from the file)
    seconds: float           # wall-clock time of this run
    timing: Timing           # summed over the trials run now

    def to_json(self) -> dict[str, Any]:
        return {"problems": [s.to_json() for s in self.summaries]}


def run_experiment(configs: Sequence[ProblemConfig], dispatchers: Sequence[str] = ("olisipo", "esterel"),
                   trials: int = 100, seed: int = 0, workers: int = 1, backend: str = "loky",
                   scheduler: str | None = None, out: str | Path = "olisipo-results", resume: bool = False,
                   overwrite: bool = False, max_replans: int = 10, max_happenings: int = 200,
                   chunk_size: int | None = None,
                   progress: Callable[[int], None] | None = None, ceiling: bool = False,
                   dispatcher_options: Mapping[str, Any] | None = None,
                   on_outcomes: Callable[[Sequence[TrialOutcome]], None] | None = None,
                   dask_timeout: float = 10.0, oracles: bool | None = None) -> ExperimentResult:
    """Run ``trials`` trials of every dispatcher on every configuration; write and summarise them.

    Parameters
    ----------
    configs : sequence of ProblemConfig
    dispatchers : sequence of str
        Names from :data:`DISPATCHERS`.  When a configuration's world follows a model of its own
        (``ProblemConfig.world_model``), every dispatcher also runs as its oracle, believing the
        world's model, under the label ``NAME@oracle`` (:func:`olisipo_pgm.dispatch.oracle_label`),
        on the same trial streams; both models go to ``settings.json``.
    trials : int
        Trials per dispatcher per problem.
    seed : int
        The master seed (see :func:`trial_seed`).
    workers : int
        Parallel worker processes; 1 runs in this process.
    backend : {"loky", "dask"}
        joblib backend; ``dask`` needs ``scheduler`` (a distributed scheduler address)
        or an existing ``distributed.Client``.
    scheduler : str, optional
        Address of a Dask scheduler, e.g. ``tcp://10.0.0.1:8786``.
    dask_timeout : float
        Seconds to wait for a connection to ``scheduler``; an unreachable scheduler is an
        :class:`InputError`.
    out : path
        Results directory; outcomes go to ``out/trials.jsonl``.
    resume : bool
        Keep the outcomes already in the file and run only the missing trials.
    overwrite : bool
        Start afresh even if the file holds outcomes.
    max_replans, max_happenings : int
        The dispatchers' budgets (docs/MODEL.md §5).
    chunk_size : int, optional
        Trials per task (default: a quarter of a worker's share, at most 25, so an interrupt
        loses little and tasks stay large enough for process overhead not to matter).
    progress : callable, optional
        Called with the number of trials each time a chunk finishes.
    on_outcomes : callable, optional
        Called with the new outcomes each time a chunk finishes (a progress bar's successes).
    ceiling : bool
        Also compute each configuration's ceiling (the optimal policy's
        ``p_optimal_give_up``, docs/MODEL.md section 7) and attach it to the
        summaries; kept in ``out/ceiling.json``.  Exact value iteration: about a
        second for SF3, minutes for AF3; a problem above the size limit gets
        no ceiling, with the reason.
    dispatcher_options : mapping, optional
        Options for the dispatchers that take them: ``{"budget": 1.0}`` for every
        dispatcher whose factory takes ``budget`` (seconds per PGen call), or
        ``{"olisipo-plus.rollouts": 64}`` for one (see
        :func:`olisipo_pgm.dispatch.options_for`); recorded in ``settings.json``.
    oracles : bool, optional
        Whether to run every dispatcher as its oracle too on the configurations whose world
        follows a model of its own (None: yes when one does; False for runs whose oracle is
        one of their configurations, as ``--misspecify``'s σ = 0).

    Raises
    ------
    InputError
        On an unknown dispatcher, a results file holding outcomes while neither
        ``resume`` nor ``overwrite`` is given, or one made with other settings;
        on a results folder another run holds (see :func:`results_lock`), that
        cannot be written, or whose files are damaged (:func:`read_outcomes`).

    Notes
    -----
    The results folder is locked for the whole run.  Every rewrite of a file
    in it (the one ``resume`` does first to drop a torn last line, an
    ``overwrite``, ``settings.json``) goes to a temporary file renamed over
    the old one (:func:`write_atomic`); outcomes are appended and fsynced per
    chunk.  A run killed at any point therefore leaves every outcome written
    before it, at most one torn last line, and a folder that ``resume``
    completes to exactly the outcomes of an uninterrupted run.
    """
    for d in dispatchers:
        DISPATCHERS.lookup(d)
    check_options(dispatchers, dispatcher_options or {})
    if len(set(dispatchers)) != len(dispatchers):
        raise InputError("a dispatcher is named twice: " + ", ".join(dispatchers))
    if backend not in ("loky", "dask"):
        raise InputError(f"unknown backend {backend!r}: expected loky or dask")
    names = [c.name for c in configs]
    if len(set(names)) != len(names):
        raise InputError("two problem configurations have the same name: " + ", ".join(names))
    # docs/MODEL.md section 8: an error in the user's input (a file, a model that does not fit, a
    # planner that cannot plan the problem at all) stops the run before its first trial; inside
    # the trials a failing planner is "no plan" for that call.
    for c in configs:
        why = check_config(c)
        if why is not None and starts_at_init(_load(c)[0], _load_world(c)):
            # every trial would fail at its first planner call (its world starts in :init): refused, as
            # a planner that cannot plan the problem at all is, instead of a table of failures
            raise PlannerError(f"no plan found for {c.name} from :init ({why}): every trial would fail at"
                               " its first plan, so none was run (try another --planner or a longer"
                               " --planner-timeout)")
    with results_lock(out) as outdir:
        path = outdir / "trials.jsonl"
        settings = {"seed": int(seed), "max_replans": max_replans, "max_happenings": max_happenings}
        options = tuple(sorted((dispatcher_options or {}).items()))
        if options:   # recorded only when given, so that earlier results folders still resume
            settings["dispatcher_options"] = dict(options)
        # docs/MODEL.md section 10: a world that differs from the belief records both models (and
        # runs every dispatcher as an oracle too); recorded only then, as the options are.
        wrong = any(c.world_model is not None for c in configs)
        if wrong:
            settings["models"] = {c.name: c.model for c in configs}
            settings["world_models"] = {c.name: c.world_model for c in configs}
        if any(c.stream is not None for c in configs):
            settings["streams"] = {c.name: c.stream or c.name for c in configs}
        with_oracles = wrong if oracles is None else bool(oracles) and wrong
        runs = list(dispatchers) + ([oracle_label(d) for d in dispatchers] if with_oracles else [])
        meta_path = outdir / "settings.json"
        old = read_outcomes(path)
        if old and not (resume or overwrite):
            raise InputError(f"{len(old)} trial outcomes already there: pass --resume to continue them or"
                             " --overwrite to start afresh (or choose another --out)", str(path))
        if old and resume:
            prev = _read_settings(meta_path)
            if prev is not None and ({k: prev.get(k) for k in settings} != settings
                                     or any(prev.get(k) != settings.get(k) for k in ("world_models", "streams"))
                                     or (prev.get("dispatcher_options") or {})
                                     != (settings.get("dispatcher_options") or {})):
                raise InputError(f"cannot resume: the results were made with {prev}, this run asks for"
                                 f" {settings}", str(meta_path))
        kept = old if resume else []
        other = sorted({o.seed for o in kept} - {int(seed)})
        if other:   # a folder without settings.json, from before they were recorded
            raise InputError(f"cannot resume: the results hold trials of seed {other[0]}, this run asks for"
                             f" seed {seed}", str(path))
        old = kept
        done = {_outcome_key(o) for o in old}
        workers = max(1, int(workers))
        if chunk_size is None:
            chunk_size = max(1, min(25, math.ceil(trials / (4 * workers))))
        tasks = []
        by_config = {c.name: c for c in configs}
        # Interleave problems and dispatchers so that progress and partial results are even.
        per = []
        for c in configs:
            for d in runs:
                if oracle_base(d) is not None and c.world_model is None:
                    continue
                todo = [k for k in range(trials) if (c.name, d, k) not in done]
                per.append([(c, d, ch) for ch in chunked(todo, chunk_size)])
        while any(per):
            for lst in per:
                if lst:
                    tasks.append(lst.pop(0))
        timing = Timing()
        t0 = time.perf_counter()
        ran = 0
        new: list[TrialOutcome] = []
        # The outcomes first (a fresh run empties the file before the settings change, so a crash in
        # between never pairs old outcomes with new settings), then the settings; both atomically.
        writer = _ResultsWriter(path, kept, resume)
        try:
            write_atomic(meta_path, json.dumps(settings) + "\n")
            own = {d: tuple(sorted(options_for(oracle_base(d) or d, dict(options)).items())) for d in runs}
            from .planning import PLANNERS

            plugins = DISPATCHERS.plugins(dispatchers) + PLANNERS.plugins(c.planner for c in configs if c.planner)
            for rows, tj in _execute(tasks, seed, max_replans, max_happenings, workers, backend,
                                     (scheduler, dask_timeout), own, plugins):
                added = writer.append(rows)
                new.extend(added)
                timing.add(Timing(**{k: tj[k] for k in tj}))
                ran += len(added)
                if progress is not None:
                    progress(len(rows))
                if on_outcomes is not None:
                    on_outcomes(added)
        finally:
            writer.close()
        seconds = time.perf_counter() - t0
        allout = old + new
        allout.sort(key=lambda o: (names.index(o.problem) if o.problem in by_config else len(names),
                                   runs.index(o.dispatcher) if o.dispatcher in runs else 99,
                                   o.trial))
        wanted = [o for o in allout
                  if o.problem in by_config and o.dispatcher in runs and o.trial < trials]
        ceilings = _ceilings(configs, outdir, max_happenings) if ceiling else None
    summaries = tuple(summarise(wanted, names, runs, ceilings))
    return ExperimentResult(summaries, tuple(wanted), path, ran, seconds, timing)


def _ceilings(configs: Sequence[ProblemConfig], outdir: Path, horizon: int) -> dict[str, Ceiling]:
    """The ceiling of every configuration, kept in ``OUT/ceiling.json`` so that a resume reuses it."""
    path = outdir / "ceiling.json"
    known: dict[str, Any] = {}
    if path.exists() or path.is_symlink():
        check_regular(path, "the ceilings (JSON)")
        try:
            known = json.loads(path.read_text())
        except (json.JSONDecodeError, UnicodeDecodeError):
            known = {}
    out = {}
    for c in configs:
        # the ceiling depends on the world alone: configurations that differ only in their belief share it
        key = json.dumps([c.stream or c.name, c.domain, c.problem,
                          c.model if c.world_model is None else c.world_model, horizon])
        hit = known.get(key)
        out[c.name] = Ceiling.from_json(hit) if hit is not None else compute_ceiling(c, horizon)
        known[key] = out[c.name].to_json()
    write_atomic(path, json.dumps(known, indent=1, sort_keys=True) + "\n", "the ceilings")
    return out


def _connect(client_class, scheduler: str, timeout: float):
    """A ``distributed.Client`` of ``scheduler``, connected within ``timeout`` seconds, or an InputError.

    distributed's own ``timeout`` bounds the TCP connection, not the handshake:
    a listener that never answers keeps ``Client()`` waiting for ever.  So the
    client is built in a daemon thread that this one waits for at most
    ``timeout`` seconds (plus one); a thread that is still waiting is left behind.
    """
    import threading

    box: dict[str, Any] = {}

    def connect() -> None:
        try:
            box["client"] = client_class(scheduler, timeout=timeout)
        except BaseException as exc:   # noqa: BLE001 - reported below, in this thread
            box["error"] = exc

    thread = threading.Thread(target=connect, name="olisipo-dask-connect", daemon=True)
    thread.start()
    thread.join(timeout + 1.0)
    if "client" in box:
        return box["client"]
    exc = box.get("error")
    why = "no answer" if exc is None else (str(exc).strip().splitlines() or [type(exc).__name__])[0]
    raise InputError(f"--scheduler: cannot connect to a Dask scheduler at {scheduler} within {timeout:g} s:"
                     f" {why}")


def _execute(tasks, seed, max_replans, max_happenings, workers, backend, scheduler, options, plugins) -> Iterator:
    """Yield ``(rows, timing)`` per chunk as chunks finish; ``scheduler`` is ``(address, connect timeout)``.

    ``options`` maps each dispatcher to its options; ``plugins`` go with every task (see :func:`_run_chunk`).
    """
    scheduler, connect_timeout = scheduler
    if not tasks:
        return
    if workers == 1 and backend == "loky":
        for c, d, ch in tasks:
            yield _run_chunk(c, d, ch, seed, max_replans, max_happenings, options[d], plugins)
        return
    from joblib import Parallel, delayed, parallel_config

    calls = (delayed(_run_chunk)(c, d, ch, seed, max_replans, max_happenings, options[d], plugins)
             for c, d, ch in tasks)
    if backend == "dask":
        client = None
        try:
            from distributed import Client, get_client
        except ImportError:
            raise InputError("the dask backend needs dask[distributed]: pip install 'olisipo_pgm[dask]'") from None
        if scheduler is not None:
            client = _connect(Client, scheduler, connect_timeout)
        else:
            try:
                get_client()
            except ValueError:
                raise InputError("the dask backend needs --scheduler ADDRESS (or a running distributed"
                                 " Client)") from None
        try:
            with parallel_config(backend="dask"):
                yield from Parallel(n_jobs=-1, return_as="generator_unordered")(calls)
        finally:
            if client is not None:
                client.close()
        return
    # Every worker watches this process and ends within WATCH_INTERVAL of its death, however it dies
    # (olisipo_pgm.supervision): loky itself notices only between tasks.
    with parallel_config(backend="loky", n_jobs=workers, initializer=watch_parent,
                         initargs=(os.getpid(),)):
        yield from Parallel(n_jobs=workers, return_as="generator_unordered")(calls)
