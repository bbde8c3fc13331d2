"""Reading PDDL with unified-planning, and the places of its errors.

The texts go through :mod:`olisipo_pgm.pddl.text` first (constructs refused
with their place, rewrites unified-planning needs); a syntax or semantic error
of unified-planning's is located in the user's file (``path:line:col``).
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterable
from pathlib import Path

from ..errors import InputError, PDDLError, UnsupportedFeatureError
from ..files import check_regular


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
    from .text import _feature, find_construct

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
    from .text import Atom, SList

    if node.head not in _COMPARISONS:
        return False
    args = node.items[1:]
    if any(isinstance(a, Atom) and a.low == "?duration" for a in args):
        return False  # a duration constraint, not a condition
    return any(isinstance(a, SList) or (isinstance(a, Atom) and re.match(r"^[-+]?[0-9.]", a.text))
               for a in args)


def _read_up(domain: str, problem: str):
    """Parse the files with unified-planning; return ``(problem, rewrite)``.

    The texts first go through :mod:`olisipo_pgm.pddl.text`: constructs that
    unified-planning would misreport are refused with their place, and
    ``either`` types, name clashes and re-declared constants are rewritten
    (files that need none are parsed as they are).
    """
    from unified_planning.io import PDDLReader

    from .text import check_text_features, rewrite

    # a missing file, a folder, a special file or a non-UTF-8 byte is reported in its own file, with its place
    dtext = read_text_file(domain, "the PDDL file", "a PDDL file", PDDLError)
    ptext = read_text_file(problem, "the PDDL file", "a PDDL file", PDDLError)
    for text, path in ((dtext, domain), (ptext, problem)):
        _check_ascii(text, path)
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


def _check_ascii(text: str, path: str) -> None:
    r"""Refuse a character outside ASCII in PDDL text (comments aside), naming it and its place.

    unified-planning's PDDL reader takes ASCII names only, and reports one that is not as a
    syntax error elsewhere ("Expected ':init', found ':objects'").

    >>> _check_ascii("(:objects m\u202e2 - machine) ; café", "p.pddl")   # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    olisipo_pgm.errors.PDDLError: p.pddl:1:12: expected ASCII ... found U+202E RIGHT-TO-LEFT OVERRIDE, a bidi...
    """
    import unicodedata

    for no, line in enumerate(text.splitlines(), 1):
        code = line.split(";", 1)[0]
        if code.isascii():
            continue
        col, ch = next((i, c) for i, c in enumerate(code, 1) if not c.isascii())
        name = unicodedata.name(ch, "unnamed")
        bidi = ", a bidirectional control character" if unicodedata.bidirectional(ch) in (
            "LRE", "RLE", "LRO", "RLO", "PDF", "LRI", "RLI", "FSI", "PDI") or ch in "\u200e\u200f\u061c" else ""
        raise PDDLError(f"expected ASCII (unified-planning's PDDL reader takes ASCII names only), found"
                        f" U+{ord(ch):04X} {name}{bidi}", path, no, col)


def refuse_special(path: str, expected: str, error: type[InputError] = InputError) -> None:
    """Refuse a device, a FIFO, a symlink loop or a huge file as ``error`` before a byte of it is read.

    A missing file or a folder passes: the reader reports those with its own words.
    """
    if os.path.lexists(path) and not os.path.isdir(path):
        try:
            check_regular(path, expected)
        except InputError as exc:
            raise error(exc.message, path) from None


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
    >>> read_text_file(fh.name, "the domain", "a PDDL file")   # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    olisipo_pgm.errors.InputError: ...:2:6: cannot read the domain: expected UTF-8 text, found byte 0xe9 ...
    >>> os.unlink(fh.name)
    """
    refuse_special(path, expected, error)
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




def _goal_place(problem: str) -> tuple[int | None, int | None]:
    """``(line, col)`` of the problem's ``(:goal``, or ``(None, None)``."""
    from .text import find_construct

    try:
        text = Path(problem).read_text(errors="replace")
    except OSError:
        return None, None
    return find_construct(text, problem, (":goal",)) or (None, None)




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
