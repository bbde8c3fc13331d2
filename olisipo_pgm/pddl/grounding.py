"""Grounding: a unified-planning problem into the project's :class:`~olisipo_pgm.pddl.GroundProblem`.

The one entry point is :func:`ground`; everything else here is its helper.
unified-planning's own grounder (``up_grounder``) enumerates every
combination of objects and prunes on static fluents only, so grounding is
done here: relaxed reachability over the temporal actions, as planners do
(peg solitaire p01: 32 of 35,937 instances; pipesworld p01: 128 of 66,096).
"""

from __future__ import annotations

import itertools
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

from ..errors import PDDLError
from .reading import _goal_place, _numeric_comparison, _unsupported, domain_name
from .vocabulary import Action, GroundProblem, Literal, canonical_fact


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
        for fl, val in up_problem.explicit_initial_values.items():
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
            # (imply A B): A must be literals of static facts, decided when grounding (see _lits)
            antecedent: list = []
            consequent: list = []
            self.literals(expr.arg(0), antecedent)
            self.literals(expr.arg(1), consequent)
            if any(t[0] in ("=>", "<false>") for t in antecedent):
                raise self.refuse("implications (imply) whose condition is not a conjunction of literals",
                                  heads=("imply",))
            out.append(("=>", tuple(antecedent), tuple(consequent)))
        elif expr.is_exists():
            raise self.refuse("quantified conditions (exists)", heads=("exists",))
        elif expr.is_forall():
            # a conjunction over the objects of the variables' types, one copy of the body per binding
            em, variables = self.env.expression_manager, expr.variables()
            domains = [self.p.objects(v.type) for v in variables]
            for combo in itertools.product(*domains):
                sub = {em.VariableExp(v): em.ObjectExp(o) for v, o in zip(variables, combo)}
                self.literals(self.env.substituter.substitute(expr.arg(0), sub), out)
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
            if t[0] == "=>":
                # (imply A B) with A of static facts: B where A holds in :init, nothing where it does not
                if self._static_holds(t[1], binding):
                    then = self._lits(t[2], binding)
                    if then is None:
                        return None
                    out.extend(then)
                continue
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

    def _static_holds(self, tpls, binding) -> bool:
        """Whether the literals ``tpls`` of static predicates hold in ``:init`` under ``binding``."""
        for t in tpls:
            if t[0] == "=":
                (k1, v1), (k2, v2) = t[1]
                if ((binding[v1] if k1 == "p" else v1) == (binding[v2] if k2 == "p" else v2)) != t[2]:
                    return False
                continue
            if ((t[0], tuple(binding[v] if k == "p" else v for k, v in t[1])) in self.init_atoms) != t[2]:
                return False
        return True

    def check_implications(self, schemas: list[_Schema], init) -> None:
        """Refuse an implication whose condition can change: only a static one is decided when grounding."""
        self.init_atoms = frozenset(init)
        self.changing = changing = frozenset(t[0] for sc in schemas for t in (*sc.start_effects, *sc.end_effects))
        def implications(tpls):   # every implication, nested ones in consequents too
            for t in tpls:
                if t[0] == "=>":
                    yield t
                    yield from implications(t[2])

        for sc in schemas:
            for t in implications((*sc.start_conditions, *sc.overall_conditions, *sc.end_conditions)):
                if any(a[0] in changing for a in t[1]):
                    self.within = sc.name
                    bad = next(a[0] for a in t[1] if a[0] in changing)
                    raise self.refuse(f"implications (imply) on a fact actions change ({bad}): only"
                                      " static conditions can be ground", heads=("imply",))
        self.within = None

    def decide_implications(self, tpls) -> list:
        """The goal's templates with each implication decided on ``:init`` (its condition must be static)."""
        out: list = []
        for t in tpls:
            if t[0] != "=>":
                out.append(t)
                continue
            bad = next((a[0] for a in t[1] if a[0] in self.changing), None)
            if bad is not None:
                raise self.refuse(f"implications (imply) on a fact actions change ({bad}): only static"
                                  " conditions can be ground", heads=("imply",))
            if self._static_holds(t[1], {}):
                out += self.decide_implications(t[2])
        return out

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

    def templates(self) -> list[_Schema]:
        """Read every action of the problem into a :class:`_Schema` (conditions and effects as templates)."""
        from unified_planning.model import DurativeAction, InstantaneousAction

        p = self.p
        out = []
        for act in p.actions:
            self.within = act.name
            params = tuple(prm.name for prm in act.parameters)
            domains = tuple(tuple(o.name.lower() for o in p.objects(prm.type)) for prm in act.parameters)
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
            elif isinstance(act, InstantaneousAction):
                conds = {"start": [], "overall": [], "end": []}
                for e in act.preconditions:
                    self.literals(e, conds["start"])
                effs = {"start": self.effects(act.effects), "end": []}
                lo_t = hi_t = ("c", 0.0)
            else:
                raise _unsupported(f"action kind {type(act).__name__}", self.paths)
            out.append(_Schema(
                name=act.name, params=params, domains=domains, durative=isinstance(act, DurativeAction),
                start_conditions=tuple(conds["start"]), overall_conditions=tuple(conds["overall"]),
                end_conditions=tuple(conds["end"]), start_effects=tuple(effs["start"]),
                end_effects=tuple(effs["end"]), duration=(lo_t, hi_t)))
        self.within = None
        return out

    def instance(self, s: _Schema, combo: tuple[str, ...]) -> Action | None:
        """The ground action of schema ``s`` on the objects ``combo``; None where it is statically impossible."""
        binding = dict(zip(s.params, combo))
        sc = self._lits(s.start_conditions, binding)
        oc = self._lits(s.overall_conditions, binding)
        ec = self._lits(s.end_conditions, binding)
        if sc is None or oc is None or ec is None:
            return None  # statically impossible
        lo_d, hi_d = self._duration(s.duration[0], binding), self._duration(s.duration[1], binding)
        if lo_d is None or hi_d is None:
            return None  # an undefined duration makes the instance inapplicable, as in PDDL 2.1
        return Action(
            name=canonical_fact(s.name, combo),
            schema=s.name.lower(),
            arguments=tuple(combo),
            durative=s.durative,
            duration=(lo_d, hi_d),
            start_conditions=sc,
            overall_conditions=oc,
            end_conditions=ec,
            start_effects=self._normalise_effects(self._lits(s.start_effects, binding)),
            end_effects=self._normalise_effects(self._lits(s.end_effects, binding)),
        )

    def ground_all(self, schemas: list[_Schema]) -> dict[str, Action]:
        """Every instance over every combination of typed objects (the reference of :func:`reachable_combos`)."""
        actions: dict[str, Action] = {}
        for s in schemas:
            for combo in itertools.product(*s.domains):
                a = self.instance(s, combo)
                if a is not None:
                    actions[a.name] = a
        return actions

    def ground_reachable(self, schemas: list[_Schema], init) -> tuple[dict[str, Action], frozenset[str]]:
        """The instances relaxed reachability keeps, and the facts it reaches (see :func:`reachable_combos`)."""
        combos, reached = reachable_combos(schemas, init)
        actions: dict[str, Action] = {}
        for s, found in zip(schemas, combos):
            for combo in found:
                a = self.instance(s, combo)
                if a is not None:
                    actions[a.name] = a
        return actions, frozenset(canonical_fact(pred, args) for pred, args in reached)

    def detach(self, schemas: list[_Schema], init) -> _Grounder:
        """Keep what on-demand grounding needs (plain data), drop unified-planning's objects."""
        self.p = self.env = None
        self.schemas = {s.name.lower(): s for s in schemas}
        self.init_atoms = frozenset(init)
        return self

    def lookup(self, name: str) -> Action | None:
        """The ground action of a canonical name ``(schema a1 a2)``; None if it names no possible instance."""
        toks = name[1:-1].split(" ") if name.startswith("(") and name.endswith(")") else []
        s = self.schemas.get(toks[0]) if toks else None
        if s is None or len(toks) - 1 != len(s.params):
            return None
        combo = tuple(toks[1:])
        if any(obj not in dom for obj, dom in zip(combo, s.domains)):
            return None
        return self.instance(s, combo)

    def widen(self, facts) -> list[Action]:
        """Every instance reachable from ``:init`` plus ``facts`` (canonical strings)."""
        from .vocabulary import parse_fact

        extra = set(self.init_atoms)
        for f in facts:
            toks = parse_fact(f)[1:-1].split(" ")
            extra.add((toks[0], tuple(toks[1:])))
        schemas = list(self.schemas.values())
        combos, _ = reachable_combos(schemas, extra)
        out = []
        for s, found in zip(schemas, combos):
            for combo in sorted(found):
                a = self.instance(s, combo)
                if a is not None:
                    out.append(a)
        return out


class GroundActions(Mapping):
    """The ground actions of a problem: the reachable ones, and any other possible instance on demand.

    Iteration (and ``len``) covers the instances relaxed reachability keeps
    (:func:`reachable_combos`), in sorted order. A lookup by name
    (``actions[name]``, ``name in actions``, ``get``) also answers for any
    other instance of a schema over objects of its parameters' types that is
    not statically impossible, ground on first use: a plan file, a
    probability file or a state the world perturbed may name one.
    """

    __slots__ = ("_reached", "_extra", "_builder")

    def __init__(self, reached: Mapping[str, Action], builder: _Grounder | None = None):
        self._reached = dict(sorted(reached.items()))
        self._extra: dict[str, Action] = {}
        self._builder = builder

    def __getitem__(self, name: str) -> Action:
        a = self._reached.get(name)
        if a is not None:
            return a
        a = self._extra.get(name)
        if a is None and self._builder is not None and isinstance(name, str):
            a = self._builder.lookup(name)
            if a is not None:
                self._extra[name] = a
        if a is None:
            raise KeyError(name)
        return a

    def __contains__(self, name) -> bool:
        try:
            self[name]
        except KeyError:
            return False
        return True

    def __iter__(self):
        return iter(self._reached)

    def __len__(self) -> int:
        return len(self._reached)

    def __repr__(self) -> str:
        return f"GroundActions({len(self._reached)} reachable)"

    def changed(self) -> frozenset[str]:
        """The predicates some schema's effects change (static predicates are the others)."""
        if self._builder is None:
            return frozenset(lit.fact[1:-1].split(" ", 1)[0] for a in self._reached.values()
                             for lit in (*a.start_effects, *a.end_effects))
        return frozenset(t[0] for s in self._builder.schemas.values() for t in (*s.start_effects, *s.end_effects))

    def effect_predicates(self, schema: str) -> frozenset[str]:
        """The predicates the effects of ``schema`` change (over all its instances, ground or not)."""
        s = self._builder.schemas.get(schema) if self._builder is not None else None
        if s is None:
            return frozenset(lit.fact[1:-1].split(" ", 1)[0] for a in self._reached.values() if a.schema == schema
                             for lit in (*a.start_effects, *a.end_effects))
        return frozenset(t[0] for t in (*s.start_effects, *s.end_effects))

    def widen(self, facts) -> list[Action]:
        """The actions reachable from ``:init`` together with ``facts`` (those the world may make true).

        Parameters
        ----------
        facts : iterable of str
            Facts outside the reached ones (see ``GroundProblem.reachable_facts``).

        Returns
        -------
        list of Action
            Sorted by name; the reachable ones and the new ones.
        """
        if self._builder is None:
            return list(self._reached.values())
        found = {a.name: a for a in self._builder.widen(facts)}
        for name, a in found.items():
            if name not in self._reached:
                self._extra.setdefault(name, a)
        return [found.get(n) or self._reached[n] for n in sorted(set(found) | set(self._reached))]


@dataclass(frozen=True, slots=True)
class _Schema:
    """An action schema as templates: literals ``(pred, terms, positive)``, terms ``("p", param)`` / ``("o", obj)``."""

    name: str
    params: tuple[str, ...]
    domains: tuple[tuple[str, ...], ...]
    durative: bool
    start_conditions: tuple
    overall_conditions: tuple
    end_conditions: tuple
    start_effects: tuple
    end_effects: tuple
    duration: tuple


def _positive(tpls) -> list:
    """The positive atom templates of a condition (negative ones, equality and implications do not prune)."""
    return [t for t in tpls if t[0] not in ("=", "<false>", "=>") and t[2]]


def _bindings(tpls: list, needed: tuple[str, ...], domains: dict[str, frozenset[str]],
              by_pred: Mapping[str, set]):
    """Yield every binding of ``needed`` under which every atom template of ``tpls`` is in ``by_pred``.

    A join, written out as a backtracking search: the template with the most
    bound terms (then the fewest candidate facts) is matched next; a parameter
    no template binds ranges over its type's objects.
    """
    binding: dict[str, str] = {}

    def extend(todo: list):
        if not todo:
            free = [x for x in needed if x not in binding]
            for combo in itertools.product(*(sorted(domains[x]) for x in free)):
                yield {**binding, **dict(zip(free, combo))}
            return

        def rank(t):
            bound = sum(1 for k, v in t[1] if k == "o" or v in binding)
            free = len({v for k, v in t[1] if k == "p" and v not in binding})
            return (-bound, -free, len(by_pred.get(t[0], ())))

        t = min(todo, key=rank)
        rest = [u for u in todo if u is not t]
        for args in list(by_pred.get(t[0], ())):
            new = []
            ok = True
            for (k, v), obj in zip(t[1], args):
                if k == "o":
                    ok = v == obj
                elif v in binding:
                    ok = binding[v] == obj
                elif obj in domains[v]:
                    binding[v] = obj
                    new.append(v)
                else:
                    ok = False
                if not ok:
                    break
            if ok:
                yield from extend(rest)
            for v in new:
                del binding[v]

    yield from extend(list(tpls))


def _equalities_hold(tpls, binding: Mapping[str, str]) -> bool:
    """Whether the equality templates whose terms ``binding`` decides hold (undecided ones count as holding)."""
    for t in tpls:
        if t[0] == "=":
            vals = [v if k == "o" else binding.get(v) for k, v in t[1]]
            if None not in vals and (vals[0] == vals[1]) != t[2]:
                return False
    return True


def reachable_combos(schemas: list[_Schema], init) -> tuple[list[set[tuple[str, ...]]], set]:
    """Relaxed reachability over temporal actions: the instances that may occur in a plan from ``init``.

    A fact is reached when ``init`` holds it or the happening of a reached
    instance adds it. The start of an instance is reached when its positive
    at-start conditions are reached; the instance itself (its end, and so the
    whole action) when its positive at-start, over-all and at-end conditions
    are. Start effects are added on reaching the start, since they may be what
    the end waits for (through another action). Negative conditions are
    ignored (conservatively satisfiable); equality is decided where its terms
    are bound; a statically false condition removes the schema. Facts no
    action adds (static facts) are reached exactly when ``init`` holds them,
    so the static filter is a special case.

    Every happening of every valid plan from ``init`` -- or from any state
    whose true facts are all reached -- belongs to a reached instance: by
    induction on the plan's happenings, every fact true at any time is reached.

    Parameters
    ----------
    schemas : list of _Schema
    init : iterable of (predicate, args)
        The true facts of the initial state.

    Returns
    -------
    combos : list of set of tuple of str
        For each schema, the object tuples of its reached instances.
    reached : set of (predicate, args)
        The reached facts.
    """
    reached = set(init)
    by_pred: dict[str, set] = {}
    for pred, args in reached:
        by_pred.setdefault(pred, set()).add(args)
    started: list[set] = [set() for _ in schemas]
    combos: list[set] = [set() for _ in schemas]
    plans = []
    for s in schemas:
        every = s.start_conditions + s.overall_conditions + s.end_conditions
        dead = any(t[0] == "<false>" for t in every)
        doms = {x: frozenset(d) for x, d in zip(s.params, s.domains)}
        start_pos = _positive(s.start_conditions)
        # the start happening's instance: the parameters its conditions and effects use
        used = {v for t in start_pos + list(s.start_effects) for k, v in t[1] if k == "p"}
        start_params = tuple(x for x in s.params if x in used)
        # a start that adds nothing reaches nothing: its instances are enumerated with the whole action
        adds_at_start = any(t[2] for t in s.start_effects) and s.durative
        plans.append((dead or not adds_at_start, dead, doms, start_pos, start_params, _positive(every), every))

    def add(atoms, binding, pending):
        for pred, terms, positive in atoms:
            if positive:
                fact = (pred, tuple(v if k == "o" else binding[v] for k, v in terms))
                if fact not in reached:
                    pending.append(fact)

    changed = True
    while changed:
        changed = False
        for i, (s, (skip_start, dead, doms, start_pos, start_params, all_pos, every)) in enumerate(
                zip(schemas, plans)):
            if dead:
                continue
            pending: list = []
            for b in () if skip_start else _bindings(start_pos, start_params, doms, by_pred):
                key = tuple(b[x] for x in start_params)
                if key not in started[i] and _equalities_hold(s.start_conditions, b):
                    started[i].add(key)
                    add(s.start_effects, b, pending)
            for b in _bindings(all_pos, s.params, doms, by_pred):
                combo = tuple(b[x] for x in s.params)
                if combo not in combos[i] and _equalities_hold(every, b):
                    combos[i].add(combo)
                    add(s.start_effects + s.end_effects, b, pending)
            for fact in pending:
                if fact not in reached:
                    reached.add(fact)
                    by_pred.setdefault(fact[0], set()).add(fact[1])
                    changed = True
    return combos, reached




def _check_unions(unions, facts: set[str], init, goal, actions, domain: str) -> None:
    """Refuse an atom of a predicate read over ``(either ...)`` whose object is outside the union.

    The union's parameter is declared with the members' nearest common ancestor (so that
    unified-planning can read it), which also lets an action, ``:init`` or the goal name an atom
    the original typing forbids. Such an atom would be outside ``facts``: a type error of the files.
    """
    preds = {pred for pred, _ in unions}

    def check(fact: str, where: str) -> None:
        if fact not in facts and fact[1:].split(" ", 1)[0].rstrip(")") in preds:
            pred = fact[1:].split(" ", 1)[0]
            members = next(m for (p_, _), m in unions.items() if p_ == pred)
            raise PDDLError(f"{where} uses {fact}, whose object is outside the type (either"
                            f" {' '.join(members)}) of {pred}'s parameter", domain)

    for f in sorted(init):
        check(f, ":init")
    for lit in goal:
        check(lit.fact, "the goal")
    for a in actions.values():
        for lit in (*a.start_conditions, *a.overall_conditions, *a.end_conditions, *a.start_effects,
                    *a.end_effects):
            check(lit.fact, f"action {a.name}")


def _type_name(t, names: Mapping[str, str] | None = None) -> str:
    """The user's name of a type (``str`` of a unified-planning user type also prints its father)."""
    low = t.name.lower() if t.is_user_type() else str(t).lower()
    return (names or {}).get(low, low)


#: The most facts (typed atoms of every predicate) a problem may have: every fact is a chain in the
#: evaluator and a string in memory (about 2 GiB resident at this many). ``OLISIPO_MAX_FACTS``
#: overrides it.
MAX_FACTS = 2_000_000


def max_facts() -> int:
    """:data:`MAX_FACTS`, or the whole number in ``OLISIPO_MAX_FACTS`` when that is set."""
    text = os.environ.get("OLISIPO_MAX_FACTS", "").strip()
    if not text:
        return MAX_FACTS
    try:
        value = int(text)
    except ValueError:
        raise PDDLError(f"OLISIPO_MAX_FACTS: expected a whole number of facts, found {text!r}") from None
    if value < 1:
        raise PDDLError(f"OLISIPO_MAX_FACTS: expected a whole number of at least 1, found {text!r}")
    return value


def ground(up_problem, domain: str, problem: str, names: Mapping[str, str] | None = None,
           reachable: bool = True, unions: Mapping[tuple[str, int], tuple[str, ...]] | None = None) -> GroundProblem:
    """Ground a unified-planning problem read from ``domain`` and ``problem`` into a :class:`GroundProblem`.

    The one entry point of grounding (docs/MODEL.md section 1): every typed
    atom of every predicate is a fact; the actions are the instances relaxed
    reachability keeps from ``:init`` (:func:`reachable_combos`: static facts
    and the positive conditions of at-start, over-all and at-end, found by a
    join over the reached facts rather than by enumerating every combination
    of objects), any other instance being ground when named
    (:class:`GroundActions`); an action whose duration needs a static fluent
    ``:init`` leaves undefined is not grounded; and the goal's literals are
    collected.

    Parameters
    ----------
    up_problem : unified_planning.model.Problem
        The problem as :func:`olisipo_pgm.pddl.reading.read_up` parsed it.
    domain, problem : str
        The paths it was read from (for the places of errors and the problem's record).
    names : mapping, optional
        Internal name -> the user's name, for names the reader renamed
        (:class:`olisipo_pgm.pddl.text.Rewrite`).
    reachable : bool
        False grounds every instance over every combination of typed objects
        (the reference the tests compare with; slow on large problems).
    unions : mapping, optional
        ``(predicate, position) -> member types`` of a predicate parameter the text declared
        ``(either ...)`` over types with different parents (:class:`olisipo_pgm.pddl.text.Rewrite`):
        its atoms are those over the members' objects only.

    Returns
    -------
    GroundProblem

    Raises
    ------
    UnsupportedFeatureError
        A feature outside docs/MODEL.md section 1, naming it and its place.
    PDDLError
        A goal that is statically false.
    """
    upp = up_problem
    names = dict(names or {})
    paths = (domain, problem)
    grounder = _Grounder(upp, paths, names)
    schemas = grounder.templates()
    user = grounder.user

    predicates: dict[str, tuple[str, ...]] = {}
    facts: list[str] = []
    unions = dict(unions or {})

    def objects(fl, k, prm):
        members = unions.get((user(fl.name), k))
        objs = upp.objects(prm.type)
        if members is not None:   # (either t1 t2): the objects of t1 or t2 (or of their subtypes)
            objs = [o for o in objs if members_hold(o.type, members)]
        return [o.name.lower() for o in objs]

    def members_hold(t, members) -> bool:
        while t is not None:
            if _type_name(t, names) in members:
                return True
            t = t.father
        return False

    typed = [(fl, [objects(fl, k, prm) for k, prm in enumerate(fl.signature)])
             for fl in upp.fluents if fl.type.is_bool_type()]
    count, limit = sum(math.prod(len(d) for d in doms) for _, doms in typed), max_facts()
    if count > limit:   # counted before any is built: a refusal in a second, not minutes and gigabytes
        raise PDDLError(f"{count:,} facts (every typed atom of every predicate) are more than the limit of"
                        f" {limit:,}; OLISIPO_MAX_FACTS raises it", problem)
    for fl, doms in typed:
        predicates[user(fl.name)] = tuple(
            f"(either {' '.join(unions[(user(fl.name), k)])})" if (user(fl.name), k) in unions
            else _type_name(prm.type, names) for k, prm in enumerate(fl.signature))
        for combo in itertools.product(*doms):
            facts.append(canonical_fact(user(fl.name), combo))

    init_atoms = set()
    # explicit values only: initial_values would build every ground atom with its default (36,000 in
    # peg solitaire p01, 7 s); a PDDL :init lists exactly the true facts and the defined functions
    for fl, val in upp.explicit_initial_values.items():
        if fl.fluent().type.is_bool_type() and val.is_true():
            init_atoms.add((user(fl.fluent().name), tuple(str(a).lower() for a in fl.args)))
    init = {canonical_fact(pred, args) for pred, args in init_atoms}
    grounder.check_implications(schemas, init_atoms)
    goal_t: list = []
    for g in upp.goals:
        grounder.literals(g, goal_t)      # before detach: a quantifier needs the problem's objects
    goal_t = grounder.decide_implications(goal_t)
    if reachable:
        found, reached = grounder.ground_reachable(schemas, init_atoms)
        actions = GroundActions(found, grounder.detach(schemas, init_atoms))
    else:
        actions, reached = MappingProxyType(dict(sorted(grounder.ground_all(schemas).items()))), None

    # equality between objects in the goal is decided now: (= a a) holds, (= a b) is false
    false_goal = any(t[0] == "<false>" or (t[0] == "=" and (t[1][0] == t[1][1]) != t[2]) for t in goal_t)
    goal = tuple(dict.fromkeys(Literal(canonical_fact(pred, (v for _, v in args)), pos)
                               for pred, args, pos in goal_t if pred not in ("<false>", "=")))
    if false_goal:
        raise PDDLError("the goal is statically false", problem, *_goal_place(problem))

    if unions:
        _check_unions(unions, set(facts), init, goal, actions, domain)
    schemas = {a.name.lower(): tuple(_type_name(prm.type, names) for prm in a.parameters)
               for a in upp.actions}
    objects = {o.name.lower(): _type_name(o.type, names) for o in upp.all_objects}
    return GroundProblem(
        name=upp.name,
        domain_name=domain_name(domain),
        facts=tuple(sorted(facts)),
        actions=actions,
        init=frozenset(init),
        goal=goal,
        predicates=MappingProxyType(predicates),
        schemas=MappingProxyType(schemas),
        objects=MappingProxyType(objects),
        domain_path=domain,
        problem_path=problem,
        up_problem=upp,
        up_names=MappingProxyType({u: i for i, u in names.items()}),
        reachable_facts=reached,
    )
