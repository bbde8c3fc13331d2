"""The vocabulary: the value types every stage reads (docs/MODEL.md section 1).

Facts, literals, happenings, ground actions and the ground, immutable
problem, all printed in the canonical strings ``(pred a1 a2)``, ``start (name
a1 a2)``, ``end (name a1 a2)`` and ``(name a1 a2)``; the deterministic
semantics of happenings (every effect takes place, nothing changes on its
own), which the offline phase, the search and the plan validator share; and
:func:`open_sets`, the actions open at each layer of an order.
"""

from __future__ import annotations

import enum
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Any

from ..errors import InputError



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
    reachable_facts : frozenset of str or None
        The facts relaxed reachability reaches from ``:init`` (grounding keeps
        the actions whose positive conditions they hold); None when every
        instance was ground.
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
    reachable_facts: frozenset[str] | None = field(default=None, compare=False, repr=False)
    fact_index: Mapping[str, int] = field(init=False, compare=False, repr=False)
    added_facts: frozenset[str] = field(init=False, compare=False, repr=False)
    deleted_facts: frozenset[str] = field(init=False, compare=False, repr=False)

    def __reduce__(self):
        # the read-only mappings travel as dicts (a MappingProxyType cannot be pickled)
        return (_restore_problem, (self.name, self.domain_name, self.facts, self.actions, self.init, self.goal,
                                   dict(self.predicates), dict(self.schemas), dict(self.objects), self.domain_path,
                                   self.problem_path, _UP_SLOT.__get__(self, GroundProblem), dict(self.up_names),
                                   self.reachable_facts))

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
        """Return the canonical fact for ``text`` (an :class:`~olisipo_pgm.errors.InputError` if there is none)."""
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
        >>> from olisipo_pgm.pddl import load_problem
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
        added, deleted = self.added_facts, self.deleted_facts
        if self.reachable_facts is not None and not s <= self.reachable_facts:
            # a fact outside the reached ones may enable actions grounding left out: judge on those too
            effects = [lit for a in self.actions.widen(s - self.reachable_facts)
                       for lit in a.start_effects + a.end_effects]
            added = frozenset(lit.fact for lit in effects if lit.positive)
            deleted = frozenset(lit.fact for lit in effects if not lit.positive)
        changed = self.actions.changed() if self.reachable_facts is not None else frozenset()
        for lit in self.goal:
            which = "no action"
            if lit.fact[1:-1].split(" ", 1)[0] in changed:
                which = "no action reachable from :init" if state is None else "no action reachable from it"
            if lit.positive and lit.fact not in s and lit.fact not in added:
                return f"the goal requires {lit.fact}, which {which} adds and {where} lacks"
            if not lit.positive and lit.fact in s and lit.fact not in deleted:
                return f"the goal requires {lit}, which {which} deletes and {where} has"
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


def open_sets(order: Iterable[Happening], executing: Iterable[str] = ()) -> tuple[frozenset[str], ...]:
    """Return the actions open at each layer of ``order``: ``O_0 .. O_N`` (length N + 1).

    ``O_0`` is ``executing``; ``O_i`` is what is open after ``h1 … hi`` (a
    start opens its action, an end closes it, an instantaneous action changes
    nothing).  The executor's layers, the rollouts' arrays, the DBN's over-all
    spans and the literal sets ``R_i`` are all read from it.

    Raises
    ------
    InputError
        On the start of an open action, or the end of one that is not open.

    Examples
    --------
    >>> order = [Happening.parse(t) for t in ("start (a)", "start (b)", "end (a)", "(c)")]
    >>> [sorted(o) for o in open_sets(order, ["(x)"])]
    [['(x)'], ['(a)', '(x)'], ['(a)', '(b)', '(x)'], ['(b)', '(x)'], ['(b)', '(x)']]
    >>> open_sets([Happening.parse("end (a)")])
    Traceback (most recent call last):
    ...
    olisipo_pgm.errors.InputError: end (a) at position 1: (a) is not open
    """
    cur = frozenset(executing)
    out = [cur]
    for i, h in enumerate(order, 1):
        if h.kind is HappeningKind.END:
            if h.action not in cur:
                raise InputError(f"{h} at position {i}: {h.action} is not open")
            cur = cur - {h.action}
        elif h.kind is HappeningKind.START:
            if h.action in cur:
                raise InputError(f"{h} at position {i}: {h.action} is already open")
            cur = cur | {h.action}
        out.append(cur)
    return tuple(out)



def _restore_problem(name, domain_name, facts, actions, init, goal, predicates, schemas, objects, domain_path,
                     problem_path, up_problem, up_names, reachable_facts) -> GroundProblem:
    return GroundProblem(name=name, domain_name=domain_name, facts=facts, actions=actions, init=init, goal=goal,
                         predicates=MappingProxyType(predicates), schemas=MappingProxyType(schemas),
                         objects=MappingProxyType(objects), domain_path=domain_path, problem_path=problem_path,
                         up_problem=up_problem, up_names=MappingProxyType(up_names), reachable_facts=reachable_facts)


class DeferredUPProblem:
    """A stand-in for ``GroundProblem.up_problem`` that makes unified-planning's problem when first read.

    A problem read from the ground-problem cache (:mod:`olisipo_pgm.pddl.cache`)
    holds one until a planner or a validator reads ``up_problem``: a command
    that needs no planner never imports unified-planning's engines nor parses
    the files. Subclasses say how (:class:`olisipo_pgm.pddl.loading.ParseLater`).
    """

    __slots__ = ()

    def load(self):
        raise NotImplementedError


_UP_SLOT = GroundProblem.__dict__["up_problem"]


class _UPProblemSlot:
    """``GroundProblem.up_problem``: the slot, with a :class:`DeferredUPProblem` parsed on first read."""

    def __get__(self, obj, owner=None):
        if obj is None:
            return self
        value = _UP_SLOT.__get__(obj, owner)
        if isinstance(value, DeferredUPProblem):
            value = value.load()
            _UP_SLOT.__set__(obj, value)
        return value

    def __set__(self, obj, value) -> None:
        _UP_SLOT.__set__(obj, value)


GroundProblem.up_problem = _UPProblemSlot()
