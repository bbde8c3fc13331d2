"""Grounding: a unified-planning problem into the project's :class:`~olisipo_pgm.pddl.GroundProblem`.

The one entry point is :func:`ground`; everything else here is its helper.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping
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




def _type_name(t, names: Mapping[str, str] | None = None) -> str:
    """The user's name of a type (``str`` of a unified-planning user type also prints its father)."""
    low = t.name.lower() if t.is_user_type() else str(t).lower()
    return (names or {}).get(low, low)


def ground(up_problem, domain: str, problem: str, names: Mapping[str, str] | None = None) -> GroundProblem:
    """Ground a unified-planning problem read from ``domain`` and ``problem`` into a :class:`GroundProblem`.

    The one entry point of grounding (docs/MODEL.md section 1): every typed
    atom of every predicate is a fact, every action is ground over every
    combination of objects of its parameters' types (an action whose duration
    needs a static fluent ``:init`` leaves undefined is not grounded), and the
    goal's literals are collected.

    Parameters
    ----------
    up_problem : unified_planning.model.Problem
        The problem as :func:`olisipo_pgm.pddl.reading.read_up` parsed it.
    domain, problem : str
        The paths it was read from (for the places of errors and the problem's record).
    names : mapping, optional
        Internal name -> the user's name, for names the reader renamed
        (:class:`olisipo_pgm.pddl.text.Rewrite`).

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
    return GroundProblem(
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
