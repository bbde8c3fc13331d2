"""The probability model from execution traces: counts, estimates and a 95 % interval per parameter.

Trace format
------------
A trace is a JSON Lines file (``.jsonl``), one object per happening a robot
(or the simulator) dispatched, in order::

    {"trial": "7", "step": 1, "happening": "start (go_maintain_machine m1)", "succeeded": true,
     "before": ["(machine_is_working m1)", ...], "after": ["(machine_is_working m1)", ...]}

``trial``
    Any string or number naming one run; the lines of a trial are read in
    ``step`` order (file order without ``step``).
``happening``
    The happening in the canonical form of docs/MODEL.md (``start (a x)``,
    ``end (a x)``, or ``(a x)`` for an instantaneous action).
``succeeded``
    Its outcome.
``before``, ``after``
    The true facts of the state just before and just after it (every fact
    not listed is false).
``abandoned`` (optional, instead of ``happening``)
    A line ``{"trial": …, "step": …, "abandoned": [actions]}`` records a
    replan that dropped executing actions; it changes no fact and informs no
    parameter.

A directory is read as every ``*.jsonl`` file in it.  The first line of each
trial gives its initial state (its ``before``).

What each line tells (docs/MODEL.md section 4: how the world draws)
----------------------------------------------------------------
- ``success(a)``: a start of ``a`` (or the instantaneous ``a``) whose
  conditions held in ``before``; it succeeded or not.  Ends have no success
  parameter (an end fails only on a condition or an over-all violation).
- ``effect(a, f)``: after a successful happening of ``a`` with an effect on
  ``f``, whether the effect took place (``f`` in ``after`` for an add effect,
  not in ``after`` for a delete effect).
- ``appear(f)`` / ``disappear(f)``: every other fact, false / true in
  ``before``, became true / false in ``after``.
- the layer-0 belief of ``f``: whether ``f`` held in a trial's initial state.

Estimates are maximum likelihood (``k / n``) with a Wilson score 95 %
interval, or, with a Beta(a, b) prior, the posterior mean ``(k + a) / (n + a
+ b)`` with the equal-tailed 95 % credible interval (scipy).  A parameter
with ``n = 0`` is not informed by the traces: it is reported and left out of
the fitted model (which then keeps docs/MODEL.md's default for it).

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem
>>> from olisipo_pgm.model import load_model
>>> b = bundled("sf3/p1")
>>> problem = load_problem(*b.pddl_paths())
>>> truth = load_model(b.model, problem)
>>> order = [problem.happening(t) for t in ("start (go_maintain_machine m1)", "end (go_maintain_machine m1)")]
>>> records = simulate_traces(problem, truth, order, trials=200, seed=1)
>>> fit = fit_model(problem, records)
>>> p = fit.parameter("success", "(go_maintain_machine m1)")
>>> p.n, p.low <= 0.75 <= p.high
(200, True)
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import InputError
from .files import check_regular
from .model import ProbabilityModel, dump_model_yaml
from .pddl import GroundProblem, Happening, HappeningKind

__all__ = ["Parameter", "FittedModel", "fit_model", "read_traces", "trace_records", "simulate_traces",
           "write_traces", "wilson_interval", "KINDS"]

#: The kinds of parameter, in the order they are reported.
KINDS = ("success", "effect", "appear", "disappear", "initial")
Z95 = 1.959963984540054


@dataclass(frozen=True, slots=True)
class Parameter:
    """One fitted parameter.

    Attributes
    ----------
    kind : str
        One of :data:`KINDS`.
    key : str
        The ground action (``success``), ``"action fact"`` (``effect``), or the fact;
        with shared parameters the schema, ``"schema predicate"`` or the predicate.
    k, n : int
        Successes and trials observed.
    estimate : float or None
        ``k / n`` (or the posterior mean with a prior); None when ``n = 0``.
    low, high : float or None
        The 95 % interval.
    """

    kind: str
    key: str
    k: int
    n: int
    estimate: float | None
    low: float | None
    high: float | None

    @property
    def informed(self) -> bool:
        return self.n > 0

    def to_json(self) -> dict:
        return {"kind": self.kind, "key": self.key, "k": self.k, "n": self.n, "estimate": self.estimate,
                "low": self.low, "high": self.high}


@dataclass(frozen=True, slots=True)
class FittedModel:
    """The fitted parameters, the model they make, and what the traces could not inform."""

    parameters: tuple[Parameter, ...]
    model: ProbabilityModel
    trials: int
    lines: int
    prior: tuple[float, float] | None
    share: str = "ground"

    def parameter(self, kind: str, key: str, fact: str | None = None) -> Parameter:
        """Return one parameter (``fact`` for an effect: ``parameter("effect", action, fact)``)."""
        k = f"{key} {fact}" if fact is not None else key
        for p in self.parameters:
            if p.kind == kind and p.key == k:
                return p
        raise KeyError((kind, k))

    @property
    def uninformed(self) -> tuple[Parameter, ...]:
        return tuple(p for p in self.parameters if not p.informed)

    def to_yaml(self) -> str:
        """The fitted model in the probability YAML format, with a header saying how it was fitted."""
        how = (f"Beta({self.prior[0]:g}, {self.prior[1]:g}) posterior means" if self.prior
               else "maximum likelihood")
        head = [f"# fitted by olisipo fit from {self.trials} trials ({self.lines} happenings): {how},"
                " one parameter per "
                + ("action schema and predicate" if self.share == "schema" else "ground action and fact"),
                f"# {sum(p.informed for p in self.parameters)} parameters informed; not informed (docs/MODEL.md"
                " defaults):"]
        head += [f"#   {p.kind} {p.key}" for p in self.uninformed]
        return "\n".join(head) + "\n" + dump_model_yaml(self.model)

    def to_json(self) -> dict:
        return {"trials": self.trials, "lines": self.lines, "share": self.share,
                "prior": list(self.prior) if self.prior else None,
                "parameters": [p.to_json() for p in self.parameters]}


def wilson_interval(k: int, n: int, z: float = Z95) -> tuple[float, float]:
    """Return the Wilson score interval of ``k`` successes in ``n`` trials (``(0, 1)`` for none).

    :func:`olisipo_pgm.experiment.wilson_interval` at the 95 % quantile.

    >>> [round(x, 4) for x in wilson_interval(8, 10)]
    [0.4902, 0.9433]
    >>> wilson_interval(0, 50)[0], wilson_interval(50, 50)[1]
    (0.0, 1.0)
    """
    if n == 0:
        return 0.0, 1.0
    from .statistics import wilson_interval as _wilson

    return _wilson(k, n, z)


def _beta_interval(k: int, n: int, a: float, b: float) -> tuple[float, float]:
    from scipy.stats import beta

    return float(beta.ppf(0.025, k + a, n - k + b)), float(beta.ppf(0.975, k + a, n - k + b))


# ------------------------------------------------------------------------------------------------
# Reading and writing traces
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class _Line:
    trial: str
    step: float
    happening: Happening | None
    succeeded: bool | None
    before: frozenset[str]
    after: frozenset[str]


def _facts(value, problem: GroundProblem, where, field_name: str) -> frozenset[str]:
    if not isinstance(value, list) or not all(isinstance(f, str) for f in value):
        raise InputError(f"'{field_name}': expected a list of facts, found {value!r}", *where)
    out = frozenset(value)
    unknown = sorted(out - set(problem.facts))
    if unknown:
        raise InputError(f"'{field_name}': {unknown[0]} is not a fact of problem {problem.name}", *where)
    return out


def read_traces(source: str | Path, problem: GroundProblem) -> list[dict]:
    """Read every trace line of a ``.jsonl`` file or of every ``*.jsonl`` file in a directory.

    Returns the raw records (dicts), each checked against ``problem``.

    Raises
    ------
    InputError
        ``path:line: ...`` for a line that is not JSON or misses a field, a
        happening or fact the problem does not have.
    """
    source = Path(source)
    if source.is_dir():
        files = sorted(source.glob("*.jsonl"))
        if not files:
            raise InputError("no *.jsonl trace file in this directory", str(source))
    elif source.exists() or source.is_symlink():
        files = [source]
    else:
        raise InputError("no such file or directory: expected a .jsonl trace file or a directory of them",
                         str(source))
    out = []
    for f in files:
        check_regular(f, "a trace file (JSON lines)")   # not a device, a FIFO, a symlink loop, a huge file
        try:
            text = f.read_text()
        except (OSError, UnicodeDecodeError) as exc:
            raise InputError(f"cannot read the trace: {exc}", str(f)) from None
        for no, raw in enumerate(text.splitlines(), 1):
            if not raw.strip():
                continue
            try:
                rec = json.loads(raw)
            except json.JSONDecodeError as exc:
                raise InputError(f"expected one JSON object per line: {exc.msg}", str(f), no, exc.colno) from None
            if not isinstance(rec, dict):
                raise InputError(f"expected a JSON object, found {type(rec).__name__}", str(f), no)
            rec = dict(rec)
            rec["_where"] = (str(f), no)
            rec.setdefault("trial", f"{f.name}")
            out.append(rec)
    _parse_lines(out, problem)   # validate now, so errors carry the file and line
    return out


def _parse_lines(records: Iterable[Mapping], problem: GroundProblem) -> list[_Line]:
    lines = []
    for i, rec in enumerate(records):
        where = rec.get("_where", ("<trace>", i + 1))
        trial = str(rec.get("trial", ""))
        step = rec.get("step", i)
        if not isinstance(step, (int, float)) or isinstance(step, bool) or not math.isfinite(step):
            raise InputError(f"'step': expected a finite number, found {step!r}", *where)
        if "abandoned" in rec and "happening" not in rec:
            continue
        for key in ("happening", "succeeded", "before", "after"):
            if key not in rec:
                raise InputError(f"expected the field {key!r} (happening, succeeded, before, after)", *where)
        try:
            h = problem.happening(str(rec["happening"]))
        except ValueError as exc:
            raise InputError(f"'happening': expected a happening of problem {problem.name}: {exc}", *where) from None
        if not isinstance(rec["succeeded"], bool):
            raise InputError(f"'succeeded': expected true or false, found {rec['succeeded']!r}", *where)
        lines.append(_Line(trial, float(step), h, rec["succeeded"],
                           _facts(rec["before"], problem, where, "before"),
                           _facts(rec["after"], problem, where, "after")))
    return lines


def trace_records(world, trial, initial_state: Iterable[str] | None = None) -> list[dict]:
    """Return the trace lines of a :class:`~olisipo_pgm.world.World`'s history (its ``trace``).

    ``initial_state`` defaults to the world's ``initial_state``; abandonments
    become ``abandoned`` lines.
    """
    before = frozenset(world.initial_state if initial_state is None else initial_state)
    out = []
    for step, e in enumerate(world.trace, 1):
        if e.happening is None:
            out.append({"trial": str(trial), "step": step, "abandoned": sorted(e.abandoned)})
        else:
            out.append({"trial": str(trial), "step": step, "happening": str(e.happening),
                        "succeeded": bool(e.succeeded), "before": sorted(before), "after": sorted(e.state)})
        before = e.state
    return out


def simulate_traces(problem: GroundProblem, model: ProbabilityModel, order: Sequence[Happening],
                    trials: int, seed: int = 0) -> list[dict]:
    """Run ``order`` open-loop ``trials`` times in the simulated world; return every trace line.

    Each trial starts from a state drawn from the model's belief and stops at
    the first failed happening (:func:`olisipo_pgm.world.run_open_loop`).
    """
    from .world import World, run_open_loop

    root = np.random.SeedSequence(seed)
    out: list[dict] = []
    for i, child in enumerate(root.spawn(trials)):
        world = World(problem, model, np.random.default_rng(child))
        run_open_loop(world, order)
        out += trace_records(world, i)
    return out


def write_traces(path: str | Path, records: Iterable[Mapping]) -> Path:
    """Write trace lines as JSON Lines, atomically (a temporary file renamed over ``path``)."""
    from .files import write_atomic

    path = Path(path)
    text = "".join(json.dumps({k: v for k, v in rec.items() if k != "_where"}) + "\n" for rec in records)
    write_atomic(path, text, "the traces")
    return path


# ------------------------------------------------------------------------------------------------
# Fitting
# ------------------------------------------------------------------------------------------------


def _predicate(fact: str) -> str:
    return fact[1:-1].split()[0]


def ground_parameters(problem: GroundProblem) -> list[tuple[str, str, str | None]]:
    """Every parameter of docs/MODEL.md section 2 the problem has, as ``(kind, action or fact, fact or None)``.

    The order is :func:`fit_model`'s: success per action, effect per action and fact it affects,
    then appear and disappear per fact (the layer-0 belief, ``initial``, is not among them).
    """
    out: list[tuple[str, str, str | None]] = [("success", a, None) for a in problem.actions]
    for a in problem.actions.values():
        for lit in dict.fromkeys((*a.start_effects, *a.end_effects)):
            out.append(("effect", a.name, lit.fact))
    out += [("appear", f, None) for f in problem.facts] + [("disappear", f, None) for f in problem.facts]
    return list(dict.fromkeys(out))


def count_observation(problem: GroundProblem, before: frozenset[str], happening: Happening, succeeded: bool,
                      after: frozenset[str]):
    """The trials one dispatched happening makes, as ``((kind, action or fact, fact or None), hit)`` pairs.

    The module's counting rules (its docstring): a start or instantaneous action whose conditions
    held before it is a trial of its success; after a success, each fact it affects is a trial of
    that effect; every other fact is a trial of disappear (true before) or appear (false before).
    :func:`fit_model` and :class:`olisipo_pgm.learn.Posterior` both count with it.
    """
    h = happening
    if h.kind is not HappeningKind.END and all(lit.holds(before) for lit in problem.conditions(h)):
        yield ("success", h.action, None), bool(succeeded)
    affected = set()
    if succeeded:
        for lit in problem.effects(h):
            affected.add(lit.fact)
            yield ("effect", h.action, lit.fact), (lit.fact in after) == lit.positive
    for f in problem.facts:
        if f in affected:
            continue
        if f in before:
            yield ("disappear", f, None), f not in after
        else:
            yield ("appear", f, None), f in after


def fit_model(problem: GroundProblem, records: Iterable[Mapping], prior: tuple[float, float] | None = None,
              share: str = "ground") -> FittedModel:
    """Estimate success, effect, appear, disappear and the layer-0 belief from trace lines.

    Parameters
    ----------
    problem : GroundProblem
    records : iterable of dict
        Trace lines (:func:`read_traces`, :func:`simulate_traces`).
    prior : (a, b), optional
        A Beta(a, b) prior on every parameter: posterior means and 95 %
        credible intervals instead of maximum likelihood and Wilson intervals.
    share : {"ground", "schema"}
        One parameter per ground action and fact, or one per action schema
        (``success``), per schema and predicate (``effect``) and per predicate
        (``appear``, ``disappear``; the layer-0 belief stays per fact), as the
        probability files allow; the fitted model gives every ground action or
        fact its shared estimate.

    Returns
    -------
    FittedModel
        Every parameter the problem has (informed or not), and the model of
        the informed ones.
    """
    if prior is not None and (len(prior) != 2 or not all(x > 0 for x in prior)):
        raise InputError(f"--prior: expected two positive numbers a,b, found {prior!r}")
    if share not in ("ground", "schema"):
        raise InputError(f"--share: expected ground or schema, found {share!r}")
    lines = _parse_lines(list(records), problem)
    schema = share == "schema"

    def key_of(kind: str, key: str) -> str:
        """The parameter a ground (kind, key) belongs to."""
        if not schema or kind == "initial":
            return key
        if kind == "success":
            return problem.actions[key].schema
        if kind == "effect":
            action, fact = _split_effect_key(key, problem)
            return f"{problem.actions[action].schema} {_predicate(fact)}"
        return _predicate(key)

    by_trial: dict[str, list[_Line]] = {}
    for ln in lines:
        by_trial.setdefault(ln.trial, []).append(ln)
    counts: dict[tuple[str, str], list[int]] = {}

    def count(kind, key, hit):
        c = counts.setdefault((kind, key_of(kind, key)), [0, 0])
        c[0] += bool(hit)
        c[1] += 1

    facts = problem.facts
    for trial_lines in by_trial.values():
        trial_lines.sort(key=lambda ln: ln.step)
        first = trial_lines[0].before
        for f in facts:
            count("initial", f, f in first)
        for ln in trial_lines:
            for (kind, name, fact), hit in count_observation(problem, ln.before, ln.happening, ln.succeeded,
                                                             ln.after):
                count(kind, name if fact is None else f"{name} {fact}", hit)

    ground = [(kind, name if fact is None else f"{name} {fact}") for kind, name, fact in ground_parameters(problem)]
    ground += [("initial", f) for f in facts]
    ground = list(dict.fromkeys(ground))
    keys = list(dict.fromkeys((kind, key_of(kind, key)) for kind, key in ground))
    params = []
    for kind, key in keys:
        k, n = counts.get((kind, key), (0, 0))
        if n == 0:
            params.append(Parameter(kind, key, 0, 0, None, None, None))
        elif prior is None:
            lo, hi = wilson_interval(k, n)
            params.append(Parameter(kind, key, k, n, k / n, lo, hi))
        else:
            a, b = prior
            lo, hi = _beta_interval(k, n, a, b)
            params.append(Parameter(kind, key, k, n, (k + a) / (n + a + b), lo, hi))
    shared = {(p.kind, p.key): p.estimate for p in params if p.informed}
    est = {(kind, key): shared[(kind, key_of(kind, key))] for kind, key in ground
           if (kind, key_of(kind, key)) in shared}
    effects = {}
    for (kind, key), v in est.items():
        if kind == "effect":
            action, fact = _split_effect_key(key, problem)
            effects[(action, fact)] = v
    model = ProbabilityModel(
        successes={k: v for (kind, k), v in est.items() if kind == "success"},
        effects=effects,
        appears={k: v for (kind, k), v in est.items() if kind == "appear"},
        disappears={k: v for (kind, k), v in est.items() if kind == "disappear"},
        initial={k: v for (kind, k), v in est.items() if kind == "initial"},
        init=problem.init, source="<fitted>")
    return FittedModel(tuple(params), model, len(by_trial), len(lines), tuple(prior) if prior else None, share)


def _split_effect_key(key: str, problem: GroundProblem) -> tuple[str, str]:
    # "(action args) (fact args)": the action is the ground action the key starts with.
    i = key.index(") ") + 1
    return key[:i], key[i + 1:]
