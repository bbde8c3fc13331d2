"""Believed models drawn around the world's: every parameter's log-odds plus N(0, σ²) (docs/MODEL.md §10).

A robot's probabilities are estimates.  :func:`misspecify_model` draws one
believed model around a true one: each parameter of docs/MODEL.md section 2
that the problem has -- ``success(a)`` of every action, ``effect(a, f)`` of
every effect, ``appear(f)`` and ``disappear(f)`` of every fact, and the layer-0
belief of every fact the model overrides -- becomes
``sigmoid(logit(p) + ε)`` with ``ε ~ N(0, σ²)``, one independent draw each, in a
fixed order (:func:`ground_parameters`), from one seeded stream.  A parameter
at 0 or 1 has infinite log-odds and stays where it is: a fact that never
appears on its own is believed never to appear, whatever σ.  ``σ = 0`` returns
the world's model itself.

:func:`misspecified_configs` turns experiment configurations into one per σ
and draw, each believing a drawn model written to a YAML file (the draws are
recorded) while the world follows the configuration's own model, on the
configuration's own trial streams (common random numbers across σ; each draw index its own).

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem
>>> from olisipo_pgm.model import load_model
>>> import numpy as np
>>> b = bundled("sf3/p1")
>>> problem = load_problem(*b.pddl_paths())
>>> truth = load_model(b.model, problem)
>>> m = misspecify_model(truth, problem, 1.0, np.random.default_rng(0))
>>> a = "(go_maintain_machine m1)"
>>> truth.success(a), round(m.success(a), 4)
(0.75, 0.7728)
>>> misspecify_model(truth, problem, 0.0, np.random.default_rng(0)) is truth
True
"""

from __future__ import annotations

import dataclasses
import math
import re
import zlib
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from .errors import InputError
from .files import write_atomic
from .fit import ground_parameters
from .model import ProbabilityModel, dump_model_yaml
from .pddl import GroundProblem

__all__ = ["ground_parameters", "misspecify_model", "misspecified_configs", "parse_sigmas", "perturb"]


def perturb(p: float, eps: float) -> float:
    """``sigmoid(logit(p) + eps)``; 0 and 1 stay (their log-odds are infinite).

    >>> perturb(0.5, 0.0), perturb(0.0, 3.0), perturb(1.0, -3.0), round(perturb(0.5, math.log(3)), 6)
    (0.5, 0.0, 1.0, 0.75)
    """
    if p <= 0.0 or p >= 1.0:
        return float(p)
    z = math.log(p) - math.log1p(-p) + eps
    return 1.0 / (1.0 + math.exp(-z)) if z >= 0 else math.exp(z) / (1.0 + math.exp(z))


def misspecify_model(model: ProbabilityModel, problem: GroundProblem, sigma: float,
                     rng: np.random.Generator) -> ProbabilityModel:
    """One believed model around ``model``: every parameter's log-odds plus N(0, ``sigma``²).

    Raises
    ------
    InputError
        If ``sigma`` is negative or not finite.
    """
    if not (math.isfinite(sigma) and sigma >= 0):
        raise InputError(f"--misspecify: expected standard deviations >= 0, found {sigma!r}")
    if sigma == 0:
        return model
    successes, effects, appears, disappears = {}, {}, {}, {}
    for kind, key, fact in ground_parameters(problem):
        eps = float(rng.normal(0.0, sigma))
        if kind == "success":
            successes[key] = perturb(model.success(key), eps)
        elif kind == "effect":
            effects[(key, fact)] = perturb(model.effect(key, fact), eps)
        elif kind == "appear":
            appears[key] = perturb(model.appear(key), eps)
        else:
            disappears[key] = perturb(model.disappear(key), eps)
    initial = {f: perturb(v, float(rng.normal(0.0, sigma))) for f, v in sorted(model.initial.items())}
    return dataclasses.replace(model, successes=successes, effects=effects, appears=appears, disappears=disappears,
                               initial=initial, source=None)


def parse_sigmas(text: str) -> tuple[float, ...]:
    """Read ``--misspecify 0,0.5,1,2``.

    >>> parse_sigmas("0, 0.5,1")
    (0.0, 0.5, 1.0)
    """
    try:
        out = tuple(float(x) for x in text.split(",") if x.strip())
    except ValueError:
        raise InputError(f"--misspecify: expected standard deviations such as 0,0.5,1,2, found {text!r}") from None
    if not out or not all(math.isfinite(s) and s >= 0 for s in out):
        raise InputError(f"--misspecify: expected standard deviations >= 0 such as 0,0.5,1,2, found {text!r}")
    return tuple(dict.fromkeys(out))


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name)


def misspecified_configs(configs: Sequence, sigmas: Sequence[float], draws: int, seed: int, folder: str | Path):
    """One configuration per configuration, σ and draw: believing a drawn model, the world its own.

    Configuration ``c`` at σ and draw ``j`` is named ``c.name~σ=SIGMA#j`` (``#j`` only with more than
    one draw); it believes ``folder/<name>.yaml`` (written here), its world follows ``c``'s model and
    its trials use ``c``'s streams (those of ``c.name#j`` with more than one draw).  The draw of
    ``(c, σ, j)`` comes from ``SeedSequence(seed, spawn_key=(crc32(c.name), j, crc32(str(σ))))``,
    whatever else the run holds.

    Returns
    -------
    list of (ProblemConfig, float, int)
        The configuration, its σ and its draw index.
    """
    from .experiment import _load

    if draws < 1:
        raise InputError(f"--misspecify-draws: expected a positive number, found {draws}")
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    out = []
    for c in configs:
        problem, truth, _ = _load(c)
        for sigma in sigmas:
            for j in range(draws):
                name = f"{c.name}~σ={sigma:g}" + (f"#{j}" if draws > 1 else "")
                ss = np.random.SeedSequence(int(seed), spawn_key=(zlib.crc32(c.name.encode()), j,
                                                                  zlib.crc32(f"{sigma:g}".encode())))
                believed = misspecify_model(truth, problem, sigma, np.random.Generator(np.random.PCG64(ss)))
                path = folder / f"{_safe(name)}.yaml"
                write_atomic(path, f"# believed model of {c.name}, σ = {sigma:g}, draw {j}, seed {seed}\n"
                             + dump_model_yaml(believed), "the believed model")
                # draw j of every σ on the same streams (σ changes only the belief); different draws on
                # independent ones, so that pooling the draws of one σ pools independent trials
                stream = c.name if draws == 1 else f"{c.name}#{j}"
                out.append((dataclasses.replace(c, name=name, model=str(path),
                                                world_model=c.model or "deterministic", stream=stream), sigma, j))
    return out
