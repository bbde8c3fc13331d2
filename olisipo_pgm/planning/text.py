"""The plan text format: ``t: (action a1 a2) [duration]`` lines, as POPF, OPTIC and LPG print them.
"""

from __future__ import annotations

import math
import os
import re
from collections.abc import Callable
from pathlib import Path

from ..errors import InputError, PlanError
from ..files import check_regular
from ..pddl import GroundProblem, canonical_fact
from .plans import DURATION_TOLERANCE, PlanStep, TimedPlan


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
    >>> parse_plan_text("0.0 (go_maintain_machine m1)", p, "x.plan")   # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    olisipo_pgm.errors.PlanError: x.plan:1:1: malformed plan line: expected 't: (action args) [duration]', found ...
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
    if not math.isfinite(time):
        raise PlanError(f"start time {m.group('time')} of {name}: expected a finite number", source, lineno,
                        m.start("time") + 1)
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
    if not math.isfinite(dur):
        raise PlanError(f"duration {dur_text} of {name}: expected a finite number", source, lineno,
                        m.start("dur") + 1)
    # planners print durations rounded (LPG: 4 decimals, 1.2222 for 11/9): accept half a unit of the
    # last printed digit, and keep the domain's value (the bound) for what rounding put outside it
    tol = max(DURATION_TOLERANCE, _print_precision(dur_text))
    if not (lo - tol <= dur <= hi + tol):
        want = f"{lo:g}" if lo == hi else f"in [{lo:g}, {hi:g}]"
        raise PlanError(f"duration {dur_text} of {name}: expected {want}", source, lineno,
                        m.start("dur") + 1)
    return PlanStep(time, name, min(max(dur, lo), hi), lineno)


def _print_precision(text: str) -> float:
    """Half a unit of the last digit of a printed decimal number: ``"1.2222"`` -> 5e-05."""
    mantissa, _, exp = text.lower().partition("e")
    decimals = len(mantissa.partition(".")[2])
    return 0.5 * 10.0 ** (-decimals + (int(exp) if exp else 0)) + 1e-12


def read_plan_file(path: str | Path, problem: GroundProblem) -> TimedPlan:
    """Read and parse a plan file (see :func:`parse_plan_text`); it is not validated here."""
    path = str(path)
    if os.path.lexists(path) and not os.path.isdir(path):
        try:   # a device, a FIFO, a symlink loop or a huge file: refused before a byte is read
            check_regular(path, "a plan file")
        except InputError as exc:
            raise PlanError(exc.message, path) from None
    try:
        text = Path(path).read_text(errors="replace")
    except FileNotFoundError:
        raise PlanError("no such file: expected a plan file", path) from None
    except OSError as exc:
        raise PlanError(f"cannot read the plan file: {exc.strerror}", path) from None
    return parse_plan_text(text, problem, path)
