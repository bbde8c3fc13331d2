"""Hypothesis strategies: small random ground problems, probability models, beliefs and orders.

Problems are built directly as :class:`~olisipo_pgm.pddl.GroundProblem` objects
(no PDDL, ``up_problem=None``) over propositional facts ``(f0)``, ``(f1)`` …
with durative actions ``(d0)`` … and instantaneous actions ``(i0)`` … whose
conditions are random literals (negative ones included), whose effects add or
delete facts and whose over-all conditions are random literals.  Sizes stay
small (≤ 4 facts, ≤ 6 happenings by default) so exact inference with pgmpy
stays fast.
"""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType

from hypothesis import strategies as st

from olisipo_pgm.model import ProbabilityModel
from olisipo_pgm.pddl import Action, GroundProblem, Happening, HappeningKind, Literal

__all__ = ["Case", "problems", "models", "beliefs", "orders", "cases", "probabilities"]


@dataclass(frozen=True, slots=True)
class Case:
    """One evaluation: a problem, a model, a layer-0 belief, executing actions and a total order."""

    problem: GroundProblem
    model: ProbabilityModel
    belief: dict
    executing: tuple[str, ...]
    order: tuple[Happening, ...]


#: Probabilities with the edge cases the closed form must handle (0, 1, a + d = 0 or 2).
_open_unit = st.floats(0.02, 0.98, allow_nan=False, allow_infinity=False)
probabilities = st.one_of(_open_unit, _open_unit, st.sampled_from([0.0, 1.0]))


def _literals(draw, facts, max_size):
    chosen = draw(st.lists(st.sampled_from(facts), max_size=max_size, unique=True)) if facts else []
    return tuple(Literal(f, draw(st.booleans())) for f in chosen)


def _effects(draw, facts, max_size):
    lits = _literals(draw, facts, max_size)
    return tuple(sorted(lits))


@st.composite
def problems(draw, max_facts: int = 4, max_durative: int = 2, max_instant: int = 2) -> GroundProblem:
    """Draw a small propositional GroundProblem."""
    n_facts = draw(st.integers(1, max_facts))
    facts = tuple(f"(f{i})" for i in range(n_facts))
    n_dur = draw(st.integers(0, max_durative))
    n_inst = draw(st.integers(0 if n_dur else 1, max_instant))
    actions = {}
    for j in range(n_dur):
        name = f"(d{j})"
        actions[name] = Action(
            name=name, schema=f"d{j}", arguments=(), durative=True, duration=(1.0, 1.0),
            start_conditions=_literals(draw, facts, 2),
            overall_conditions=_literals(draw, facts, 2),
            end_conditions=_literals(draw, facts, 2),
            start_effects=_effects(draw, facts, 2),
            end_effects=_effects(draw, facts, 2))
    for j in range(n_inst):
        name = f"(i{j})"
        actions[name] = Action(
            name=name, schema=f"i{j}", arguments=(), durative=False, duration=(0.0, 0.0),
            start_conditions=_literals(draw, facts, 2), overall_conditions=(), end_conditions=(),
            start_effects=_effects(draw, facts, 2), end_effects=())
    init = frozenset(draw(st.lists(st.sampled_from(facts), unique=True)))
    goal = _literals(draw, facts, 3)
    return GroundProblem(
        name="random", domain_name="random", facts=facts,
        actions=MappingProxyType(dict(sorted(actions.items()))), init=init, goal=goal,
        predicates=MappingProxyType({f[1:-1]: () for f in facts}),
        schemas=MappingProxyType({a.schema: () for a in actions.values()}),
        objects=MappingProxyType({}), domain_path="<random>", problem_path="<random>",
        up_problem=None)


@st.composite
def models(draw, problem: GroundProblem) -> ProbabilityModel:
    """Draw a probability model with ground entries for every fact and action."""
    successes = {a: draw(probabilities) for a in problem.actions}
    effects = {}
    for a in problem.actions.values():
        for lit in (*a.start_effects, *a.end_effects):
            effects[(a.name, lit.fact)] = draw(probabilities)
    appears = {f: draw(probabilities) for f in problem.facts}
    disappears = {f: draw(probabilities) for f in problem.facts}
    return ProbabilityModel(successes=successes, effects=effects, appears=appears,
                            disappears=disappears, init=problem.init, source="<random>")


@st.composite
def beliefs(draw, problem: GroundProblem) -> dict:
    """Draw a layer-0 belief over every fact."""
    return {f: draw(probabilities) for f in problem.facts}


@st.composite
def orders(draw, problem: GroundProblem, executing: tuple[str, ...] = (), max_length: int = 6,
           close: bool = False) -> tuple[Happening, ...]:
    """Draw a structurally valid order: each action started at most once, ended only while open.

    With ``close`` every open action is ended by the end of the order (which then may be
    longer than ``max_length`` by the number of open actions).
    """
    open_ = set(executing)
    started = set(executing)
    out: list[Happening] = []
    length = draw(st.integers(min(1, max_length), max_length))
    for _ in range(length):
        options = []
        for a in problem.actions.values():
            if not a.durative:
                options.append(Happening(HappeningKind.INSTANT, a.name))
            elif a.name in open_:
                options.append(Happening(HappeningKind.END, a.name))
            elif a.name not in started:
                options.append(Happening(HappeningKind.START, a.name))
        if not options:
            break
        h = draw(st.sampled_from(sorted(options)))
        out.append(h)
        if h.kind is HappeningKind.START:
            open_.add(h.action)
            started.add(h.action)
        elif h.kind is HappeningKind.END:
            open_.discard(h.action)
    if close:
        for a in sorted(open_):
            out.append(Happening(HappeningKind.END, a))
    return tuple(out)


@st.composite
def cases(draw, max_facts: int = 4, max_length: int = 6, close: bool | None = None) -> Case:
    """Draw a whole evaluation case."""
    problem = draw(problems(max_facts=max_facts))
    model = draw(models(problem))
    belief = draw(beliefs(problem))
    durative = sorted(a.name for a in problem.actions.values() if a.durative)
    executing = tuple(draw(st.lists(st.sampled_from(durative), unique=True, max_size=1))) if durative else ()
    if close is None:
        close = draw(st.booleans())
    order = draw(orders(problem, executing, max_length=max_length, close=close))
    return Case(problem, model, belief, executing, order)
