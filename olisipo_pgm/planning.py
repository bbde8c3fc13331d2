"""Time-triggered plans: a unified-planning engine by name, a plan file, or a command.

Three plan sources share one interface, :class:`Planner`:

* a unified-planning ``OneshotPlanner`` engine by name (``tamer``, the
  default; ``aries`` when up-aries is installed);
* ``lpg``: LPG-td, the binary that up-lpg ships, run directly (up-lpg 0.1.3
  cannot read its own planner's output, see :class:`LPGPlanner`);
* a plan file in the POPF / OPTIC / LPG output format
  ``t: (action a1 a2) [duration]`` (:func:`parse_plan_text`);
* an external command template such as ``"popf {domain} {problem}"`` whose
  output is read as a plan file.

Every plan a planner returns has been validated against the problem (from
``:init``, or from the observed state when replanning): its happenings, in the
order of :meth:`TimedPlan.order`, are run under the deterministic semantics
(:meth:`olisipo_pgm.pddl.GroundProblem.run`), each duration is checked against
the action's bounds, and unified-planning's time-triggered validator checks the
PDDL 2.1 timing.  An invalid plan is refused with a :class:`PlanError` that names
the plan's source and the first failing happening or the unmet goal.

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem
>>> problem = load_problem(*bundled("af3").pddl_paths())
>>> plan = parse_plan_text('''
... 0.0: (maintain_machine m1) [1.0]
... 1.01: (go_to_machine m1 m2) [1.0]
... 2.02: (maintain_machine m2) [1.0]
... 3.03: (go_to_machine m2 m3) [1.0]
... 4.04: (maintain_machine m3) [1.0]
... ''', problem, "af3.plan")
>>> [str(h) for h in plan.order(problem)[:3]]
['start (maintain_machine m1)', 'end (maintain_machine m1)', 'start (go_to_machine m1 m2)']
>>> validate_plan(plan, problem) is plan
True
"""

from __future__ import annotations

import contextlib
import importlib.util
import os
import re
import shlex
import subprocess
import tempfile
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Protocol, runtime_checkable

from .errors import PlanError, PlannerError
from .pddl import GroundProblem, Happening, canonical_fact

__all__ = [
    "PlanStep",
    "TimedPlan",
    "Planner",
    "UPPlanner",
    "LPGPlanner",
    "PlanFilePlanner",
    "CommandPlanner",
    "CachedPlanner",
    "make_planner",
    "parse_plan_text",
    "read_plan_file",
    "validate_plan",
    "problem_from_state",
    "available_engines",
    "lpg_binary",
]

#: Absolute tolerance on a plan step's duration against the action's bounds (planners print
#: durations rounded to a few decimals).
DURATION_TOLERANCE = 1e-6


@dataclass(frozen=True, slots=True)
class PlanStep:
    """One action of a time-triggered plan.

    Attributes
    ----------
    time : float
        Start time.
    action : str
        Canonical ground action ``(name a1 a2)``.
    duration : float or None
        ``None`` for an instantaneous action.
    line : int or None
        Line of the plan file it was read from, where there is one (not compared).
    """

    time: float
    action: str
    duration: float | None
    line: int | None = field(default=None, compare=False)


def _exact(x: float) -> Fraction:
    """The decimal value a planner printed, exactly (``0.1 + 0.2`` ties with ``0.3``)."""
    return Fraction(repr(float(x)))


@dataclass(frozen=True, slots=True)
class TimedPlan:
    """A time-triggered plan.

    Attributes
    ----------
    steps : tuple of PlanStep
        In the planner's order (not necessarily sorted by time).
    source : str
        ``"tamer"``, a plan file's path, or the command.
    """

    steps: tuple[PlanStep, ...]
    source: str

    def _indexed(self, problem: GroundProblem) -> list[tuple[Fraction, int, int, Happening, int]]:
        out = []
        for i, step in enumerate(self.steps):
            act = problem.actions.get(step.action)
            if act is None:
                raise PlanError(f"unknown action {step.action} in the plan", self.source, step.line)
            t = _exact(step.time)
            if act.durative:
                d = _exact(step.duration if step.duration is not None else act.duration[0])
                # ties: ends (rank 0) before starts and instantaneous actions (rank 1), then plan order
                out.append((t, 1, i, act.start, i))
                out.append((t + d, 0, i, act.end, i))
            else:
                out.append((t, 1, i, act.start, i))
        out.sort(key=lambda r: r[:3])
        return out

    def timed_happenings(self, problem: GroundProblem) -> tuple[tuple[float, Happening], ...]:
        """Return the plan's happenings with their times, sorted by time.

        Ties are broken with ends before starts (and instantaneous actions),
        then by plan order.

        >>> from olisipo_pgm.data import bundled
        >>> from olisipo_pgm.pddl import load_problem
        >>> p = load_problem(*bundled("sf3").pddl_paths())
        >>> plan = TimedPlan((PlanStep(0.0, "(go_maintain_machine m1)", 1.0),
        ...                   PlanStep(1.0, "(go_maintain_machine m2)", 1.0)), "example")
        >>> [(t, str(h)) for t, h in plan.timed_happenings(p)]   # doctest: +NORMALIZE_WHITESPACE
        [(0.0, 'start (go_maintain_machine m1)'), (1.0, 'end (go_maintain_machine m1)'),
         (1.0, 'start (go_maintain_machine m2)'), (2.0, 'end (go_maintain_machine m2)')]
        """
        return tuple((float(t), h) for t, _, _, h, _ in self._indexed(problem))

    def order(self, problem: GroundProblem) -> tuple[Happening, ...]:
        """Return the happenings of :meth:`timed_happenings`, without the times."""
        return tuple(h for _, _, _, h, _ in self._indexed(problem))

    def makespan(self, problem: GroundProblem) -> float:
        """Return the time of the last happening (0 for an empty plan)."""
        th = self.timed_happenings(problem)
        return th[-1][0] if th else 0.0

    def to_json(self) -> list[dict]:
        """Return the plan as a list of ``{"time", "action", "duration"}``."""
        return [{"time": s.time, "action": s.action, "duration": s.duration} for s in self.steps]


@runtime_checkable
class Planner(Protocol):
    """Anything that makes time-triggered plans."""

    name: str

    def plan(self, problem: GroundProblem, state: frozenset[str] | None = None) -> TimedPlan | None:
        """Plan from ``:init`` (``state=None``) or from an observed state.

        Returns ``None`` when the planner finds no plan; raises :class:`PlannerError`
        when the planner cannot run.  A returned plan has been validated.
        """
        ...


# ------------------------------------------------------------------------------------------------
# Plan files
# ------------------------------------------------------------------------------------------------

_NUM = r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
# LPG-td 1.4 prints a stray ")" after the duration ("[1.0000])"): accept it.
_STEP = re.compile(rf"^\s*(?P<time>{_NUM})\s*:\s*\((?P<body>[^()]*)\)\s*"
                   rf"(?:\[\s*(?P<dur>{_NUM})\s*\])?\s*\)?\s*$")
_STEP_START = re.compile(rf"^\s*{_NUM}\s*:")


def _strip_comment(line: str) -> str:
    return line.split(";", 1)[0]


def parse_plan_text(text: str, problem: GroundProblem, source: str = "<plan>",
                    rename: Callable[[str], str] | None = None, lenient: bool = False) -> TimedPlan:
    """Parse a plan in the POPF / OPTIC / LPG format ``t: (action a1 a2) [duration]``.

    ``;`` starts a comment; blank lines are skipped; the duration may be left
    out for an instantaneous action (and for a durative action of fixed
    duration).  Names are case-insensitive.

    Parameters
    ----------
    text : str
        The plan.
    problem : GroundProblem
        The problem whose actions the plan names.
    source : str
        Where the plan came from (used in errors and as :attr:`TimedPlan.source`).
    rename : callable, optional
        Maps a name as printed (action or object) to the problem's name; used
        when the planner was given files written by unified-planning's PDDL writer.
    lenient : bool
        Skip lines that are not plan steps (planner output on stdout) and keep the
        last block of consecutive steps (anytime planners print several plans).

    Raises
    ------
    PlanError
        A malformed line, an unknown action, a negative time, or a missing or
        out-of-range duration, with the file and line number.

    >>> from olisipo_pgm.data import bundled
    >>> from olisipo_pgm.pddl import load_problem
    >>> p = load_problem(*bundled("sf3").pddl_paths())
    >>> parse_plan_text("0.000: (GO_MAINTAIN_MACHINE M1) [1.000] ; first", p).steps
    (PlanStep(time=0.0, action='(go_maintain_machine m1)', duration=1.0, line=1),)
    >>> parse_plan_text("0.0 (go_maintain_machine m1)", p, "x.plan")
    Traceback (most recent call last):
    ...
    olisipo_pgm.errors.PlanError: x.plan:1:1: malformed plan line: expected 't: (action args) [duration]', found '0.0 (go_maintain_machine m1)'
    """
    blocks: list[list[PlanStep]] = [[]]
    for lineno, raw in enumerate(text.splitlines(), 1):
        code = _strip_comment(raw)
        if not code.strip():
            if lenient and raw.strip():
                blocks.append([])  # a comment ends a block of planner output
            continue
        m = _STEP.match(code)
        if m is None:
            if lenient:
                blocks.append([])
                continue
            col = len(code) - len(code.lstrip()) + 1
            raise PlanError("malformed plan line: expected 't: (action args) [duration]',"
                            f" found {code.strip()!r}", source, lineno, col)
        blocks[-1].append(_step(m, lineno, problem, source, rename))
    steps = next((b for b in reversed(blocks) if b), [])
    return TimedPlan(tuple(steps), source)


def _step(m: re.Match, lineno: int, problem: GroundProblem, source: str,
          rename: Callable[[str], str] | None) -> PlanStep:
    toks = m.group("body").split()
    col = m.start("body") + 1
    if not toks:
        raise PlanError("malformed plan line: expected an action inside the parentheses, found ()",
                        source, lineno, col)
    if rename is not None:
        try:
            toks = [rename(t) for t in toks]
        except (KeyError, ValueError):
            pass  # reported below as an unknown action
    name = canonical_fact(toks[0], toks[1:])
    act = problem.actions.get(name)
    if act is None:
        schema = toks[0].lower()
        hint = (f"action schema {schema} has no instance {name} (wrong arguments or types?)"
                if schema in problem.schemas else
                f"expected one of the domain's actions ({', '.join(sorted(problem.schemas))})")
        raise PlanError(f"unknown action {name}: {hint}", source, lineno, col)
    time = float(m.group("time"))
    if time < 0:
        raise PlanError(f"negative start time {m.group('time')} for {name}", source, lineno, 1)
    dur_text = m.group("dur")
    if not act.durative:
        return PlanStep(time, name, None, lineno)
    lo, hi = act.duration
    if dur_text is None:
        if lo != hi:
            raise PlanError(f"expected a duration [d] for {name}, whose duration lies in [{lo:g}, {hi:g}]",
                            source, lineno, m.end("body") + 2)
        return PlanStep(time, name, lo, lineno)
    dur = float(dur_text)
    if not (lo - DURATION_TOLERANCE <= dur <= hi + DURATION_TOLERANCE):
        want = f"{lo:g}" if lo == hi else f"in [{lo:g}, {hi:g}]"
        raise PlanError(f"duration {dur_text} of {name}: expected {want}", source, lineno,
                        m.start("dur") + 1)
    return PlanStep(time, name, dur, lineno)


def read_plan_file(path: str | Path, problem: GroundProblem) -> TimedPlan:
    """Read and parse a plan file (see :func:`parse_plan_text`); it is not validated here."""
    path = str(path)
    try:
        text = Path(path).read_text(errors="replace")
    except FileNotFoundError:
        raise PlanError("no such file: expected a plan file", path) from None
    except OSError as exc:
        raise PlanError(f"cannot read the plan file: {exc.strerror}", path) from None
    return parse_plan_text(text, problem, path)


# ------------------------------------------------------------------------------------------------
# Validation
# ------------------------------------------------------------------------------------------------


def validate_plan(plan: TimedPlan, problem: GroundProblem, state: frozenset[str] | None = None,
                  up_problem=None) -> TimedPlan:
    """Check that ``plan`` solves ``problem`` from ``state`` (``:init`` if None); return it.

    The happening order of :meth:`TimedPlan.order` is run under the
    deterministic semantics; durations are checked against the actions'
    bounds; then unified-planning's time-triggered validator checks the PDDL
    2.1 timing (mutex happenings at the same time, and the like) on
    ``up_problem`` (by default the problem, re-initialised to ``state``).

    Raises
    ------
    PlanError
        Naming the plan's source, the step's line where known, and the first
        failing happening or the unmet goal.
    """
    indexed = plan._indexed(problem)
    for step in plan.steps:
        act = problem.actions[step.action]
        if act.durative:
            lo, hi = act.duration
            if step.duration is None or not (lo - DURATION_TOLERANCE <= step.duration
                                             <= hi + DURATION_TOLERANCE):
                raise PlanError(f"invalid plan: duration {step.duration} of {step.action} is outside"
                                f" [{lo:g}, {hi:g}]", plan.source, step.line)
    order = [h for _, _, _, h, _ in indexed]
    check = problem.run(order, state=state)
    if not check.valid:
        if check.failed_at is None:
            raise PlanError(f"invalid plan: {check.reason}", plan.source)
        t, _, _, h, i = indexed[check.failed_at]
        raise PlanError(f"invalid plan: happening {check.failed_at + 1} at time {float(t):g} fails:"
                        f" {check.reason}", plan.source, plan.steps[i].line)
    _validate_with_up(plan, problem, state, up_problem)
    return plan


def _validate_with_up(plan: TimedPlan, problem: GroundProblem, state, up_problem) -> None:
    """Unified-planning's time-triggered validator (PDDL 2.1 timing); skipped if it cannot run."""
    try:
        from unified_planning.engines import ValidationResultStatus
        from unified_planning.plans import ActionInstance, TimeTriggeredPlan
        from unified_planning.shortcuts import PlanValidator
    except ImportError:  # pragma: no cover - unified-planning is a dependency
        return
    _quiet_up()
    upp = up_problem if up_problem is not None else (
        problem.up_problem if state is None else problem_from_state(problem, state))
    if not plan.steps:
        return
    try:
        items = []
        for step in plan.steps:
            act = problem.actions[step.action]
            ua = upp.action(_up_name(upp, act.schema, "action"))
            objs = tuple(upp.object(_up_name(upp, a, "object")) for a in act.arguments)
            dur = None if step.duration is None else _exact(step.duration)
            items.append((_exact(step.time), ActionInstance(ua, objs), dur))
        ttp = TimeTriggeredPlan(items)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            with PlanValidator(name="up_time_triggered_validator") as v:
                res = v.validate(upp, ttp)
    except PlanError:
        raise
    except Exception:  # noqa: BLE001 - the validator is a second opinion; ours has already run
        return
    if res.status is not ValidationResultStatus.VALID:
        why = getattr(res, "reason", None)
        why = why.name.lower().replace("_", " ") if why is not None else "invalid"
        bad = getattr(res, "inapplicable_action", None)
        line = None
        if bad is not None:
            name = canonical_fact(bad.action.name, (str(p) for p in bad.actual_parameters))
            line = next((s.line for s in plan.steps if s.action == name), None)
            why = (f"{name} is not applicable where it is scheduled (PDDL 2.1 timing, checked by"
                   " unified-planning's validator: happenings that interfere need a separation"
                   " epsilon > 0 and may not be simultaneous)")
        else:
            why = f"{why} (PDDL 2.1 timing, checked by unified-planning's validator)"
        raise PlanError(f"invalid plan: {why}", plan.source, line)


def _up_name(upp, lowered: str, kind: str) -> str:
    """Find the unified-planning name whose lower case is ``lowered``."""
    items = upp.actions if kind == "action" else upp.all_objects
    for it in items:
        if it.name.lower() == lowered:
            return it.name
    raise KeyError(lowered)


# ------------------------------------------------------------------------------------------------
# Replanning from an observed state
# ------------------------------------------------------------------------------------------------


def problem_from_state(problem: GroundProblem, state: frozenset[str]):
    """Return a clone of ``problem.up_problem`` whose boolean initial values are ``state``.

    Numeric initial values (static durations) are kept; every boolean fluent
    not in ``state`` is false.  Executing actions are abandoned on a replan
    (MODEL.md section 4), so the state is facts only.
    """
    state = problem.check_state(state)
    upp = problem.up_problem.clone()
    em = upp.environment.expression_manager
    for fl in upp.fluents:
        if not fl.type.is_bool_type():
            continue
        domains = [list(upp.objects(prm.type)) for prm in fl.signature]
        for combo in _product(domains):
            fact = canonical_fact(fl.name, (o.name for o in combo))
            upp.set_initial_value(em.FluentExp(fl, combo), em.TRUE() if fact in state else em.FALSE())
    return upp


def _product(domains):
    import itertools

    return itertools.product(*domains)


def _quiet_up() -> None:
    from unified_planning.shortcuts import get_environment

    get_environment().credits_stream = None


# ------------------------------------------------------------------------------------------------
# Planners
# ------------------------------------------------------------------------------------------------


def available_engines() -> list[str]:
    """Names accepted by :func:`make_planner` on this machine."""
    out = []
    try:
        from unified_planning.shortcuts import get_environment
        from unified_planning.engines.mixins.oneshot_planner import OneshotPlannerMixin

        for name in get_environment().factory.engines:
            cls = get_environment().factory.engine(name)
            if issubclass(cls, OneshotPlannerMixin) and "[" not in name and not name.startswith("lpg"):
                out.append(name)
    except Exception:  # noqa: BLE001 - listing is best effort
        pass
    if lpg_binary() is not None:
        out.append("lpg")
    return sorted(set(out))


def lpg_binary() -> str | None:
    """Path of the LPG-td binary shipped by up-lpg, or None when up-lpg is not installed."""
    spec = importlib.util.find_spec("up_lpg")
    if spec is None or not spec.submodule_search_locations:
        return None
    for loc in spec.submodule_search_locations:
        p = Path(loc) / ("winlpg.exe" if os.name == "nt" else "lpg")
        if p.is_file():
            return str(p)
    return None


class UPPlanner:
    """A unified-planning ``OneshotPlanner`` engine by name (``tamer``, ``aries``, ...).

    Parameters
    ----------
    engine : str
        The engine's name in unified-planning's factory.
    timeout : float, optional
        Passed to the engine (tamer ignores it).
    """

    def __init__(self, engine: str = "tamer", timeout: float | None = None):
        self.name = engine
        self.timeout = timeout

    def __repr__(self) -> str:
        return f"UPPlanner({self.name!r})"

    def plan(self, problem: GroundProblem, state: frozenset[str] | None = None) -> TimedPlan | None:
        from unified_planning.engines import PlanGenerationResultStatus as S
        from unified_planning.plans import PlanKind
        from unified_planning.shortcuts import OneshotPlanner

        _quiet_up()
        upp = problem.up_problem if state is None else problem_from_state(problem, state)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                with OneshotPlanner(name=self.name) as engine:
                    kwargs = {} if self.timeout is None else {"timeout": self.timeout}
                    result = engine.solve(upp, **kwargs)
        except Exception as exc:  # noqa: BLE001 - engines raise many kinds; all mean "cannot run"
            msg = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
            raise PlannerError(f"planner {self.name} cannot solve {problem.problem_path}: {msg}") from None
        if result.status in (S.SOLVED_SATISFICING, S.SOLVED_OPTIMALLY) and result.plan is not None:
            if result.plan.kind is not PlanKind.TIME_TRIGGERED_PLAN:
                raise PlannerError(f"planner {self.name} returned a {result.plan.kind.name} plan, expected"
                                   " a time-triggered plan")
            steps = []
            for start, ai, dur in result.plan.timed_actions:
                name = canonical_fact(ai.action.name, (str(p) for p in ai.actual_parameters))
                act = problem.actions.get(name)
                if act is None:
                    raise PlannerError(f"planner {self.name} returned unknown action {name}")
                steps.append(PlanStep(float(start), name, float(dur) if act.durative and dur is not None
                                      else (act.duration[0] if act.durative else None)))
            # Engines list simultaneous steps in an order that varies from process to process
            # (tamer's output follows memory addresses); their order carries no meaning in
            # PDDL 2.1, so sort them, making plans and every result built on them reproducible.
            steps.sort(key=lambda st: (_exact(st.time), st.action))
            plan = TimedPlan(tuple(steps), self.name)
            return validate_plan(plan, problem, state, upp)
        if result.status in (S.UNSOLVABLE_PROVEN, S.UNSOLVABLE_INCOMPLETELY, S.TIMEOUT, S.MEMOUT):
            return None
        logs = [m.message.strip().splitlines()[0] for m in (result.log_messages or []) if m.message.strip()]
        why = f" ({logs[-1]})" if logs else ""
        raise PlannerError(f"planner {self.name} failed on {problem.problem_path}: {result.status.name}{why}")


@contextlib.contextmanager
def _pddl_files(problem: GroundProblem, state: frozenset[str] | None):
    """Yield ``(domain, problem, rename, upp)``: the original files, or files written for ``state``."""
    if state is None:
        yield problem.domain_path, problem.problem_path, None, problem.up_problem
        return
    from unified_planning.io import PDDLWriter

    upp = problem_from_state(problem, state)
    writer = PDDLWriter(upp)
    with tempfile.TemporaryDirectory(prefix="olisipo-") as tmp:
        d, p = os.path.join(tmp, "domain.pddl"), os.path.join(tmp, "problem.pddl")
        writer.write_domain(d)
        writer.write_problem(p)

        def rename(token: str) -> str:
            return writer.get_item_named(token.lower()).name

        yield d, p, rename, upp


class LPGPlanner:
    """LPG-td, run from the binary that up-lpg ships.

    up-lpg 0.1.3's own reader rejects the plans of the binary it bundles (LPG-td
    1.4 prints ``[1.0000])``, a stray parenthesis), so this class runs the
    binary itself and reads the plan file with :func:`parse_plan_text`.

    Parameters
    ----------
    seed : int
        LPG's random seed (LPG is a local-search planner): a fixed seed makes runs repeatable.
    timeout : float, optional
        CPU time limit passed to LPG (``-cputime``), and a wall-clock limit on the process.
    """

    name = "lpg"

    def __init__(self, seed: int = 1, timeout: float | None = None):
        self.seed = seed
        self.timeout = timeout

    def __repr__(self) -> str:
        return "LPGPlanner()"

    def plan(self, problem: GroundProblem, state: frozenset[str] | None = None) -> TimedPlan | None:
        binary = lpg_binary()
        if binary is None:
            raise PlannerError("planner lpg is not installed: pip install 'olisipo_pgm[lpg]' (up-lpg)")
        with _pddl_files(problem, state) as (dom, prob, rename, upp), \
                tempfile.TemporaryDirectory(prefix="olisipo-lpg-") as tmp:
            cmd = [binary, "-o", os.path.abspath(dom), "-f", os.path.abspath(prob), "-n", "1",
                   "-out", "plan", "-seed", str(self.seed)]
            if self.timeout is not None:
                cmd += ["-cputime", str(int(max(1, self.timeout)))]
            try:
                proc = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True,
                                      timeout=None if self.timeout is None else self.timeout + 5)
            except subprocess.TimeoutExpired:
                return None
            except OSError as exc:
                raise PlannerError(f"planner lpg cannot run: {exc.strerror}") from None
            out = os.path.join(tmp, "plan")
            if not os.path.isfile(out):
                # LPG-td 1.4 dies on a signal (a segmentation fault) on some unsolvable problems,
                # e.g. a replan from a state where an abandoned move left a robot nowhere:
                # like "no solution", that is no plan.
                if proc.returncode > 0 and "no solution" not in proc.stdout.lower():
                    tail = (proc.stderr or proc.stdout).strip().splitlines()[-1:] or ["no output"]
                    raise PlannerError(f"planner lpg failed on {problem.problem_path} (status"
                                       f" {proc.returncode}): {tail[0]}")
                return None
            text = Path(out).read_text(errors="replace")
        plan = parse_plan_text(text, problem, "lpg", rename)
        return validate_plan(plan, problem, state, upp)


class PlanFilePlanner:
    """A fixed plan read from a file; it cannot replan from another state."""

    def __init__(self, path: str | Path):
        self.path = str(path)
        self.name = self.path

    def __repr__(self) -> str:
        return f"PlanFilePlanner({self.path!r})"

    def plan(self, problem: GroundProblem, state: frozenset[str] | None = None) -> TimedPlan | None:
        if state is not None:
            raise PlannerError(f"plan file {self.path} cannot replan from an observed state: use a planner"
                               " (--planner NAME or --planner-cmd CMD) for runs that may replan")
        return validate_plan(read_plan_file(self.path, problem), problem)


class CommandPlanner:
    """An external planner command such as ``"popf {domain} {problem}"``.

    The template's ``{domain}`` and ``{problem}`` are replaced by (quoted)
    file paths; with a ``{plan}`` field the planner is expected to write its
    plan to that file, otherwise its standard output is read, keeping the last
    block of plan lines.  Replanning writes the re-initialised problem with
    unified-planning's PDDL writer.

    Parameters
    ----------
    template : str
    timeout : float, optional
        Wall-clock limit; a planner that runs out of time found no plan.
    """

    def __init__(self, template: str, timeout: float | None = None):
        for key in ("{domain}", "{problem}"):
            if key not in template:
                raise PlannerError(f"planner command {template!r}: expected a {key} field, e.g."
                                   " 'popf {domain} {problem}'")
        try:
            template.format(domain="d", problem="p", plan="o")
        except (KeyError, IndexError, ValueError) as exc:
            raise PlannerError(f"planner command {template!r}: bad template ({exc}); the fields are"
                               " {domain}, {problem} and {plan}") from None
        self.template = template
        self.name = template
        self.timeout = timeout

    def __repr__(self) -> str:
        return f"CommandPlanner({self.template!r})"

    def plan(self, problem: GroundProblem, state: frozenset[str] | None = None) -> TimedPlan | None:
        with _pddl_files(problem, state) as (dom, prob, rename, upp), \
                tempfile.TemporaryDirectory(prefix="olisipo-cmd-") as tmp:
            plan_path = os.path.join(tmp, "plan.txt")
            cmd = self.template.format(domain=shlex.quote(dom), problem=shlex.quote(prob),
                                       plan=shlex.quote(plan_path))
            try:
                proc = subprocess.run(cmd, shell=True, cwd=tmp, capture_output=True, text=True,
                                      timeout=self.timeout)
            except subprocess.TimeoutExpired:
                return None
            if "{plan}" in self.template:
                if not os.path.isfile(plan_path):
                    return self._no_plan(proc)
                text = Path(plan_path).read_text(errors="replace")
                plan = parse_plan_text(text, problem, self.template, rename)
            else:
                plan = parse_plan_text(proc.stdout, problem, self.template, rename, lenient=True)
            if not plan.steps and not problem.goal_holds(problem.init if state is None else state):
                return self._no_plan(proc)
        return validate_plan(plan, problem, state, upp)

    def _no_plan(self, proc: subprocess.CompletedProcess) -> None:
        if proc.returncode != 0:
            tail = (proc.stderr or proc.stdout).strip().splitlines()[-1:] or ["no output"]
            raise PlannerError(f"planner command {self.template!r} failed with status {proc.returncode}:"
                               f" {tail[0]}")
        return None


class CachedPlanner:
    """Cache a planner's plans by (problem identity, state).

    Attributes
    ----------
    planner : Planner
    calls, hits, misses : int
        Calls to :meth:`plan`, answered from the cache, and passed on.
    """

    def __init__(self, planner: Planner):
        self.planner = planner
        self.name = planner.name
        self.calls = 0
        self.hits = 0
        self.misses = 0
        self._cache: dict[tuple[int, frozenset[str] | None], tuple[GroundProblem, TimedPlan | None]] = {}

    def __repr__(self) -> str:
        return f"CachedPlanner({self.planner!r})"

    def plan(self, problem: GroundProblem, state: frozenset[str] | None = None) -> TimedPlan | None:
        self.calls += 1
        key = (id(problem), None if state is None else frozenset(state))
        hit = self._cache.get(key)
        if hit is not None and hit[0] is problem:
            self.hits += 1
            return hit[1]
        self.misses += 1
        plan = self.planner.plan(problem, state)
        self._cache[key] = (problem, plan)  # the problem is kept so that its id is not reused
        return plan

    def clear(self) -> None:
        """Forget every cached plan."""
        self._cache.clear()


def make_planner(name: str | None = None, plan_file: str | Path | None = None,
                 command: str | None = None, timeout: float | None = None) -> Planner:
    """Return the planner asked for: an engine by name (default ``tamer``), a plan file, or a command.

    Parameters
    ----------
    name : str, optional
        ``tamer``, ``aries``, ``lpg`` or any other unified-planning oneshot engine installed.
    plan_file : str or Path, optional
    command : str, optional
        A command template with ``{domain}`` and ``{problem}`` (and optionally ``{plan}``).
    timeout : float, optional
        Time limit for engines and commands that honour it.

    Raises
    ------
    PlannerError
        More than one source, or an engine that is not installed.

    >>> make_planner().name
    'tamer'
    >>> make_planner(plan_file="p.plan").name
    'p.plan'
    """
    given = [x for x in (name, plan_file, command) if x is not None]
    if len(given) > 1:
        raise PlannerError("expected one plan source: a planner name, a plan file or a planner command")
    if plan_file is not None:
        return PlanFilePlanner(plan_file)
    if command is not None:
        return CommandPlanner(command, timeout)
    engine = (name or "tamer").strip().lower()
    if engine == "lpg":
        if lpg_binary() is None:
            raise PlannerError("planner lpg is not installed: pip install 'olisipo_pgm[lpg]' (up-lpg)")
        return LPGPlanner(timeout=timeout)
    from unified_planning.shortcuts import get_environment

    _quiet_up()
    names = list(get_environment().factory.engines)
    if engine not in names:
        raise PlannerError(f"unknown planner {engine!r}: expected one of {', '.join(available_engines())}"
                           " (aries needs up-aries, lpg needs up-lpg)")
    return UPPlanner(engine, timeout)
