"""Ground, immutable PDDL 2.1 problems read with unified-planning.

unified-planning's PDDL reader parses the files; this module grounds the
result into the project's own representation (docs/MODEL.md section 1): facts,
ground actions with at-start / over-all / at-end conditions and at-start /
at-end effects, happenings, the initial state and the goal, all printed in the
canonical strings ``(pred a1 a2)``, ``start (name a1 a2)``, ``end (name a1
a2)`` and ``(name a1 a2)``.

It also holds the deterministic semantics of happenings (every effect takes
place, nothing changes on its own), which the offline phase, the search and
the plan validator share.

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> problem = load_problem(*bundled("sf3").pddl_paths())
>>> len(problem.facts), len(problem.actions)
(6, 3)
>>> start = Happening.parse("start (go_maintain_machine m1)")
>>> [str(lit) for lit in problem.conditions(start)]
['(machine_is_working m1)']
>>> sorted(problem.successor(problem.init, start) - problem.init)
[]
"""

from __future__ import annotations

import enum
import itertools
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any

from .errors import InputError, PDDLError, UnsupportedFeatureError

__all__ = [
    "Literal",
    "HappeningKind",
    "Happening",
    "Action",
    "GroundProblem",
    "OrderCheck",
    "load_problem",
    "domain_name",
    "canonical_fact",
    "parse_fact",
    "parse_literal",
]

_TOKEN = re.compile(r"[^\s()]+")


def canonical_fact(predicate: str, args: Iterable[str] = ()) -> str:
    """Return the canonical string of a ground atom, e.g. ``(robot_at r1 wp2)``."""
    return "(" + " ".join([predicate.lower(), *(a.lower() for a in args)]) + ")"


def _tokens(text: str) -> list[str]:
    return _TOKEN.findall(text.lower())


def parse_fact(text: str) -> str:
    """Normalise a fact written ``(pred a b)``, ``pred(a, b)`` or ``pred#a#b``.

    >>> parse_fact("  ( Robot_At  r1 wp2 ) ")
    '(robot_at r1 wp2)'
    >>> parse_fact("machine_is_working#m1")
    '(machine_is_working m1)'
    """
    body = text.strip()
    if "#" in body and "(" not in body:
        toks = body.lower().split("#")
    else:
        toks = _tokens(body.replace(",", " "))
    if not toks or not all(toks):
        raise InputError(f"expected a fact such as (pred a1 a2), found {text!r}")
    return canonical_fact(toks[0], toks[1:])


@dataclass(frozen=True, slots=True, order=True)
class Literal:
    """A fact or its negation.

    >>> str(Literal("(door_is_open d1)", False))
    '(not (door_is_open d1))'
    """

    fact: str
    positive: bool = True

    def __str__(self) -> str:
        return self.fact if self.positive else f"(not {self.fact})"

    def holds(self, state: frozenset[str] | set[str]) -> bool:
        """Return whether the literal is true in a state given as its set of true facts."""
        return (self.fact in state) == self.positive

    def negated(self) -> Literal:
        """Return the complementary literal."""
        return Literal(self.fact, not self.positive)


def parse_literal(text: str) -> Literal:
    """Parse ``(pred a)`` or ``(not (pred a))`` into a :class:`Literal`.

    >>> parse_literal("(not (p a))")
    Literal(fact='(p a)', positive=False)
    """
    toks = _tokens(text)
    if toks[:1] == ["not"]:
        inner = text.strip()
        inner = inner[inner.lower().index("not") + 3:].strip()
        if inner.endswith(")"):
            inner = inner[:-1]
        return Literal(parse_fact(inner), False)
    return Literal(parse_fact(text), True)


class HappeningKind(str, enum.Enum):
    """The three kinds of happening of docs/MODEL.md section 1."""

    START = "start"
    END = "end"
    INSTANT = "instant"


@dataclass(frozen=True, slots=True, order=True)
class Happening:
    """The unit of dispatch: the start or end of a durative action, or an instantaneous action.

    >>> h = Happening.parse("END  (Go_To_Machine m1 m2)")
    >>> str(h), h.kind.value, h.action
    ('end (go_to_machine m1 m2)', 'end', '(go_to_machine m1 m2)')
    """

    kind: HappeningKind
    action: str

    def __str__(self) -> str:
        if self.kind is HappeningKind.INSTANT:
            return self.action
        return f"{self.kind.value} {self.action}"

    @classmethod
    def parse(cls, text: str) -> Happening:
        """Parse a canonical happening string (case and spacing are normalised)."""
        body = text.strip()
        low = body.lower()
        for kind in (HappeningKind.START, HappeningKind.END):
            if low.startswith(kind.value) and body[len(kind.value):].lstrip().startswith("("):
                return cls(kind, parse_fact(body[len(kind.value):]))
        if not body.startswith("("):
            raise InputError(
                f"expected a happening 'start (a ...)', 'end (a ...)' or '(a ...)', found {text!r}")
        return cls(HappeningKind.INSTANT, parse_fact(body))

    @property
    def is_start(self) -> bool:
        return self.kind is HappeningKind.START

    @property
    def is_end(self) -> bool:
        return self.kind is HappeningKind.END


@dataclass(frozen=True, slots=True)
class Action:
    """A ground action.

    For an instantaneous action the precondition is ``start_conditions`` and
    the effect ``start_effects``; its other fields are empty.  Effect tuples
    are normalised: when a happening both adds and deletes a fact, only the
    add is kept (docs/MODEL.md section 3, "the add wins").
    """

    name: str
    schema: str
    arguments: tuple[str, ...]
    durative: bool
    duration: tuple[float, float]
    start_conditions: tuple[Literal, ...]
    overall_conditions: tuple[Literal, ...]
    end_conditions: tuple[Literal, ...]
    start_effects: tuple[Literal, ...]
    end_effects: tuple[Literal, ...]

    @property
    def start(self) -> Happening:
        return Happening(HappeningKind.START if self.durative else HappeningKind.INSTANT, self.name)

    @property
    def end(self) -> Happening:
        if not self.durative:
            raise InputError(f"{self.name} is instantaneous and has no end")
        return Happening(HappeningKind.END, self.name)

    def happenings(self) -> tuple[Happening, ...]:
        """Return ``(start, end)`` for a durative action, ``(action,)`` otherwise."""
        return (self.start, self.end) if self.durative else (self.start,)


@dataclass(frozen=True, slots=True)
class OrderCheck:
    """Outcome of running happenings under the deterministic semantics."""

    valid: bool
    state: frozenset[str]
    executing: frozenset[str]
    failed_at: int | None = None
    reason: str | None = None


@dataclass(frozen=True, slots=True)
class GroundProblem:
    """A ground PDDL 2.1 problem without numeric change.

    Attributes
    ----------
    name, domain_name : str
        The problem's and the domain's names.
    facts : tuple of str
        Every ground atom of every predicate over the typed objects, sorted.
    actions : Mapping[str, Action]
        Every ground action instance by canonical name.
    init : frozenset of str
        The facts true in ``:init``.
    goal : tuple of Literal
        The goal, a conjunction of literals.
    predicates, schemas : Mapping[str, tuple of str]
        Parameter types of each predicate and action schema.
    objects : Mapping[str, str]
        Type of each object.
    domain_path, problem_path : str
        Where the problem was read from.
    up_problem : unified_planning.model.Problem
        The parsed problem, kept for planners and validators.
    up_names : Mapping[str, str]
        The internal (unified-planning) name of each predicate, function or
        type the reader renamed (a name an action or object also has, an
        ``either`` type), by the user's name; empty when nothing was renamed.
        Every output uses the user's names; only code that builds
        unified-planning expressions needs this.
    added_facts, deleted_facts : frozenset of str
        The facts some happening adds, and deletes (computed from ``actions``).
    """

    name: str
    domain_name: str
    facts: tuple[str, ...]
    actions: Mapping[str, Action]
    init: frozenset[str]
    goal: tuple[Literal, ...]
    predicates: Mapping[str, tuple[str, ...]]
    schemas: Mapping[str, tuple[str, ...]]
    objects: Mapping[str, str]
    domain_path: str
    problem_path: str
    up_problem: Any = field(compare=False, repr=False)
    up_names: Mapping[str, str] = field(default_factory=lambda: MappingProxyType({}), compare=False, repr=False)
    fact_index: Mapping[str, int] = field(init=False, compare=False, repr=False)
    added_facts: frozenset[str] = field(init=False, compare=False, repr=False)
    deleted_facts: frozenset[str] = field(init=False, compare=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "fact_index",
                           MappingProxyType({f: i for i, f in enumerate(self.facts)}))
        effects = [lit for a in self.actions.values() for lit in a.start_effects + a.end_effects]
        object.__setattr__(self, "added_facts", frozenset(lit.fact for lit in effects if lit.positive))
        object.__setattr__(self, "deleted_facts", frozenset(lit.fact for lit in effects if not lit.positive))

    # -- vocabulary ---------------------------------------------------------------------------

    def action(self, name: str) -> Action:
        """Return the ground action named ``name`` (canonical or loosely written)."""
        key = parse_fact(name)
        try:
            return self.actions[key]
        except KeyError:
            raise KeyError(f"unknown action {key}") from None

    def happening(self, text: str | Happening) -> Happening:
        """Parse and check a happening of this problem.

        Raises
        ------
        InputError
            If the string is malformed, names an unknown action, or the kind does
            not match the action (``start`` of an instantaneous action).
        """
        h = text if isinstance(text, Happening) else Happening.parse(text)
        if h.action not in self.actions:
            raise InputError(f"unknown action {h.action} in happening {str(h)!r}")
        if self.actions[h.action].durative == (h.kind is HappeningKind.INSTANT):
            raise InputError(f"{h.action} is {'durative' if h.kind is HappeningKind.INSTANT else 'instantaneous'}:"
                             f" {str(h)!r} is not one of its happenings")
        return h

    def fact(self, text: str) -> str:
        """Return the canonical fact for ``text``, raising :class:`~olisipo_pgm.errors.InputError` if the problem lacks it."""
        f = parse_fact(text)
        if f not in self.fact_index:
            raise InputError(f"unknown fact {f}")
        return f

    def up_fluent_name(self, predicate: str) -> str:
        """The unified-planning name of ``predicate`` (the user's name unless the reader renamed it)."""
        return self.up_names.get(predicate.lower(), predicate.lower())

    def facts_of(self, predicate: str) -> tuple[str, ...]:
        """Return every fact of ``predicate``."""
        head = "(" + predicate.lower()
        return tuple(f for f in self.facts if f == head + ")" or f.startswith(head + " "))

    # -- happenings ---------------------------------------------------------------------------

    def conditions(self, h: Happening) -> tuple[Literal, ...]:
        """At-start conditions of a start, at-end of an end, the precondition of an instantaneous action."""
        a = self.actions[h.action]
        return a.end_conditions if h.kind is HappeningKind.END else a.start_conditions

    def effects(self, h: Happening) -> tuple[Literal, ...]:
        """The (normalised) effects of a happening."""
        a = self.actions[h.action]
        return a.end_effects if h.kind is HappeningKind.END else a.start_effects

    def invariants(self, action: str) -> tuple[Literal, ...]:
        """The over-all conditions of an action (empty for an instantaneous one)."""
        return self.actions[action].overall_conditions

    # -- deterministic semantics --------------------------------------------------------------

    def goal_holds(self, state: frozenset[str] | set[str]) -> bool:
        """Return whether every goal literal holds in ``state``."""
        return all(lit.holds(state) for lit in self.goal)

    def unreachable_goal(self, state: frozenset[str] | None = None) -> str | None:
        """Say why no plan from ``state`` (``:init`` if None) can reach the goal, judged on the goal alone.

        Two reasons are found without planning: the goal requires a fact and
        its negation; or it requires a fact no action changes (none adds it,
        or none deletes it) with the other value where the plan starts.

        Returns
        -------
        str or None
            ``"the goal requires both (g) and (not (g))"``, ``"the goal requires
            (g), which no action adds and :init lacks"`` (``the observed state``
            for a state), or None when neither applies.

        Examples
        --------
        >>> from olisipo_pgm.data import bundled
        >>> p = load_problem(*bundled("sf3").pddl_paths())
        >>> p.unreachable_goal() is None
        True
        """
        wanted = {lit.fact for lit in self.goal if lit.positive}
        for lit in self.goal:
            if not lit.positive and lit.fact in wanted:
                return f"the goal requires both {lit.fact} and {lit}"
        s = self.init if state is None else state
        where = ":init" if state is None else "the observed state"
        for lit in self.goal:
            if lit.positive and lit.fact not in s and lit.fact not in self.added_facts:
                return f"the goal requires {lit.fact}, which no action adds and {where} lacks"
            if not lit.positive and lit.fact in s and lit.fact not in self.deleted_facts:
                return f"the goal requires {lit}, which no action deletes and {where} has"
        return None

    def successor(self, state: frozenset[str], h: Happening) -> frozenset[str]:
        """Return the state after ``h`` with every effect taking place."""
        effs = self.effects(h)
        if not effs:
            return state
        dels = {lit.fact for lit in effs if not lit.positive}
        adds = {lit.fact for lit in effs if lit.positive}
        return frozenset((state - dels) | adds)

    def run(self, order: Iterable[Happening], state: frozenset[str] | None = None,
            executing: Iterable[str] = (), require_goal: bool = True) -> OrderCheck:
        """Run happenings in order under the deterministic semantics.

        A start needs its at-start conditions and its action not executing; an
        end needs its action executing and its at-end conditions; after every
        happening the over-all conditions of every executing action must hold.
        With ``require_goal`` the run is valid only if at the end the goal
        holds and nothing is executing.

        Parameters
        ----------
        order : iterable of Happening
        state : frozenset of str, optional
            Initial state; defaults to ``init``.
        executing : iterable of str
            Actions already executing.
        require_goal : bool

        Returns
        -------
        OrderCheck
        """
        s = self.init if state is None else frozenset(state)
        ex = set(executing)
        for i, h in enumerate(order):
            name = h.action
            if h.kind is HappeningKind.START and name in ex:
                return OrderCheck(False, s, frozenset(ex), i, f"{h}: {name} is already executing")
            if h.kind is HappeningKind.END and name not in ex:
                return OrderCheck(False, s, frozenset(ex), i, f"{h}: {name} is not executing")
            for lit in self.conditions(h):
                if not lit.holds(s):
                    return OrderCheck(False, s, frozenset(ex), i, f"{h}: condition {lit} does not hold")
            s = self.successor(s, h)
            if h.kind is HappeningKind.START:
                ex.add(name)
            elif h.kind is HappeningKind.END:
                ex.discard(name)
            for other in sorted(ex):
                for lit in self.invariants(other):
                    if not lit.holds(s):
                        return OrderCheck(False, s, frozenset(ex), i,
                                          f"{h}: breaks over-all condition {lit} of {other}")
        if require_goal:
            unmet = [str(lit) for lit in self.goal if not lit.holds(s)]
            if unmet:
                return OrderCheck(False, s, frozenset(ex), None, "goal not reached: " + " ".join(unmet))
            if ex:
                return OrderCheck(False, s, frozenset(ex), None,
                                  "actions still executing at the end: " + " ".join(sorted(ex)))
        return OrderCheck(True, s, frozenset(ex))

    def check_state(self, facts: Iterable[str], source: str | None = None) -> frozenset[str]:
        """Canonicalise an observed state (its true facts), refusing unknown facts."""
        out = set()
        for text in facts:
            try:
                out.add(self.fact(text))
            except ValueError as exc:
                raise InputError(f"{exc}: expected a fact of problem {self.name}", source) from None
        return frozenset(out)


# ------------------------------------------------------------------------------------------------
# Reading PDDL with unified-planning
# ------------------------------------------------------------------------------------------------

_FEATURE_TOKENS = {
    "disjunctive conditions (or)": r"\(\s*or\b",
    "implications (imply)": r"\(\s*imply\b",
    "quantified conditions (exists)": r"\(\s*exists\b",
    "quantified formulas (forall)": r"\(\s*forall\b",
    "conditional effects (when)": r"\(\s*when\b",
    "numeric change (increase)": r"\(\s*increase\b",
    "numeric change (decrease)": r"\(\s*decrease\b",
    "numeric change (assign)": r"\(\s*assign\b",
    "numeric change (scale-up)": r"\(\s*scale-up\b",
    "numeric change (scale-down)": r"\(\s*scale-down\b",
    "timed initial literals": r"\(\s*at\s+[0-9.]+",
    "derived predicates": r"\(\s*:derived\b",
    "duration inequalities": r"[<>]=?\s*\?duration",
    "equality": r"\(\s*=\s*\?[a-z]",
}


def _find_line(paths: Iterable[str], pattern: str | None) -> tuple[str, int | None, int | None]:
    """Locate the first match of ``pattern`` in ``paths`` (for errors on features UP accepts)."""
    paths = list(paths)
    if pattern:
        rx = re.compile(pattern, re.IGNORECASE)
        for p in paths:
            try:
                lines = Path(p).read_text(errors="replace").splitlines()
            except OSError:
                continue
            for n, line in enumerate(lines, 1):
                code = line.split(";", 1)[0]
                m = rx.search(code)
                if m:
                    return p, n, m.start() + 1
    return paths[0], None, None


def _unsupported(feature: str, paths: Iterable[str], within: str | None = None,
                 heads: tuple[str, ...] | None = None, predicate=None) -> UnsupportedFeatureError:
    """The error for a feature outside docs/MODEL.md section 1, with the place of its first use.

    The place is the first list with one of ``heads`` (or accepted by
    ``predicate``), inside the action ``within`` when given, else the first
    match of the feature's token; failing both, the action's definition.
    """
    from .pddl_text import _feature, find_construct

    paths = list(paths)
    place = None
    if heads is not None or predicate is not None:
        for p in paths:
            try:
                text = Path(p).read_text(errors="replace")
            except OSError:
                continue
            at = find_construct(text, p, heads, within=within, predicate=predicate)
            if at is not None:
                place = (p, *at)
                break
    if place is None:
        place = _find_line(paths, _FEATURE_TOKENS.get(feature))
    if place[1] is None and within is not None:
        place = _find_line(paths, rf"\(\s*:(?:durative-)?action\s+{re.escape(within)}(?![\w-])")
    return UnsupportedFeatureError(_feature(feature), *place)


_COMPARISONS = ("<", "<=", ">", ">=", "=")


def _numeric_comparison(node) -> bool:
    """A comparison with a function term or a number: ``(<= (f ?x) 3)``, ``(= (g) 0)``."""
    from .pddl_text import Atom, SList

    if node.head not in _COMPARISONS:
        return False
    args = node.items[1:]
    if any(isinstance(a, Atom) and a.low == "?duration" for a in args):
        return False  # a duration constraint, not a condition
    return any(isinstance(a, SList) or (isinstance(a, Atom) and re.match(r"^[-+]?[0-9.]", a.text))
               for a in args)


def _read_up(domain: str, problem: str):
    """Parse the files with unified-planning; return ``(problem, rewrite)``.

    The texts first go through :mod:`olisipo_pgm.pddl_text`: constructs that
    unified-planning would misreport are refused with their place, and
    ``either`` types, name clashes and re-declared constants are rewritten
    (files that need none are parsed as they are).
    """
    from unified_planning.io import PDDLReader

    from .pddl_text import check_text_features, rewrite

    for p in (domain, problem):
        if not Path(p).is_file():
            raise PDDLError("no such file: expected a PDDL file", p)
    # a non-UTF-8 byte is reported in its own file, with its place
    dtext = read_text_file(domain, "the PDDL file", "a PDDL file", PDDLError)
    ptext = read_text_file(problem, "the PDDL file", "a PDDL file", PDDLError)
    try:
        check_text_features(dtext, domain, ptext, problem)
        rw = rewrite(dtext, domain, ptext, problem)
    except RecursionError:
        raise _too_deep(domain, problem) from None
    reader = PDDLReader()
    import pyparsing

    try:
        if rw.changed:
            return reader.parse_problem_string(rw.domain_text, rw.problem_text), rw
        return reader.parse_problem(domain, problem), rw
    except RecursionError:
        raise _too_deep(domain, problem) from None
    except pyparsing.ParseBaseException as exc:
        # Parse the files one by one (only on failure: parsing is most of the loading time)
        # so that the syntax error names the right file.
        _locate_syntax_error(reader, domain, problem)
        raise PDDLError(f"PDDL syntax error: {exc.msg}", domain, exc.lineno, exc.col) from None
    except SyntaxError as exc:
        path, line, col = _locate_up_syntax_error(str(exc.msg), domain, problem)
        if line is None and exc.lineno is None:
            # A semantic error (an undefined type, a wrong arity) that names no file: find it.
            raise _semantic_error(str(exc.msg), domain, problem) from None
        msg = re.split(r"[,.]? (?:found at|from) line:", str(exc.msg), maxsplit=1, flags=re.IGNORECASE)[0]
        for lead in ("Not able to handle: ", "Found invalid expression: "):
            if msg.startswith(lead):
                msg = (f"cannot read {msg[len(lead):]!r}: an undeclared predicate, function, object"
                       " or construct")
        raise PDDLError(f"PDDL error: {msg}", exc.filename or path, exc.lineno or line,
                        exc.offset or col) from None
    except Exception as exc:  # unified-planning raises its own exceptions for semantic errors
        from unified_planning.exceptions import UPException

        if isinstance(exc, KeyError):
            raise PDDLError(f"the problem uses {exc}, which its domain does not declare"
                            " (is it a problem of this domain?)", problem) from None
        m = re.match(r"Name (\S+) already defined", str(exc))
        if m:
            name = m.group(1)
            path, line, col = _find_line((domain, problem), rf"(?<![\w?-]){re.escape(name)}(?![\w-])")
            raise PDDLError(f"the name {name} is declared twice (two of: a type, a predicate, a function,"
                            " an action, an object or constant)", path, line, col) from None
        m = re.match(r"Undefined name found: (\S+?)\.?\s", str(exc) + " ")
        if m:
            name = m.group(1)
            path, line, col = _find_line((domain, problem), rf"(?<![\w-]){re.escape(name)}(?![\w-])")
            raise PDDLError(f"undeclared name {name}: expected a declared predicate, function, object,"
                            " constant or parameter", path, line, col) from None
        if isinstance(exc, (UPException, ValueError, NotImplementedError)):
            raise _semantic_error(str(exc), domain, problem) from None
        raise


_MESSAGE_AT = re.compile(r"(?:found at|from) line: (\d+), col:? (\d+)", re.IGNORECASE)


def read_text_file(path: str, what: str, expected: str, error: type[InputError] = InputError) -> str:
    r"""Read a UTF-8 text file; a missing file, a folder or a non-UTF-8 byte is ``error`` with its place.

    Parameters
    ----------
    path : str
    what : str
        The file in the message ("the probability file").
    expected : str
        What the file should be ("a probability file").
    error : type
        The :class:`~olisipo_pgm.errors.InputError` subclass to raise.

    Examples
    --------
    >>> import tempfile, os
    >>> with tempfile.NamedTemporaryFile("wb", suffix=".pddl", delete=False) as fh:
    ...     _ = fh.write(b"ok\n; caf\xe9")
    >>> read_text_file(fh.name, "the domain", "a PDDL file")
    Traceback (most recent call last):
    ...
    olisipo_pgm.errors.InputError: ...:2:6: cannot read the domain: expected UTF-8 text, found byte 0xe9 (a binary file, or another encoding such as latin-1?)
    >>> os.unlink(fh.name)
    """
    try:
        data = Path(path).read_bytes()
    except FileNotFoundError:
        raise error(f"no such file: expected {expected}", path) from None
    except IsADirectoryError:
        raise error(f"cannot read {what}: is a folder, expected {expected}", path) from None
    except OSError as exc:
        raise error(f"cannot read {what}: {exc.strerror}", path) from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        head = data[:exc.start]
        line = head.count(b"\n") + 1
        col = len(head[head.rfind(b"\n") + 1:].decode("utf-8", errors="replace")) + 1
        raise error(f"cannot read {what}: expected UTF-8 text, found byte 0x{data[exc.start]:02x} (a binary"
                    " file, or another encoding such as latin-1?)", path, line, col) from None


def _deepest(text: str) -> tuple[int, int, int]:
    """``(depth, line, col)`` of the most deeply nested parenthesis of a PDDL text (comments skipped)."""
    depth = best = 0
    where = (1, 1)
    line, col = 1, 0
    comment = False
    for ch in text:
        col += 1
        if ch == "\n":
            line, col, comment = line + 1, 0, False
        elif comment:
            continue
        elif ch == ";":
            comment = True
        elif ch == "(":
            depth += 1
            if depth > best:
                best, where = depth, (line, col)
        elif ch == ")":
            depth -= 1
    return best, *where


def _too_deep(domain: str, problem: str) -> PDDLError:
    """The error of a file nested deeper than the reader's recursion allows: the deeper file, where."""
    found = [(_deepest(Path(p).read_text(errors="replace")), p) for p in (domain, problem)]
    (depth, line, col), path = max(found, key=lambda x: x[0][0])
    return PDDLError(f"expressions nested {depth} deep: expected at most a few hundred levels (the PDDL"
                     " reader recurses once per level)", path, line, col)


def _semantic_error(msg: str, domain: str, problem: str) -> PDDLError:
    """Unified-planning's semantic error in one line, blamed on its file, with a line:col where a name tells.

    The domain is read alone to tell a domain's error (an undefined type, a
    wrong arity in an action) from the problem's.
    """
    from unified_planning.io import PDDLReader

    at = _MESSAGE_AT.search(msg)
    text = _clean_up_message(msg[:at.start()] if at else msg)
    try:
        PDDLReader().parse_problem(domain)
    except Exception:   # the same error without the problem: it is the domain's
        path = domain
    else:
        path = problem
    line, col = (int(at.group(1)), int(at.group(2))) if at else _locate_name(text, path)
    return PDDLError(f"PDDL error: {text}", path, line, col)


def _clean_up_message(msg: str) -> str:
    """``UPExpressionDefinitionError('X')\nError`` -> ``X``: one line, no wrapper, no bare ``Error``."""
    lines = [ln.strip() for ln in msg.splitlines() if ln.strip() and ln.strip() not in ("Error", "Error.")]
    text = " ".join(lines)
    m = re.fullmatch(r"\w*(?:Error|Exception)\((['\"])(.*)\1\)", text)
    if m:
        text = m.group(2)
    return text.rstrip(".") or "unified-planning refused the files"


def _locate_name(text: str, path: str) -> tuple[int | None, int | None]:
    """Line and column in ``path`` of what an error message names (a type, a fluent of the wrong arity)."""
    src = Path(path).read_text(errors="replace")
    lines = src.splitlines()
    m = re.search(r"fluent: (\S+) has arity (\d+) but (\d+) parameters", text)
    if m:
        name, got = m.group(1), int(m.group(3))
        for n, ln in enumerate(lines, 1):
            code = ln.split(";", 1)[0]
            for x in re.finditer(rf"\(\s*{re.escape(name)}\b([^()]*)\)", code, re.IGNORECASE):
                if len(x.group(1).split()) == got:
                    return n, x.start() + 1
        return None, None
    m = re.search(r"type: ([\w-]+)$", text) or re.search(r"['\"]([\w-]+)['\"]", text)
    if m:
        for n, ln in enumerate(lines, 1):
            code = ln.split(";", 1)[0]
            x = re.search(rf"(?<![\w-]){re.escape(m.group(1))}(?![\w-])", code, re.IGNORECASE)
            if x:
                return n, x.start() + 1
    return None, None


_UP_REQUIREMENTS = frozenset(
    ":strips :typing :negative-preconditions :disjunctive-preconditions :equality"
    " :existential-preconditions :universal-preconditions :quantified-preconditions"
    " :conditional-effects :fluents :numeric-fluents :adl :durative-actions :duration-inequalities"
    " :timed-initial-literals :timed-initial-effects :action-costs :hierarchy :method-preconditions"
    " :constraints :contingent :preferences :time :continuous-effects".split())


def _locate_syntax_error(reader, domain: str, problem: str) -> None:
    """Raise the syntax error of whichever file has one, with its line and column."""
    import pyparsing

    for path, kind in ((domain, "domain"), (problem, "problem")):
        text = Path(path).read_text(errors="replace")
        grammar = getattr(reader, "_pp_domain" if kind == "domain" else "_pp_problem", None)
        if grammar is None:  # a reader without the grammar attributes
            return
        try:
            grammar.parse_string(text, parse_all=True)
        except pyparsing.ParseBaseException as exc:
            found = _snippet(exc.line, exc.col)
            _refuse_known_constructs(found, text, path, exc.lineno, exc.col)
            hint = ""
            if found.startswith("(:predicates") and "(:functions" in text.split(found, 1)[0]:
                hint = " (PDDL requires (:predicates ...) before (:functions ...))"
            raise PDDLError(f"PDDL syntax error in the {kind}: {exc.msg}, found {found!r}{hint}",
                            path, exc.lineno, exc.col) from None


def _refuse_known_constructs(found: str, text: str, path: str, line: int, col: int) -> None:
    """Turn a grammar error on a construct we know (derived predicates, a requirement) into a clear one."""
    low = found.lower()
    if low.startswith("(:derived"):
        raise _unsupported("derived predicates", (path,))
    if low.startswith("(:requirements"):
        m = re.search(r"\(\s*:requirements([^)]*)\)", text, re.IGNORECASE)
        flags = m.group(1).lower().split() if m else []
        unknown = [f for f in flags if f not in _UP_REQUIREMENTS]
        if ":derived-predicates" in unknown:
            raise UnsupportedFeatureError(
                "unsupported PDDL feature: derived predicates (requirement :derived-predicates)",
                path, line, col)
        if unknown:
            raise PDDLError(f"unknown requirement {unknown[0]}: expected PDDL 2.1 requirements such as"
                            " :strips :typing :negative-preconditions :durative-actions", path, line, col)


def _locate_up_syntax_error(msg: str, domain: str, problem: str) -> tuple[str, int | None, int | None]:
    """Find the file, line and column of unified-planning's "Not able to handle: X found at line: L, col C"."""
    m = re.search(r"(?:Not able to handle|Found invalid expression): (.*?)[,.]? (?:found at|from) line:"
                  r" (\d+), col (\d+)", msg, re.DOTALL | re.IGNORECASE)
    if not m:
        return problem, None, None
    what, line, col = m.group(1), int(m.group(2)), int(m.group(3))
    head = what.strip()[:15]
    for path in (problem, domain):
        lines = Path(path).read_text(errors="replace").splitlines()
        if 0 < line <= len(lines) and lines[line - 1][col - 1:].startswith(head):
            return path, line, col
    return problem, line, col


def _snippet(line: str, col: int) -> str:
    return line[max(col - 1, 0):max(col - 1, 0) + 20].strip() or "end of input"


class _Grounder:
    """Turn a unified-planning problem into templates, then into ground actions."""

    def __init__(self, up_problem, paths: tuple[str, str], names: Mapping[str, str] | None = None):
        self.p = up_problem
        self.paths = paths
        self.names = dict(names or {})
        env = up_problem.environment
        self.env = env
        self.within: str | None = None   # the action being read, for the places of errors
        self.static_values: dict[tuple[str, tuple[str, ...]], float] = {}
        self._literal_cache: dict[tuple, Literal] = {}
        for fl, val in up_problem.initial_values.items():
            if not fl.fluent().type.is_bool_type() and (val.is_int_constant() or val.is_real_constant()):
                key = (self.user(fl.fluent().name), tuple(str(a).lower() for a in fl.args))
                self.static_values[key] = float(val.constant_value())

    def user(self, name: str) -> str:
        """The user's name of a predicate or function (the reader may have renamed it)."""
        low = name.lower()
        return self.names.get(low, low)

    def refuse(self, feature: str, heads: tuple[str, ...] | None = None, predicate=None):
        return _unsupported(feature, self.paths if self.within is not None else self.paths[::-1],
                            within=self.within, heads=heads, predicate=predicate)

    # expressions ---------------------------------------------------------------------------

    def literals(self, expr, out: list) -> None:
        """Flatten a condition into literal templates ``(pred, args, positive)``.

        Equality between objects or parameters becomes a template ``("=", (a, b),
        positive)``, decided when grounding (no fact).
        """
        if expr.is_and():
            for arg in expr.args:
                self.literals(arg, out)
        elif expr.is_true():
            return
        elif expr.is_not() and expr.arg(0).is_fluent_exp():
            out.append(self.atom(expr.arg(0)) + (False,))
        elif expr.is_fluent_exp() and expr.fluent().type.is_bool_type():
            out.append(self.atom(expr) + (True,))
        elif expr.is_not() and expr.arg(0).is_equals() and self._object_equality(expr.arg(0)):
            out.append(("=", self.terms(expr.arg(0).args), False))
        elif expr.is_equals() and self._object_equality(expr):
            out.append(("=", self.terms(expr.args), True))
        elif expr.is_not() and expr.arg(0).is_not():
            self.literals(expr.arg(0).arg(0), out)
        elif expr.is_or():
            raise self.refuse("disjunctive conditions (or)", heads=("or",))
        elif expr.is_implies():
            raise self.refuse("implications (imply)", heads=("imply",))
        elif expr.is_exists():
            raise self.refuse("quantified conditions (exists)", heads=("exists",))
        elif expr.is_forall():
            raise self.refuse("quantified formulas (forall)", heads=("forall",))
        elif expr.is_false():
            out.append(("<false>", (), True))
        elif expr.is_not():
            raise self.refuse("negation of a compound condition", heads=("not",),
                              predicate=lambda n: n.head == "not" and n.items[1:2]
                              and getattr(n.items[1], "head", "") in ("and", "or", "imply", "exists",
                                                                        "forall"))
        else:
            raise self.refuse("numeric conditions (comparisons of functions)", predicate=_numeric_comparison)

    @staticmethod
    def _object_equality(expr) -> bool:
        return all((a.is_parameter_exp() or a.is_object_exp()) and a.type.is_user_type() for a in expr.args)

    def terms(self, args) -> tuple:
        out = []
        for a in args:
            if a.is_parameter_exp():
                out.append(("p", a.parameter().name))
            elif a.is_object_exp():
                out.append(("o", a.object().name.lower()))
            else:
                raise self.refuse("nested terms (object-valued functions)")
        return tuple(out)

    def atom(self, expr) -> tuple[str, tuple]:
        return (self.user(expr.fluent().name), self.terms(expr.args))

    def effects(self, effs) -> list:
        out = []
        for e in effs:
            if e.is_conditional():
                raise self.refuse("conditional effects (when)", heads=("when",))
            if getattr(e, "is_forall", lambda: False)():
                raise self.refuse("quantified formulas (forall)", heads=("forall",))
            if e.is_increase():
                raise self.refuse("numeric change (increase)", heads=("increase",))
            if e.is_decrease():
                raise self.refuse("numeric change (decrease)", heads=("decrease",))
            if not e.fluent.fluent().type.is_bool_type():
                raise self.refuse("numeric change (assign)", heads=("assign",))
            if not e.value.is_bool_constant():
                raise self.refuse("effects whose value is not true or false")
            out.append(self.atom(e.fluent) + (e.value.bool_constant_value(),))
        return out

    _ARITHMETIC = {"is_plus": "+", "is_minus": "-", "is_times": "*", "is_div": "/"}

    def duration_template(self, expr):
        """A duration bound as a template: a constant, a static fluent, or arithmetic over them."""
        if expr.is_int_constant() or expr.is_real_constant():
            return ("c", float(expr.constant_value()))
        if expr.is_fluent_exp() and not expr.fluent().type.is_bool_type():
            return ("f",) + self.atom(expr)
        for test, op in self._ARITHMETIC.items():
            if getattr(expr, test)():
                return ("op", op, tuple(self.duration_template(a) for a in expr.args))
        raise self.refuse("duration expression (expected constants and static functions combined with"
                          " + - * /)", predicate=lambda n: n.head == "=" and any(
                              getattr(a, "low", "") == "?duration" for a in n.items[1:]))

    # grounding -----------------------------------------------------------------------------

    @staticmethod
    def _inst(tpl, binding) -> tuple[str, tuple[str, ...]]:
        pred, args = tpl[0], tpl[1]
        return pred, tuple(binding[v] if k == "p" else v for k, v in args)

    def _lits(self, tpls, binding) -> tuple[Literal, ...] | None:
        if not tpls:
            return ()
        cache = self._literal_cache
        out = []
        for t in tpls:
            if t[0] == "<false>":
                return None
            if t[0] == "=":
                (k1, v1), (k2, v2) = t[1]
                same = (binding[v1] if k1 == "p" else v1) == (binding[v2] if k2 == "p" else v2)
                if same != t[2]:
                    return None  # statically false: (= ?a ?b) on different objects, or its negation
                continue
            # ground literals are shared between actions: build each one once (large groundings)
            key = (t[0], tuple(binding[v] if k == "p" else v for k, v in t[1]), t[2])
            lit = cache.get(key)
            if lit is None:
                lit = cache[key] = Literal(canonical_fact(key[0], key[1]), key[2])
            out.append(lit)
        return tuple(dict.fromkeys(out)) if len(out) > 1 else tuple(out)

    @staticmethod
    def _normalise_effects(lits: tuple[Literal, ...]) -> tuple[Literal, ...]:
        adds = {lit.fact for lit in lits if lit.positive}
        return tuple(lit for lit in lits if lit.positive or lit.fact not in adds)

    def _duration(self, tpl, binding) -> float | None:
        """Return the ground duration bound, or None where a static fluent is undefined."""
        if tpl[0] == "c":
            return tpl[1]
        if tpl[0] == "f":
            return self.static_values.get(self._inst(tpl[1:], binding))
        vals = [self._duration(t, binding) for t in tpl[2]]
        if any(v is None for v in vals):
            return None
        op, acc = tpl[1], vals[0]
        if len(vals) == 1:
            return -acc if op == "-" else acc
        for v in vals[1:]:
            if op == "+":
                acc += v
            elif op == "-":
                acc -= v
            elif op == "*":
                acc *= v
            elif v == 0:
                return None  # a division by zero leaves the duration undefined: the instance is inapplicable
            else:
                acc /= v
        return acc

    def ground(self) -> dict[str, Action]:
        from unified_planning.model import DurativeAction, InstantaneousAction

        p = self.p
        numeric_changed = set()
        actions: dict[str, Action] = {}
        for act in p.actions:
            self.within = act.name
            params = [prm.name for prm in act.parameters]
            domains = [[o.name.lower() for o in p.objects(prm.type)] for prm in act.parameters]
            if isinstance(act, DurativeAction):
                conds = {"start": [], "overall": [], "end": []}
                for interval, exprs in act.conditions.items():
                    lo, hi = interval.lower, interval.upper
                    if lo.delay != 0 or hi.delay != 0:
                        raise _unsupported("conditions at delayed time points", self.paths)
                    if lo.is_from_start() and hi.is_from_start():
                        slot = "start"
                    elif lo.is_from_end() and hi.is_from_end():
                        slot = "end"
                    elif lo.is_from_start() and hi.is_from_end():
                        slot = "overall"
                    else:
                        raise _unsupported(f"condition interval {interval}", self.paths)
                    for e in exprs:
                        self.literals(e, conds[slot])
                effs = {"start": [], "end": []}
                for timing, elist in act.effects.items():
                    if timing.delay != 0:
                        raise _unsupported("effects at delayed time points", self.paths)
                    effs["start" if timing.is_from_start() else "end"].extend(self.effects(elist))
                dur = act.duration
                lo_t = self.duration_template(dur.lower)
                hi_t = self.duration_template(dur.upper)
                for e in itertools.chain(*(act.effects.values())):
                    if not e.fluent.fluent().type.is_bool_type():
                        numeric_changed.add(e.fluent.fluent().name)
            elif isinstance(act, InstantaneousAction):
                conds = {"start": [], "overall": [], "end": []}
                for e in act.preconditions:
                    self.literals(e, conds["start"])
                effs = {"start": self.effects(act.effects), "end": []}
                lo_t = hi_t = ("c", 0.0)
            else:
                raise _unsupported(f"action kind {type(act).__name__}", self.paths)

            for combo in itertools.product(*domains):
                binding = dict(zip(params, combo))
                name = canonical_fact(act.name, combo)
                sc = self._lits(conds["start"], binding)
                oc = self._lits(conds["overall"], binding)
                ec = self._lits(conds["end"], binding)
                if sc is None or oc is None or ec is None:
                    continue  # statically impossible
                durative = isinstance(act, DurativeAction)
                lo_d, hi_d = self._duration(lo_t, binding), self._duration(hi_t, binding)
                if lo_d is None or hi_d is None:
                    continue  # an undefined duration makes the instance inapplicable, as in PDDL 2.1
                actions[name] = Action(
                    name=name,
                    schema=act.name.lower(),
                    arguments=tuple(combo),
                    durative=durative,
                    duration=(lo_d, hi_d),
                    start_conditions=sc,
                    overall_conditions=oc,
                    end_conditions=ec,
                    start_effects=self._normalise_effects(self._lits(effs["start"], binding)),
                    end_effects=self._normalise_effects(self._lits(effs["end"], binding)),
                )
        self.within = None
        return actions


def load_problem(domain: str | Path, problem: str | Path) -> GroundProblem:
    """Read a PDDL 2.1 domain and problem and ground them.

    Parameters
    ----------
    domain, problem : str or Path
        Paths of the PDDL files.

    Returns
    -------
    GroundProblem

    Raises
    ------
    PDDLError
        A missing file or a syntax error (with file, line and column).
    UnsupportedFeatureError
        A feature outside docs/MODEL.md section 1, naming the feature and the file.
    """
    domain, problem = str(domain), str(problem)
    paths = (domain, problem)
    upp, rw = _read_up(domain, problem)
    names = rw.names
    _check_domain_name(domain, problem)
    if upp.timed_effects:
        raise _unsupported("timed initial literals", (problem, domain))
    if getattr(upp, "timed_goals", None):
        raise _unsupported("timed goals", paths)
    if getattr(upp, "trajectory_constraints", None):
        raise _unsupported("trajectory constraints (preferences / constraints)", paths)

    grounder = _Grounder(upp, paths, names)
    actions = grounder.ground()
    user = grounder.user

    predicates: dict[str, tuple[str, ...]] = {}
    facts: list[str] = []
    for fl in upp.fluents:
        if not fl.type.is_bool_type():
            continue
        types = [prm.type for prm in fl.signature]
        predicates[user(fl.name)] = tuple(_type_name(t, names) for t in types)
        doms = [[o.name.lower() for o in upp.objects(t)] for t in types]
        for combo in itertools.product(*doms):
            facts.append(canonical_fact(user(fl.name), combo))

    init = set()
    for fl, val in upp.initial_values.items():
        if fl.fluent().type.is_bool_type() and val.is_true():
            init.add(canonical_fact(user(fl.fluent().name), (str(a) for a in fl.args)))

    goal_t: list = []
    for g in upp.goals:
        grounder.literals(g, goal_t)
    # equality between objects in the goal is decided now: (= a a) holds, (= a b) is false
    false_goal = any(t[0] == "<false>" or (t[0] == "=" and (t[1][0] == t[1][1]) != t[2]) for t in goal_t)
    goal = tuple(dict.fromkeys(Literal(canonical_fact(pred, (v for _, v in args)), pos)
                               for pred, args, pos in goal_t if pred not in ("<false>", "=")))
    if false_goal:
        raise PDDLError("the goal is statically false", problem, *_goal_place(problem))

    schemas = {a.name.lower(): tuple(_type_name(prm.type, names) for prm in a.parameters)
               for a in upp.actions}
    objects = {o.name.lower(): _type_name(o.type, names) for o in upp.all_objects}
    ground = GroundProblem(
        name=upp.name,
        domain_name=domain_name(domain),
        facts=tuple(sorted(facts)),
        actions=MappingProxyType(dict(sorted(actions.items()))),
        init=frozenset(init),
        goal=goal,
        predicates=MappingProxyType(predicates),
        schemas=MappingProxyType(schemas),
        objects=MappingProxyType(objects),
        domain_path=domain,
        problem_path=problem,
        up_problem=upp,
        up_names=MappingProxyType({u: i for i, u in names.items()}),
    )
    # a goal no plan can reach from :init is the problem file's error, refused before any planner
    # searches for it (tamer grew to 20 GB on g and (not g), issue 13; docs/MODEL.md section 9.2)
    why = ground.unreachable_goal()
    if why is not None:
        raise PDDLError(f"{why}: no plan can reach it", problem, *_goal_place(problem))
    return ground


def _goal_place(problem: str) -> tuple[int | None, int | None]:
    """``(line, col)`` of the problem's ``(:goal``, or ``(None, None)``."""
    from .pddl_text import find_construct

    try:
        text = Path(problem).read_text(errors="replace")
    except OSError:
        return None, None
    return find_construct(text, problem, (":goal",)) or (None, None)


def _type_name(t, names: Mapping[str, str] | None = None) -> str:
    """The user's name of a type (``str`` of a unified-planning user type also prints its father)."""
    low = t.name.lower() if t.is_user_type() else str(t).lower()
    return (names or {}).get(low, low)


def _check_domain_name(domain: str, problem: str) -> None:
    """Refuse a problem written for another domain (unified-planning does not check the name)."""
    text = Path(problem).read_text(errors="replace")
    for n, line in enumerate(text.splitlines(), 1):
        m = re.search(r"\(\s*:domain\s+([^\s()]+)", line.split(";", 1)[0], re.IGNORECASE)
        if m:
            want = domain_name(domain)
            if m.group(1).lower() != want:
                raise PDDLError(f"the problem is for domain {m.group(1).lower()!r}, but {domain} defines"
                                f" domain {want!r}", problem, n, m.start(1) + 1)
            return


def domain_name(path: str | Path) -> str:
    """Return the name a PDDL domain file declares, ``(define (domain NAME) ...)``, in lower case.

    Read with a regular expression, without parsing the file (for titles and
    labels); the file's stem when no name is found.

    >>> from olisipo_pgm.data import bundled
    >>> domain_name(bundled("af3").domain)
    'factory_robot'
    """
    m = re.search(r"\(\s*domain\s+([^\s()]+)", Path(path).read_text(errors="replace"), re.IGNORECASE)
    return m.group(1).lower() if m else Path(path).stem
