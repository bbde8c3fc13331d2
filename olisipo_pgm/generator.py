"""Generated problems: factory domains with ``m`` machines and random probability files.

The paper's factory domains (Simple Factory Robot, SF, and Advanced Factory
Robot, AF) come with three machines; this module writes the same domains for
any number of machines, and draws random probability models (docs/MODEL.md
section 2) for any ground problem, in both file formats of docs/MODEL.md section 6.
The benchmark of the search and the experiments use it to see how the cost of
PGen and the success rates grow with the plan.

Everything is seeded: the same arguments always give the same text.

Examples
--------
>>> print(factory_problem("sf", 2))  # doctest: +NORMALIZE_WHITESPACE
(define (problem sf2)
(:domain factory_robot)
(:objects m1 m2 - machine)
(:init
    (machine_is_working m1)
    (machine_is_working m2)
)
(:goal (and
    (machine_is_maintained m1)
    (machine_is_maintained m2)
))
)
>>> import tempfile
>>> with tempfile.TemporaryDirectory() as d:
...     g = write_factory(d, "af", 4, configs=2, seed=7)
...     from olisipo_pgm.pddl import load_problem
...     from olisipo_pgm.model import load_model
...     p = load_problem(g.domain, g.problem)
...     m = load_model(g.models[1], p)
...     len(p.actions), [path.name for path in g.models]
(20, ['p1.yaml', 'p2.yaml'])
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType

import numpy as np

from .errors import InputError
from .files import write_atomic, write_failure
from .model import ProbabilityModel, dump_model_yaml
from .pddl import GroundProblem

__all__ = [
    "FACTORY_KINDS",
    "ModelRanges",
    "GeneratedProblem",
    "factory_domain",
    "factory_problem",
    "random_model",
    "dump_model_text",
    "write_models",
    "write_factory",
]

FACTORY_KINDS = ("sf", "af")

_SF_DOMAIN = """\
(define (domain factory_robot)
(:requirements :strips :typing :durative-actions)
(:types machine)
(:predicates
    (machine_is_maintained ?m - machine)
    (machine_is_working ?m - machine)
)
(:durative-action go_maintain_machine
    :parameters (?m - machine)
    :duration (= ?duration 1)
    :condition (and
        (at start (machine_is_working ?m))
        (over all (machine_is_working ?m))
        (at end (machine_is_working ?m)))
    :effect (and
        (at end (machine_is_maintained ?m)))
)
)
"""

_AF_DOMAIN = """\
(define (domain factory_robot)
(:requirements :strips :typing :durative-actions)
(:types machine)
(:predicates
    (machine_is_maintained ?m - machine)
    (machine_is_working ?m - machine)
    (robot_at ?m - machine)
)
(:durative-action maintain_machine
    :parameters (?m - machine)
    :duration (= ?duration 1)
    :condition (and
        (at start (machine_is_working ?m))
        (at start (robot_at ?m))
        (over all (machine_is_working ?m))
        (over all (robot_at ?m))
        (at end (machine_is_working ?m))
        (at end (robot_at ?m)))
    :effect (and
        (at end (machine_is_maintained ?m)))
)
(:durative-action go_to_machine
    :parameters (?o ?d - machine)
    :duration (= ?duration 1)
    :condition (and
        (at start (robot_at ?o)))
    :effect (and
        (at start (not (robot_at ?o)))
        (at end (robot_at ?d)))
)
)
"""


def _check_kind(kind: str) -> str:
    k = str(kind).lower()
    if k not in FACTORY_KINDS:
        raise InputError(f"expected a factory kind 'sf' or 'af', found {kind!r}")
    return k


def factory_domain(kind: str) -> str:
    """Return the PDDL text of the Simple (``"sf"``) or Advanced (``"af"``) Factory Robot domain.

    The domains are those of the paper (bundled as ``sf3`` and ``af3``), without
    the unused requirement flags.

    >>> "go_to_machine" in factory_domain("af"), "go_to_machine" in factory_domain("sf")
    (True, False)
    """
    return _SF_DOMAIN if _check_kind(kind) == "sf" else _AF_DOMAIN


def factory_problem(kind: str, machines: int, name: str | None = None) -> str:
    """Return the PDDL text of a factory problem with ``machines`` machines.

    Every machine works and must be maintained; in the AF domain the robot
    starts at ``m1``.

    Parameters
    ----------
    kind : {"sf", "af"}
    machines : int
        At least 1.
    name : str, optional
        The problem's name (default ``sf<m>`` / ``af<m>``).
    """
    k = _check_kind(kind)
    if int(machines) != machines or machines < 1:
        raise InputError(f"expected a positive number of machines, found {machines!r}")
    ms = [f"m{i}" for i in range(1, int(machines) + 1)]
    init = [f"(machine_is_working {m})" for m in ms]
    if k == "af":
        init.insert(0, "(robot_at m1)")
    lines = [
        f"(define (problem {name or f'{k}{machines}'})",
        "(:domain factory_robot)",
        f"(:objects {' '.join(ms)} - machine)",
        "(:init",
        *(f"    {f}" for f in init),
        ")",
        "(:goal (and",
        *(f"    (machine_is_maintained {m})" for m in ms),
        "))",
        ")",
    ]
    return "\n".join(lines) + "\n"


@dataclass(frozen=True, slots=True)
class ModelRanges:
    """Uniform ranges ``(low, high)`` from which :func:`random_model` draws each parameter.

    The defaults span the paper's configurations (success 0.6-0.9, effects
    0.7-0.95, spontaneous loss up to 0.08 per layer, rare spontaneous gains).
    """

    success: tuple[float, float] = (0.6, 0.9)
    effect: tuple[float, float] = (0.7, 0.95)
    appear: tuple[float, float] = (0.0, 0.03)
    disappear: tuple[float, float] = (0.0, 0.08)

    def __post_init__(self) -> None:
        for name in ("success", "effect", "appear", "disappear"):
            lo, hi = getattr(self, name)
            if not (0.0 <= lo <= hi <= 1.0):
                raise InputError(f"ModelRanges.{name}: expected 0 <= low <= high <= 1, found {(lo, hi)}")


def _predicate(fact: str) -> str:
    return fact[1:-1].split(" ", 1)[0]


def _relevant_facts(problem: GroundProblem, change_static: bool) -> list[str]:
    """Facts mentioned by some action or the goal; without ``change_static``, only those some action changes."""
    changed: set[str] = set()
    mentioned: set[str] = {lit.fact for lit in problem.goal}
    for a in problem.actions.values():
        for lit in (*a.start_effects, *a.end_effects):
            changed.add(lit.fact)
        for lit in (*a.start_conditions, *a.overall_conditions, *a.end_conditions):
            mentioned.add(lit.fact)
    keep = changed | mentioned if change_static else changed
    return [f for f in problem.facts if f in keep]


def _draw(rng: np.random.Generator, bounds: tuple[float, float]) -> float:
    lo, hi = bounds
    # Three decimals, so that the text and YAML files hold exactly the model drawn.
    return round(float(rng.uniform(lo, hi)), 3) if hi > lo else round(float(lo), 3)


def random_model(problem: GroundProblem, rng: np.random.Generator | int,
                 ranges: ModelRanges = ModelRanges(), change_static: bool = True) -> ProbabilityModel:
    """Draw a random probability model for ``problem``.

    Every ground action gets a success probability and, for each predicate it
    affects, one effect probability (shared by its effects on that predicate,
    so that the model can be written in the original text format too).  Each
    fact an action mentions or changes, and each goal fact, gets spontaneous
    appear / disappear probabilities.

    Parameters
    ----------
    problem : GroundProblem
    rng : numpy.random.Generator or int
        A generator or a seed.
    ranges : ModelRanges
    change_static : bool
        Whether facts no action changes (``machine_is_working`` in the factory,
        ``connected`` in a map) may change spontaneously.  The paper's factory
        configurations perturb them; a map usually should not be.

    Returns
    -------
    ProbabilityModel
        With ``initial`` empty (the layer-0 belief is the problem's ``:init``).

    >>> from olisipo_pgm.pddl import load_problem
    >>> from olisipo_pgm.data import bundled
    >>> p = load_problem(*bundled("sf3").pddl_paths())
    >>> m = random_model(p, 3)
    >>> 0.6 <= m.success("(go_maintain_machine m2)") <= 0.9
    True
    >>> random_model(p, 3) == m
    True
    """
    if not isinstance(rng, np.random.Generator):
        rng = np.random.default_rng(rng)
    appears: dict[str, float] = {}
    disappears: dict[str, float] = {}
    for f in _relevant_facts(problem, change_static):
        a, d = _draw(rng, ranges.appear), _draw(rng, ranges.disappear)
        if a:
            appears[f] = a
        if d:
            disappears[f] = d
    successes: dict[str, float] = {}
    effects: dict[tuple[str, str], float] = {}
    for name, act in problem.actions.items():
        s = _draw(rng, ranges.success)
        if s != 1.0:
            successes[name] = s
        by_pred: dict[str, list[str]] = {}
        for lit in (*act.start_effects, *act.end_effects):
            by_pred.setdefault(_predicate(lit.fact), []).append(lit.fact)
        for pred in sorted(by_pred):
            e = _draw(rng, ranges.effect)
            if e != 1.0:
                for f in by_pred[pred]:
                    effects[(name, f)] = e
    return ProbabilityModel(successes=MappingProxyType(successes), effects=MappingProxyType(effects),
                            appears=MappingProxyType(appears), disappears=MappingProxyType(disappears),
                            initial=MappingProxyType({}), init=problem.init, source=None)


def _hash_name(text: str) -> str:
    return "#".join(text[1:-1].split(" "))


def dump_model_text(model: ProbabilityModel, problem: GroundProblem) -> str:
    """Write a model in the original experiments' text format (docs/MODEL.md section 6).

    The format keys effects by predicate, so every effect of one action on one
    predicate must share its probability (as :func:`random_model` draws them);
    the format has no layer-0 belief, so ``model.initial`` must be empty.

    Raises
    ------
    InputError
        If the model cannot be written in this format.
    """
    if model.initial:
        raise InputError("the text format has no initial belief; write YAML instead")
    lines = []
    for f in sorted(set(model.appears) | set(model.disappears)):
        lines.append(f"{_hash_name(f)} {model.appear(f):.3f} {model.disappear(f):.3f}")
    lines.append("-")
    for name, act in problem.actions.items():
        by_pred: dict[str, set[float]] = {}
        for lit in (*act.start_effects, *act.end_effects):
            by_pred.setdefault(_predicate(lit.fact), set()).add(model.effect(name, lit.fact))
        effs = []
        for pred, vals in sorted(by_pred.items()):
            if len(vals) != 1:
                raise InputError(f"{name} has different effect probabilities on {pred}:"
                                 " the text format keys effects by predicate; write YAML instead")
            (v,) = vals
            if v != 1.0:
                effs.append(f"{pred}%{v:.3f}")
        if name in model.successes or effs:
            lines.append(" ".join([_hash_name(name), f"{model.success(name):.3f}", *effs]))
    return "\n".join(lines) + "\n"


@dataclass(frozen=True, slots=True)
class GeneratedProblem:
    """Paths of a written problem and its probability files."""

    name: str
    domain: Path
    problem: Path
    models: tuple[Path, ...]

    def pddl_paths(self) -> tuple[str, str]:
        return str(self.domain), str(self.problem)


def write_models(directory: str | Path, problem: GroundProblem, configs: int = 1, seed: int = 0,
                 fmt: str = "yaml", ranges: ModelRanges = ModelRanges(),
                 change_static: bool = True) -> tuple[Path, ...]:
    """Write ``configs`` random probability files ``p1 … pK`` for ``problem`` into ``directory``.

    Parameters
    ----------
    directory : str or Path
        Created if missing.
    problem : GroundProblem
    configs : int
    seed : int
        File ``pK`` is drawn from ``numpy.random.default_rng([seed, K])``, so
        that adding configurations never changes the earlier ones.
    fmt : {"yaml", "text"}
        YAML (``pK.yaml``) or the original text format (``pK.txt``).
    ranges, change_static
        As in :func:`random_model`.
    """
    if fmt not in ("yaml", "text"):
        raise InputError(f"expected fmt 'yaml' or 'text', found {fmt!r}")
    out = Path(directory)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:   # a file in the way, a read-only or full file system: one line, exit status 2
        raise write_failure(exc, out, "the folder", "nothing was written") from None
    paths = []
    for k in range(1, int(configs) + 1):
        model = random_model(problem, np.random.default_rng([int(seed), k]), ranges, change_static)
        if fmt == "yaml":
            path = out / f"p{k}.yaml"
            write_atomic(path, dump_model_yaml(model), "the probability file")
        else:
            path = out / f"p{k}.txt"
            write_atomic(path, dump_model_text(model, problem), "the probability file")
        paths.append(path)
    return tuple(paths)


def write_factory(directory: str | Path, kind: str, machines: int, configs: int = 1, seed: int = 0,
                  fmt: str = "yaml", ranges: ModelRanges = ModelRanges()) -> GeneratedProblem:
    """Write a factory domain, a problem with ``machines`` machines and random probability files.

    The files are ``domain.pddl``, ``problem.pddl`` and ``p1 … pK`` (see
    :func:`write_models`) in ``directory`` (created if missing).

    Returns
    -------
    GeneratedProblem
    """
    from .pddl import load_problem

    k = _check_kind(kind)
    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    dom, prob = out / "domain.pddl", out / "problem.pddl"
    write_atomic(dom, factory_domain(k), "the domain")
    write_atomic(prob, factory_problem(k, machines), "the problem")
    ground = load_problem(dom, prob)
    models = write_models(out, ground, configs, seed, fmt, ranges, change_static=True)
    return GeneratedProblem(f"{k}{machines}", dom, prob, models)

