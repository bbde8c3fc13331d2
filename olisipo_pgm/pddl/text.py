"""PDDL source text before unified-planning reads it: positions, features, and two rewrites.

unified-planning's reader refuses some standard PDDL that the deterministic
semantics of docs/MODEL.md section 1 allows, and reports other constructs without a
place.  This module reads the text as s-expressions with their line and column
and

* locates constructs (:func:`find_construct`), so that every refusal names its
  ``file:line:col``;
* refuses, before unified-planning parses anything, what it cannot say clearly
  itself: numeric change (``increase`` ... and ``?duration`` inside an effect,
  "Undefined name found: duration" in unified-planning), PDDL 3 constraints and
  preferences, and an object declared with two types;
* rewrites what it can express differently (:func:`rewrite`): ``(either t1 t2)``
  types become one declared type above ``t1`` and ``t2`` (or, for a predicate's
  parameter over types with different parents, their nearest common ancestor,
  with grounding keeping the members' atoms only); a predicate,
  function or type whose name is also an action's, an object's or a
  constant's is renamed (unified-planning keeps one namespace for all of them,
  PDDL does not); an object the problem declares again with its domain
  constant's type is declared once.

A rewrite keeps every line where it was (errors unified-planning reports on
the rewritten text point at the user's line), and :class:`Rewrite` carries the
renamings back, so that every output uses the user's names.  Files that need no
rewrite are handed to unified-planning as they are.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from ..errors import PDDLError, UnsupportedFeatureError

__all__ = ["Atom", "SList", "parse_sexp", "Rewrite", "rewrite", "find_construct", "check_text_features"]


@dataclass(frozen=True, slots=True)
class Atom:
    """A token with its 1-based line and column and its offsets in the text."""

    text: str
    line: int
    col: int
    start: int
    end: int

    @property
    def low(self) -> str:
        return self.text.lower()


@dataclass(frozen=True, slots=True)
class SList:
    """A parenthesised list with the place of its ``(`` and the offsets of both parentheses."""

    items: tuple
    line: int
    col: int
    start: int
    end: int

    @property
    def head(self) -> str:
        """The first item's text in lower case ('' when it is not an atom)."""
        return self.items[0].low if self.items and isinstance(self.items[0], Atom) else ""


_TOKEN = re.compile(r";[^\n]*|\(|\)|[^\s();]+|\s+")


def parse_sexp(text: str, path: str) -> list:
    """Return the top-level s-expressions of ``text`` (comments dropped).

    Raises
    ------
    PDDLError
        Unbalanced parentheses, with the place of the first one left open or in excess.
    """
    stack: list[list] = [[]]
    opens: list[tuple[int, int, int]] = []
    line, line_start = 1, 0
    for m in _TOKEN.finditer(text):
        tok = m.group()
        col = m.start() - line_start + 1
        if tok.startswith(";") or tok.isspace():
            nl = tok.count("\n")
            if nl:
                line += nl
                line_start = m.start() + tok.rfind("\n") + 1
            continue
        if tok == "(":
            stack.append([])
            opens.append((line, col, m.start()))
        elif tok == ")":
            if not opens:
                raise PDDLError("PDDL syntax error: expected no more ')', found one in excess", path, line, col)
            items = stack.pop()
            ln, cl, st = opens.pop()
            stack[-1].append(SList(tuple(items), ln, cl, st, m.end()))
        else:
            stack[-1].append(Atom(tok, line, col, m.start(), m.end()))
    if opens:
        ln, cl, _ = opens[-1]
        raise PDDLError("PDDL syntax error: expected ')' to close this '(', found the end of the file",
                        path, ln, cl)
    return stack[0]


def _walk(node):
    yield node
    if isinstance(node, SList):
        for it in node.items:
            yield from _walk(it)


def _sections(tree: list) -> list[SList]:
    """The sections ``(:name ...)`` of the ``(define ...)`` form(s)."""
    out = []
    for top in tree:
        if isinstance(top, SList) and top.head == "define":
            out.extend(it for it in top.items if isinstance(it, SList))
    return out


def _typed_list(items) -> list[tuple[Atom, object]]:
    """``a b - t c - (either u v) d`` -> [(a, t), (b, t), (c, SList), (d, None)]."""
    out, pending = [], []
    i = 0
    items = list(items)
    while i < len(items):
        it = items[i]
        if isinstance(it, Atom) and it.text == "-" and i + 1 < len(items):
            typ = items[i + 1]
            out.extend((a, typ) for a in pending)
            pending = []
            i += 2
            continue
        if isinstance(it, Atom):
            pending.append(it)
        i += 1
    out.extend((a, None) for a in pending)
    return out


# ------------------------------------------------------------------------------------------------
# Locating constructs
# ------------------------------------------------------------------------------------------------


def find_construct(text: str, path: str, heads: tuple[str, ...] | None = None, *,
                   within: str | None = None, predicate=None) -> tuple[int, int] | None:
    """Return ``(line, col)`` of the first list whose head is in ``heads`` (or that ``predicate`` accepts).

    ``within`` restricts the search to the action (or durative action) of that name.
    """
    try:
        tree = parse_sexp(text, path)
    except PDDLError:
        return None
    roots: list = tree
    if within is not None:
        roots = [s for s in _sections(tree) if s.head in (":action", ":durative-action")
                 and len(s.items) > 1 and isinstance(s.items[1], Atom) and s.items[1].low == within.lower()]
    for root in roots:
        for node in _walk(root):
            if isinstance(node, SList) and ((heads is not None and node.head in heads)
                                            or (predicate is not None and predicate(node))):
                return node.line, node.col
    return None


_NUMERIC_CHANGE = ("increase", "decrease", "assign", "scale-up", "scale-down")


def check_text_features(domain_text: str, domain: str, problem_text: str, problem: str) -> None:
    """Refuse, with their place, the constructs unified-planning would misreport.

    Numeric change (``increase``, ``decrease``, ``assign``, ``scale-up``,
    ``scale-down``, and so ``?duration`` inside an effect), PDDL 3 trajectory
    constraints and preferences.

    Raises
    ------
    UnsupportedFeatureError
    """
    for text, path in ((domain_text, domain), (problem_text, problem)):
        try:
            tree = parse_sexp(text, path)
        except PDDLError:
            return  # unified-planning reports the syntax error with its own words
        for sec in _sections(tree):
            if sec.head in (":action", ":durative-action"):
                for part, body in zip(sec.items, sec.items[1:]):
                    if isinstance(part, Atom) and part.low == ":effect":
                        _refuse_numeric_change(body, path)
            if sec.head == ":constraints":
                raise UnsupportedFeatureError(_feature("trajectory constraints (:constraints, PDDL 3)"),
                                              path, sec.line, sec.col)
            for node in _walk(sec):
                if isinstance(node, SList) and node.head == "preference":
                    raise UnsupportedFeatureError(_feature("preferences (PDDL 3)"), path, node.line, node.col)


def _refuse_numeric_change(body, path: str) -> None:
    for node in _walk(body):
        if isinstance(node, SList) and node.head in _NUMERIC_CHANGE:
            uses_duration = any(isinstance(n, Atom) and n.low == "?duration" for n in _walk(node))
            what = f"numeric change ({node.head})" + (" with ?duration in an effect" if uses_duration else "")
            raise UnsupportedFeatureError(_feature(what), path, node.line, node.col)


def _feature(what: str) -> str:
    return (f"unsupported PDDL feature: {what} (olisipo_pgm supports PDDL 2.1 level 3 without numeric"
            " change: typing, negative conditions, conjunctions of literals, durative and instantaneous"
            " actions, constant or static durations)")


# ------------------------------------------------------------------------------------------------
# Rewriting
# ------------------------------------------------------------------------------------------------


@dataclass(frozen=True, slots=True)
class Rewrite:
    """The texts handed to unified-planning, and the user's names behind the internal ones.

    Attributes
    ----------
    domain_text, problem_text : str
    names : dict
        Internal (lower-case) name -> the user's name, for renamed predicates,
        functions and types (a synthetic ``either`` type maps to ``(either t1 t2)``).
    changed : bool
        Whether anything was rewritten.
    unions : dict
        ``(predicate, position) -> (member types)`` for a predicate parameter declared
        ``(either t1 t2)`` over types with different parents: the text declares it with the
        members' nearest common ancestor, and grounding keeps the atoms over the members'
        objects only (:func:`olisipo_pgm.pddl.grounding.ground`).
    """

    domain_text: str
    problem_text: str
    names: dict = field(default_factory=dict)
    changed: bool = False
    unions: dict = field(default_factory=dict)

    def user_name(self, name: str) -> str:
        """The user's name for an internal one (itself when it was not renamed)."""
        return self.names.get(name.lower(), name.lower())


class _Edits:
    """Replacements on one text that keep every line where it was."""

    def __init__(self, text: str):
        self.text = text
        self.edits: list[tuple[int, int, str]] = []

    def replace(self, start: int, end: int, new: str) -> None:
        old = self.text[start:end]
        missing = old.count("\n") - new.count("\n")
        self.edits.append((start, end, new + "\n" * max(missing, 0)))

    def apply(self) -> str:
        out, last = [], 0
        for start, end, new in sorted(self.edits):
            if start < last:
                continue  # nested in an earlier edit (which rewrote the whole list)
            out.append(self.text[last:start])
            out.append(new)
            last = end
        out.append(self.text[last:])
        return "".join(out)


def rewrite(domain_text: str, domain: str, problem_text: str, problem: str) -> Rewrite:
    """Rewrite ``either`` types, name clashes and re-declared constants (see the module's text).

    Raises
    ------
    UnsupportedFeatureError
        ``either`` types that a single type hierarchy cannot express (a type in
        two different unions, or members with different parents typing an action
        parameter, an object or a constant; a predicate's parameter is read, see
        :class:`Rewrite`); an object declared with two different types.
    """
    try:
        dtree, ptree = parse_sexp(domain_text, domain), parse_sexp(problem_text, problem)
    except PDDLError:
        return Rewrite(domain_text, problem_text)  # unified-planning reports the syntax error
    dsecs, psecs = _sections(dtree), _sections(ptree)
    ded, ped = _Edits(domain_text), _Edits(problem_text)
    names: dict[str, str] = {}
    unions: dict[tuple[str, int], tuple[str, ...]] = {}
    changed = _rewrite_either(dsecs, psecs, ded, ped, domain, problem, names, unions)
    changed |= _rewrite_objects(dsecs, psecs, ped, problem)
    changed |= _rewrite_clashes(dsecs, psecs, ded, ped, names)
    if not changed:
        return Rewrite(domain_text, problem_text)
    return Rewrite(ded.apply(), ped.apply(), names, True, unions)


def _declared_types(dsecs) -> tuple[SList | None, dict[str, str], list[str]]:
    types_sec = next((s for s in dsecs if s.head == ":types"), None)
    parents: dict[str, str] = {}
    order: list[str] = []
    if types_sec is not None:
        for atom, typ in _typed_list(types_sec.items[1:]):
            if isinstance(typ, SList):
                raise UnsupportedFeatureError(_feature("a type declared as a subtype of (either ...)"),
                                              None, typ.line, typ.col)
            parents[atom.low] = typ.low if typ is not None else "object"
            order.append(atom.low)
    return types_sec, parents, order


def _predicate_places(dsecs) -> dict[int, list[tuple[str, int]]]:
    """``id(either node) -> [(predicate, position), ...]`` for the ``either`` types of predicate parameters.

    One node types every parameter of its group: ``(in ?x ?y - (either a b))`` gives two places.
    """
    out: dict[int, list[tuple[str, int]]] = {}
    for sec in dsecs:
        if sec.head != ":predicates":
            continue
        for decl in sec.items[1:]:
            if isinstance(decl, SList) and decl.head:
                for k, (_, typ) in enumerate(_typed_list(decl.items[1:])):
                    if isinstance(typ, SList) and typ.head == "either":
                        out.setdefault(id(typ), []).append((decl.head, k))
    return out


def _ancestors(t: str, parents: dict[str, str]) -> list[str]:
    """``t``, its parent, ... up to ``object`` (a cycle stops the walk)."""
    out = [t]
    while out[-1] != "object" and out[-1] in parents and parents[out[-1]] not in out:
        out.append(parents[out[-1]])
    if out[-1] != "object":
        out.append("object")
    return out


def _rewrite_either(dsecs, psecs, ded: _Edits, ped: _Edits, domain: str, problem: str,
                    names: dict[str, str], widened: dict[tuple[str, int], tuple[str, ...]]) -> bool:
    unions: list[tuple[SList, frozenset[str], _Edits, str]] = []
    for secs, ed, path in ((dsecs, ded, domain), (psecs, ped, problem)):
        for sec in secs:
            for node in _walk(sec):
                if isinstance(node, SList) and node.head == "either":
                    members = frozenset(a.low for a in node.items[1:] if isinstance(a, Atom))
                    unions.append((node, members, ed, path))
    if not unions:
        return False
    types_sec, parents, order = _declared_types(dsecs)
    places = _predicate_places(dsecs)
    # a union over types with different parents that only types predicate parameters: the parameter is
    # declared with the members' nearest common ancestor, and grounding keeps the members' atoms
    # (Storage, IPC 2006: (in ?x - (either storearea crate) ?p - place), storearea - area - surface)
    apart = {m for _, m, _, _ in unions
             if len(m) > 1 and "object" not in m and len({parents.get(t, "object") for t in m}) > 1}
    for members in apart:
        outside = [(node, path) for node, m, _, path in unions if m == members and id(node) not in places]
        if outside:   # refused where it types what one hierarchy cannot express
            node, path = outside[0]
            dads = sorted({parents.get(t, "object") for t in members})
            raise UnsupportedFeatureError(_feature(
                f"(either {' '.join(sorted(members))}) over types with different parents ({', '.join(dads)})"
                " as the type of an action parameter, an object or a constant (one type hierarchy cannot"
                " express it; as a predicate's parameter type it is read)"), path, node.line, node.col)
        chains = [_ancestors(t, parents) for t in sorted(members)]
        common = next(t for t in chains[0] if all(t in c for c in chains[1:]))
        for node, m, ed, _ in unions:
            if m == members:
                ed.replace(node.start, node.end, common)
                for place in places[id(node)]:
                    widened[place] = tuple(sorted(members))
    unions = [u for u in unions if u[1] not in apart]
    taken = set(parents) | {"object"}
    synthetic: dict[frozenset[str], str] = {}
    owner: dict[str, frozenset[str]] = {}
    for node, members, ed, path in unions:
        if len(members) == 1:
            ed.replace(node.start, node.end, next(iter(members)))
            continue
        if members not in synthetic:
            for m in members:
                if m == "object":
                    raise UnsupportedFeatureError(_feature("(either ...) with the type object"),
                                                  path, node.line, node.col)
                if m in owner and owner[m] != members:
                    raise UnsupportedFeatureError(_feature(
                        f"either types that overlap (type {m} is in two different unions: one type"
                        " hierarchy cannot express them)"), path, node.line, node.col)
                parents.setdefault(m, "object")
                if m not in order:
                    order.append(m)
            name = "either_" + "_".join(sorted(members))
            while name in taken:
                name += "_"
            taken.add(name)
            synthetic[members] = name
            names[name] = "(either " + " ".join(sorted(members)) + ")"
            for m in members:
                owner[m] = members
        ed.replace(node.start, node.end, synthetic[members])
    twice = len(order) != len(set(order))
    if not synthetic and not (widened and twice):
        return True
    # a type declared twice (Storage declares area - object, then area - surface) is read as its last
    # declaration, as _declared_types reads it; unified-planning refuses the repetition itself
    order = list(dict.fromkeys(order))
    for members, name in synthetic.items():
        parent = parents[next(iter(members))]
        for m in members:
            parents[m] = name
        parents[name] = parent
        order.insert(min(order.index(m) for m in members), name)
    groups: dict[str, list[str]] = {}
    for t in order:
        groups.setdefault(parents[t], []).append(t)
    body = " ".join(f"{' '.join(ts)} - {dad}" for dad, ts in groups.items())
    if types_sec is None:
        # no (:types ...): put one after the requirements (or first of all)
        anchor = next((s for s in dsecs if s.head == ":requirements"), None)
        at = anchor.end if anchor is not None else dsecs[0].start
        ded.replace(at, at, f" (:types {body})" if anchor is not None else f"(:types {body}) ")
    else:
        ded.replace(types_sec.start, types_sec.end, f"(:types {body})")
    return True


def _rewrite_objects(dsecs, psecs, ped: _Edits, problem: str) -> bool:
    """Declare once an object the problem declares again (a domain constant of the same type)."""
    consts: dict[str, str] = {}
    for sec in dsecs:
        if sec.head == ":constants":
            for atom, typ in _typed_list(sec.items[1:]):
                consts[atom.low] = typ.low if isinstance(typ, Atom) else "object"
    changed = False
    for sec in psecs:
        if sec.head != ":objects":
            continue
        seen = dict(consts)
        keep: list[tuple[Atom, object]] = []
        dropped = False
        for atom, typ in _typed_list(sec.items[1:]):
            t = typ.low if isinstance(typ, Atom) else ("object" if typ is None else None)
            if atom.low in seen:
                if t is None or seen[atom.low] != t:
                    raise UnsupportedFeatureError(_feature(
                        f"object {atom.low} declared with two types ({seen[atom.low]} and"
                        f" {t or 'an either type'}): olisipo_pgm needs one type per object"),
                        problem, atom.line, atom.col)
                dropped = True
                continue
            seen[atom.low] = t
            keep.append((atom, typ))
        if dropped:
            parts = []
            for atom, typ in keep:
                if isinstance(typ, SList):
                    parts.append(f"{atom.text} - {ped.text[typ.start:typ.end]}")
                else:
                    parts.append(atom.text + ("" if typ is None else f" - {typ.text}"))
            ped.replace(sec.start, sec.end, "(:objects " + " ".join(parts) + ")")
            changed = True
    return changed


def _rewrite_clashes(dsecs, psecs, ded: _Edits, ped: _Edits, names: dict[str, str]) -> bool:
    """Rename predicates, functions and types whose names an action, object or constant also has."""
    actions = {s.items[1].low for s in dsecs if s.head in (":action", ":durative-action")
               and len(s.items) > 1 and isinstance(s.items[1], Atom)}
    objects: set[str] = set()
    for sec in dsecs + psecs:
        if sec.head in (":constants", ":objects"):
            objects.update(a.low for a, _ in _typed_list(sec.items[1:]))
    heads: set[str] = set()
    for sec in dsecs:
        if sec.head in (":predicates", ":functions"):
            heads.update(it.head for it in sec.items[1:] if isinstance(it, SList) and it.head)
    _, parents, order = _declared_types(dsecs)
    types = set(order) | set(parents.values())
    types.discard("object")
    taken = actions | objects | heads | types
    rename: dict[str, str] = {}

    def fresh(name: str, tag: str) -> str:
        new = f"{name}_{tag}"
        while new in taken:
            new += "_"
        taken.add(new)
        return new

    for h in sorted(heads):
        if h in actions or h in objects:
            rename[h] = fresh(h, "fact" if h not in types else "fn")
            names[rename[h]] = h
    type_rename = {}
    for t in sorted(types):
        if t in actions or t in objects or t in heads:
            type_rename[t] = fresh(t, "type")
            names[type_rename[t]] = t
    if not rename and not type_rename:
        return False
    for secs, ed in ((dsecs, ded), (psecs, ped)):
        for sec in secs:
            _rename_in(sec, ed, rename, type_rename, in_types=sec.head == ":types")
    return True


def _rename_in(node: SList, ed: _Edits, heads: dict[str, str], types: dict[str, str],
               in_types: bool) -> None:
    items = node.items
    for i, it in enumerate(items):
        if isinstance(it, SList):
            _rename_in(it, ed, heads, types, in_types)
            continue
        low = it.low
        if i == 0 and low in heads and node.head not in (":action", ":durative-action"):
            ed.replace(it.start, it.end, heads[low])
        elif low in types and (in_types or node.head == "either"
                               or (i > 0 and isinstance(items[i - 1], Atom) and items[i - 1].text == "-")):
            ed.replace(it.start, it.end, types[low])
