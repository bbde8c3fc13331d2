"""Olisipo-learn: Olisipo whose model is a Beta posterior, updated from every observation (docs/MODEL.md §10).

A robot's probabilities are not known; what it observes while it works tells
them.  :class:`Posterior` keeps a conjugate Beta(α, β) for every parameter of
docs/MODEL.md section 2 that decisions use -- ``success(a)`` of every action,
``effect(a, f)`` of every effect, ``appear(f)`` and ``disappear(f)`` of every
fact -- and counts each observation exactly as :func:`olisipo_pgm.fit.fit_model`
counts a trace line (docs/MODEL.md section 4 says how the world draws them):

- a start (or instantaneous action) whose conditions held before it: one
  trial of ``success(a)``, a hit if it succeeded;
- after a successful happening, each fact it affects: one trial of
  ``effect(a, f)``, a hit if the fact took the effect's value;
- every other fact, true before: one trial of ``disappear(f)`` (a hit if it is
  false after); false before: one trial of ``appear(f)``.

The prior is the believed model with ``pseudo_count`` pseudo-observations:
α = c·p, β = c·(1 − p).  A believed 0 or 1 stays certain until the world
contradicts it (α or β is 0; the first hit against it moves the mean off the
bound).  The layer-0 belief is not learned: PGen and PExec start from the
observed state, never from it.

:class:`LearningExecutor` is Olisipo (:class:`~olisipo_pgm.executor.OlisipoExecutor`)
with its model replaced, at every PGen call, by the posterior's mean (the
default) or by one Thompson draw from it (``thompson=True``); PExec uses no
probability.  Registered as ``olisipo-learn``: in ``olisipo experiment`` each
trial starts from the prior (trials are independent there); :func:`run_chains`
carries the posterior over the trials of R seeded chains of T trials each -- a
robot keeps its experience -- and splits the chains among workers, so the
results do not depend on their number.

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem
>>> b = bundled("sf3/p1")
>>> problem = load_problem(*b.pddl_paths())
>>> prior = uniform_model(problem, success=0.9, effect=0.9, appear=0.01, disappear=0.05)
>>> post = Posterior(problem, prior, pseudo_count=2.0)
>>> a = "(go_maintain_machine m1)"
>>> post.mean_model().success(a)
0.9
>>> h = problem.happening("start (go_maintain_machine m1)")
>>> post.observe(problem.init, h, False, problem.init)     # a failed start: success(a) learns a miss
>>> round(post.mean_model().success(a), 4), post.observations
(0.6, 1)
"""

from __future__ import annotations

import math
import time
import zlib
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from .dispatch import (DEFAULT_MAX_HAPPENINGS, DEFAULT_MAX_REPLANS, DEFAULT_PGEN_NODES, Decision, Observation,
                       oracle_label)
from .errors import InputError
from .executor import OlisipoExecutor
from .fit import count_observation, ground_parameters
from .model import ProbabilityModel
from .pddl import GroundProblem
from .search import PGen, SearchResult

__all__ = ["Posterior", "LearningExecutor", "uniform_model", "DEFAULT_PSEUDO_COUNT", "ChainResult", "run_chains",
           "chain_seed", "Observation"]

#: The prior's weight in pseudo-observations (docs/MODEL.md §10): small, so that a wrong belief is
#: outweighed after a few trials, and more than one, so that one observation does not swing a mean to 0 or 1.
DEFAULT_PSEUDO_COUNT = 2.0


def uniform_model(problem: GroundProblem, success: float, effect: float, appear: float,
                  disappear: float) -> ProbabilityModel:
    """The model with one value per kind of parameter for every action, effect and fact of ``problem``."""
    successes = {a: success for a in problem.actions}
    effects = {(a.name, lit.fact): effect for a in problem.actions.values()
               for lit in (*a.start_effects, *a.end_effects)}
    return ProbabilityModel(successes=successes, effects=effects, appears={f: appear for f in problem.facts},
                            disappears={f: disappear for f in problem.facts}, init=problem.init,
                            source=f"<uniform success {success:g}, effect {effect:g}, appear {appear:g},"
                                   f" disappear {disappear:g}>")


class Posterior:
    """Beta(α, β) posteriors of every success, effect, appear and disappear parameter of a problem.

    Parameters
    ----------
    problem : GroundProblem
    prior : ProbabilityModel
        The believed model: the prior means.
    pseudo_count : float
        The prior's weight c (α = c·p, β = c·(1 − p)); positive.

    Attributes
    ----------
    keys : list of (kind, action or fact, fact or None)
        The parameters (:func:`olisipo_pgm.fit.ground_parameters`).
    alpha0, beta0 : numpy arrays
        The prior's pseudo-counts, one entry per parameter; :attr:`alpha` and :attr:`beta`
        add the hits and misses.
    observations : int
        Happenings counted.
    """

    def __init__(self, problem: GroundProblem, prior: ProbabilityModel, pseudo_count: float = DEFAULT_PSEUDO_COUNT):
        if not (math.isfinite(pseudo_count) and pseudo_count > 0):
            raise InputError(f"pseudo_count: expected a positive number, found {pseudo_count!r}")
        self.problem = problem
        self.prior = prior
        self.pseudo_count = float(pseudo_count)
        self.keys = ground_parameters(problem)
        self.index = {k: i for i, k in enumerate(self.keys)}
        p = np.array([self._value(prior, k) for k in self.keys], dtype=float)
        self.alpha0 = self.pseudo_count * p
        self.beta0 = self.pseudo_count * (1.0 - p)
        self._hits = [0] * len(self.keys)
        self._misses = [0] * len(self.keys)
        self.observations = 0
        self.version = 0
        self._pending: dict = {}        # observation -> times seen since the last reading (observe)

    @property
    def alpha(self) -> np.ndarray:
        """The prior's α plus the hits, per parameter."""
        self._settle()
        return self.alpha0 + np.array(self._hits, dtype=float)

    @property
    def beta(self) -> np.ndarray:
        """The prior's β plus the misses, per parameter."""
        self._settle()
        return self.beta0 + np.array(self._misses, dtype=float)

    def counts(self) -> dict[tuple[str, str, str | None], tuple[int, int]]:
        """Hits and trials per parameter, as :func:`olisipo_pgm.fit.fit_model` counts them (``k``, ``n``)."""
        self._settle()
        return {k: (h, h + m) for k, h, m in zip(self.keys, self._hits, self._misses)}

    @staticmethod
    def _value(model: ProbabilityModel, key) -> float:
        kind, name, fact = key
        if kind == "success":
            return model.success(name)
        if kind == "effect":
            return model.effect(name, fact)
        return model.appear(name) if kind == "appear" else model.disappear(name)

    def observe(self, before: frozenset[str], happening, succeeded: bool, after: frozenset[str]) -> None:
        """Count one dispatched happening: the true facts before it, its outcome and the true facts after it.

        The observation is tallied by what it is -- (before, happening, outcome, after) -- and its
        hits and misses are added when the posterior is next read (:meth:`_settle`), once per
        distinct observation with its multiplicity.  The counts are the same integers as counting
        each observation on arrival; a decision only pays for a dictionary update, and a state the
        robot meets again is counted once per reading instead of once per visit.
        """
        key = (frozenset(before), happening, bool(succeeded), frozenset(after))
        pending = self._pending
        pending[key] = pending.get(key, 0) + 1
        self.observations += 1
        self.version += 1

    def _settle(self) -> None:
        """Add the hits and misses of the observations tallied since the last reading."""
        if not self._pending:
            return
        hits, misses = self._hits, self._misses
        for key, times in self._pending.items():
            hit, miss = self._increments(*key)
            for i in hit:
                hits[i] += times
            for i in miss:
                misses[i] += times
        self._pending.clear()

    def _increments(self, before: frozenset[str], happening, succeeded: bool,
                    after: frozenset[str]) -> tuple[tuple[int, ...], tuple[int, ...]]:
        """The parameters one observation counts as hits, and those it counts as misses."""
        hit: list[int] = []
        miss: list[int] = []
        index = self.index
        for key, h in count_observation(self.problem, before, happening, succeeded, after):
            (hit if h else miss).append(index[key])
        return tuple(hit), tuple(miss)

    def means(self) -> np.ndarray:
        """The posterior means α / (α + β)."""
        a, b = self.alpha, self.beta
        return a / (a + b)

    def sample(self, rng: np.random.Generator) -> np.ndarray:
        """One Thompson draw of every parameter (a parameter with α or β at 0 stays at its bound)."""
        a, b = self.alpha, self.beta
        out = a / (a + b)
        free = (a > 0) & (b > 0)
        out[free] = rng.beta(a[free], b[free])
        return out

    def model(self, values: np.ndarray | None = None) -> ProbabilityModel:
        """The ProbabilityModel of ``values`` (default: the posterior means)."""
        v = self.means() if values is None else values
        successes, effects, appears, disappears = {}, {}, {}, {}
        for (kind, name, fact), x in zip(self.keys, v.tolist()):
            if kind == "success":
                successes[name] = x
            elif kind == "effect":
                effects[(name, fact)] = x
            elif kind == "appear":
                appears[name] = x
            else:
                disappears[name] = x
        return ProbabilityModel(successes=successes, effects=effects, appears=appears, disappears=disappears,
                                initial=self.prior.initial, init=self.problem.init, source="<posterior>")

    def mean_model(self) -> ProbabilityModel:
        return self.model()


class LearningExecutor(OlisipoExecutor):
    """Olisipo with a learned model: every observation updates a :class:`Posterior`, every PGen call uses it.

    Parameters
    ----------
    problem, model, planner, max_replans, max_happenings, budget, max_nodes
        As :class:`~olisipo_pgm.executor.OlisipoExecutor`; ``model`` is the prior's mean.
    pseudo_count : float
        The prior's weight (:data:`DEFAULT_PSEUDO_COUNT`).
    thompson : bool
        Each PGen call uses one draw from the posterior instead of its mean.
    seed : int
        The seed of the Thompson draws (unused for the mean).
    posterior : Posterior, optional
        Experience carried over from earlier trials (a chain, :func:`run_chains`); a fresh one
        from ``model`` by default.
    rng : numpy Generator, optional
        The Thompson draws' stream, carried over with ``posterior``.

    Attributes
    ----------
    learn_seconds : float
        Time spent counting observations and building models from the posterior.
    """

    name = "olisipo-learn"

    @classmethod
    def create(cls, problem: GroundProblem, model: ProbabilityModel, planner, *,
               max_replans: int = DEFAULT_MAX_REPLANS, max_happenings: int = DEFAULT_MAX_HAPPENINGS,
               budget: float | None = None, max_nodes: int | None = DEFAULT_PGEN_NODES,
               pseudo_count: float = DEFAULT_PSEUDO_COUNT, thompson: bool = False,
               seed: int = 0) -> LearningExecutor:
        """The registry's factory (:mod:`olisipo_pgm.dispatch`)."""
        return cls(problem, model, planner, max_replans=max_replans, max_happenings=max_happenings,
                   budget=budget, max_nodes=max_nodes, pseudo_count=pseudo_count, thompson=thompson, seed=seed)

    def __init__(self, problem: GroundProblem, model: ProbabilityModel, planner,
                 max_replans: int = DEFAULT_MAX_REPLANS, max_happenings: int = DEFAULT_MAX_HAPPENINGS,
                 budget: float | None = None, max_nodes: int | None = DEFAULT_PGEN_NODES,
                 pseudo_count: float = DEFAULT_PSEUDO_COUNT, thompson: bool = False, seed: int = 0,
                 posterior: Posterior | None = None, rng: np.random.Generator | None = None):
        self.posterior = posterior if posterior is not None else Posterior(problem, model, pseudo_count)
        self.thompson = bool(thompson)
        self.rng = rng if rng is not None else np.random.default_rng(seed)
        super().__init__(problem, self.posterior.model(), planner, max_replans=max_replans,
                         max_happenings=max_happenings, budget=budget, max_nodes=max_nodes)
        self.learn_seconds = 0.0
        self._before: frozenset[str] | None = None
        self._model_version = self.posterior.version
        self._fresh_pgen = False

    def next(self, observation: Observation) -> Decision:
        obs = observation
        if obs.last is not None and self._before is not None:
            t0 = time.perf_counter()
            self.posterior.observe(self._before, obs.last, bool(obs.succeeded), obs.state)
            self.learn_seconds += time.perf_counter() - t0
        self._before = frozenset(obs.state)
        return super().next(obs)

    def _refresh(self) -> bool:
        """Make ``self.model`` the current belief (mean, or a new Thompson draw); whether it changed."""
        post = self.posterior
        if not self.thompson and post.version == self._model_version:
            return False
        t0 = time.perf_counter()
        self.model = post.model(post.sample(self.rng) if self.thompson else None)
        self._model_version = post.version
        self.learn_seconds += time.perf_counter() - t0
        return True

    def _use_plan(self, plan) -> None:
        self._refresh()
        super()._use_plan(plan)        # PGen of the new plan, built on the current belief
        self._fresh_pgen = True

    def _search(self, state: frozenset[str], executing: frozenset[str],
                hints: Iterable[Sequence[int]], floors: Iterable[Sequence[int]] = ()) -> SearchResult:
        if self._fresh_pgen:
            self._fresh_pgen = False
        elif self._refresh():
            # the belief changed since PGen was built: a PGen of the current one (its caches and the
            # previous Γ's floors were computed under the old belief, so they are not reused)
            t0 = time.perf_counter()
            self._pgen = PGen(self.problem, self.model, self.relaxed_graph)
            self.learn_seconds += time.perf_counter() - t0
            floors = ()
        return super()._search(state, executing, hints, floors)


# ------------------------------------------------------------------------------------------------
# Chains: the posterior carried over between trials
# ------------------------------------------------------------------------------------------------


def chain_seed(seed: int, name: str, chain: int, trial: int) -> np.random.SeedSequence:
    """The world's stream of trial ``trial`` of chain ``chain`` (every dispatcher of a chain gets it)."""
    return np.random.SeedSequence(int(seed), spawn_key=(zlib.crc32(name.encode()), 1 << 20 | int(chain), int(trial)))


@dataclass(frozen=True, slots=True)
class ChainResult:
    """The trials of R chains of T trials: ``success[r, t]``, and where the time went.

    ``median_decision[r]`` is the median over chain r's decisions (``next`` calls) of their time,
    the planner's included (the planner is cached per observed state); ``decision_seconds[r]``
    their sum, so that the mean is ``decision_seconds / decisions``; ``planner_seconds[r]`` the part
    of that sum spent in the planner (cache misses: a mode that reaches new states pays for them).
    """

    name: str
    dispatcher: str
    success: np.ndarray
    happenings: np.ndarray
    decisions: np.ndarray
    seconds: np.ndarray
    median_decision: np.ndarray
    decision_seconds: np.ndarray
    planner_seconds: np.ndarray

    def to_json(self) -> dict:
        return {"name": self.name, "dispatcher": self.dispatcher, "success": self.success.astype(int).tolist(),
                "happenings": self.happenings.tolist(), "decisions": self.decisions.tolist(),
                "seconds": self.seconds.tolist(), "median_decision": self.median_decision.tolist(),
                "decision_seconds": self.decision_seconds.tolist(), "planner_seconds": self.planner_seconds.tolist()}


class _Timed:
    """A dispatcher wrapper that times every decision."""

    def __init__(self, inner):
        self.inner = inner
        self.times: list[float] = []

    def __getattr__(self, name):
        return getattr(self.inner, name)

    def next(self, observation):
        t0 = time.perf_counter()
        try:
            return self.inner.next(observation)
        finally:
            self.times.append(time.perf_counter() - t0)


def _run_chain(config, chain: int, trials: int, seed: int, mode: str, uniform, pseudo_count: float,
               max_replans: int, max_happenings: int) -> tuple[list[bool], list[int], int, float, float, float,
                                                                       float]:
    """Run one chain in this process: ``mode`` is ``mean``, ``thompson``, ``fixed`` (no learning) or ``oracle``."""
    from .experiment import _load, _load_world, run_trial

    problem, believed, planner = _load(config)
    world = _load_world(config)
    prior = believed if uniform is None else uniform_model(problem, *uniform)
    post = Posterior(problem, prior, pseudo_count) if mode in ("mean", "thompson") else None
    rng = np.random.default_rng(np.random.SeedSequence(int(seed), spawn_key=(zlib.crc32(config.name.encode()),
                                                                              2 << 20 | int(chain))))
    succ, haps, times = [], [], []
    planner0 = getattr(planner, "seconds", 0.0)
    t_all = time.perf_counter()
    for t in range(trials):
        def make():
            if post is not None:
                d = LearningExecutor(problem, prior, planner, max_replans=max_replans, max_happenings=max_happenings,
                                     thompson=mode == "thompson", posterior=post, rng=rng)
            else:
                d = OlisipoExecutor(problem, world if mode == "oracle" else prior, planner,
                                    max_replans=max_replans, max_happenings=max_happenings)
            made.append(_Timed(d))
            return made[-1]
        made: list = []
        o = run_trial(problem, world, make, chain_seed(seed, config.name, chain, t), name=config.name, trial=t,
                      master_seed=seed)
        succ.append(bool(o.success))
        haps.append(int(o.happenings))
        times.extend(made[0].times)
    return (succ, haps, len(times), time.perf_counter() - t_all, float(np.median(times)) if times else 0.0,
            float(sum(times)), getattr(planner, "seconds", 0.0) - planner0)


def run_chains(config, chains: int, trials: int, seed: int = 0, mode: str = "mean",
               uniform: tuple[float, float, float, float] | None = None,
               pseudo_count: float = DEFAULT_PSEUDO_COUNT, workers: int = 1,
               max_replans: int = DEFAULT_MAX_REPLANS, max_happenings: int = DEFAULT_MAX_HAPPENINGS,
               first: int = 0) -> ChainResult:
    """Run ``chains`` independent chains of ``trials`` trials each; the workers split the chains.

    Parameters
    ----------
    config : ProblemConfig
        The world follows its world model (its model without one).
    mode : {"mean", "thompson", "fixed", "oracle"}
        ``olisipo-learn`` with the posterior's mean or Thompson draws, carried over the chain's
        trials; Olisipo believing the prior without learning (``fixed``); Olisipo believing
        the world's model (``oracle``).  Every mode gets the same world streams
        (:func:`chain_seed`), so their chains are comparable trial by trial.
    uniform : (success, effect, appear, disappear), optional
        Believe :func:`uniform_model` of these values (the prior); default the configuration's model.
    workers : int
        Processes (loky); each chain runs whole in one of them, so the results do not depend on it.
    first : int
        The first chain's number: chains ``first`` … ``first + chains - 1`` (a chain's streams
        depend on its number only, so a run can be split).
    """
    if mode not in ("mean", "thompson", "fixed", "oracle"):
        raise InputError(f"mode: expected mean, thompson, fixed or oracle, found {mode!r}")
    args = (trials, seed, mode, None if uniform is None else tuple(float(x) for x in uniform), pseudo_count,
            max_replans, max_happenings)
    if workers <= 1:
        rows = [_run_chain(config, r, *args) for r in range(first, first + chains)]
    else:
        import os

        from joblib import Parallel, delayed, parallel_config

        from .supervision import watch_parent

        # as in the experiment's pool: every worker ends when this process does, however it ends
        with parallel_config(backend="loky", n_jobs=workers, initializer=watch_parent, initargs=(os.getpid(),)):
            rows = Parallel(n_jobs=workers)(delayed(_run_chain)(config, r, *args)
                                            for r in range(first, first + chains))
    name = {"mean": "olisipo-learn", "thompson": "olisipo-learn (Thompson)", "fixed": "olisipo",
            "oracle": oracle_label("olisipo")}[mode]
    return ChainResult(config.name, name, np.array([r[0] for r in rows], dtype=bool),
                       np.array([r[1] for r in rows], dtype=int), np.array([r[2] for r in rows]),
                       np.array([r[3] for r in rows]), np.array([r[4] for r in rows]),
                       np.array([r[5] for r in rows]), np.array([r[6] for r in rows]))

