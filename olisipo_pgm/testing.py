"""Hypothesis strategies and ready property checks, for testing your own domains and search functions.

Strategies (they need `Hypothesis <https://hypothesis.readthedocs.io>`_, in
the ``test`` extra):

- :func:`problems`: small random propositional :class:`~olisipo_pgm.pddl.GroundProblem`
  objects (no PDDL, ``up_problem=None``) over facts ``(f0)``, ``(f1)`` … with
  durative actions ``(d0)`` … and instantaneous actions ``(i0)`` … whose
  conditions are random literals (negative ones included), whose effects add
  or delete facts and whose over-all conditions are random literals;
- :func:`models`, :func:`beliefs`: a probability model and a layer-0 belief of a problem;
- :func:`orders`: structurally valid total orders of a problem's happenings;
- :func:`plan_graphs`: a random time-triggered plan of a problem and its plan graph Π
  (optionally relaxed to Π^f), what a search takes;
- :func:`cases`, :func:`search_cases`: all of the above drawn together.

Sizes stay small (≤ 4 facts, ≤ 6 happenings by default) so that exact
inference and exhaustive enumeration stay fast.

Checks (plain functions: each raises :class:`AssertionError` with a message
saying what failed, and returns normally otherwise; call them from your own
pytest tests, on random cases or on your own problems):

- :func:`check_proposition_2`: ``P(A)`` never increases as happenings are appended;
- :func:`check_proposition_3`: ``P(A) ≥ P(A ∩ G)`` for every prefix;
- :func:`check_fast_equals_exact`: the fast evaluator equals exact inference on the
  plan DBN, pruned and unpruned, by every exact method asked for;
- :func:`check_search_optimal`: a search function's answer is valid and as good as
  exhaustive enumeration (:func:`olisipo_pgm.search.exhaustive_search`).

Examples
--------
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem
>>> from olisipo_pgm.model import load_model
>>> b = bundled("sf3/p1")
>>> problem = load_problem(*b.pddl_paths())
>>> model = load_model(b.model, problem)
>>> order = [problem.happening(t) for t in ("start (go_maintain_machine m1)", "end (go_maintain_machine m1)")]
>>> check_proposition_2(problem, model, order)
>>> check_fast_equals_exact(problem, model, order, tol=1e-9)
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType

try:
    from hypothesis import strategies as st
except ImportError:   # the checks work without Hypothesis; the strategies do not
    st = None

from .model import ProbabilityModel
from .pddl import Action, GroundProblem, Happening, HappeningKind, Literal, open_sets

__all__ = ["Case", "SearchCase", "problems", "models", "beliefs", "orders", "plan_graphs", "cases",
           "search_cases", "probabilities", "check_proposition_2", "check_proposition_3",
           "check_fast_equals_exact", "check_search_optimal"]


def _need_hypothesis():
    if st is None:
        raise ImportError('olisipo_pgm.testing\'s strategies need Hypothesis: pip install "olisipo_pgm[test]"'
                          " (or hypothesis>=6.80)")


@dataclass(frozen=True, slots=True)
class Case:
    """One evaluation: a problem, a model, a layer-0 belief, executing actions and a total order."""

    problem: GroundProblem
    model: ProbabilityModel
    belief: dict
    executing: tuple[str, ...]
    order: tuple[Happening, ...]


@dataclass(frozen=True, slots=True)
class SearchCase:
    """One search: a problem, a model, a plan graph, the observed state and the executing actions."""

    problem: GroundProblem
    model: ProbabilityModel
    graph: object
    state: frozenset[str]
    executing: tuple[str, ...]


# ------------------------------------------------------------------------------------------------
# Strategies
# ------------------------------------------------------------------------------------------------

if st is not None:
    _open_unit = st.floats(0.02, 0.98, allow_nan=False, allow_infinity=False)
    #: Probabilities with the edge cases the closed form must handle (0, 1, a + d = 0 or 2).
    probabilities = st.one_of(_open_unit, _open_unit, st.sampled_from([0.0, 1.0]))
    _composite = st.composite
else:
    probabilities = None

    def _composite(f):
        def refuse(*args, **kwargs):
            _need_hypothesis()
        refuse.__doc__ = f.__doc__
        refuse.__name__ = f.__name__
        return refuse


def _literals(draw, facts, max_size):
    chosen = draw(st.lists(st.sampled_from(facts), max_size=max_size, unique=True)) if facts else []
    return tuple(Literal(f, draw(st.booleans())) for f in chosen)


def _effects(draw, facts, max_size):
    return tuple(sorted(_literals(draw, facts, max_size)))


@_composite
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


@_composite
def models(draw, problem: GroundProblem) -> ProbabilityModel:
    """Draw a probability model with ground entries for every fact and action of ``problem``."""
    successes = {a: draw(probabilities) for a in problem.actions}
    effects = {}
    for a in problem.actions.values():
        for lit in (*a.start_effects, *a.end_effects):
            effects[(a.name, lit.fact)] = draw(probabilities)
    appears = {f: draw(probabilities) for f in problem.facts}
    disappears = {f: draw(probabilities) for f in problem.facts}
    return ProbabilityModel(successes=successes, effects=effects, appears=appears,
                            disappears=disappears, init=problem.init, source="<random>")


@_composite
def beliefs(draw, problem: GroundProblem) -> dict:
    """Draw a layer-0 belief over every fact of ``problem``."""
    return {f: draw(probabilities) for f in problem.facts}


@_composite
def orders(draw, problem: GroundProblem, executing: tuple[str, ...] = (), max_length: int = 6,
           close: bool = False) -> tuple[Happening, ...]:
    """Draw a structurally valid order: each action started at most once, ended only while open.

    With ``close`` every open action is ended by the end of the order (which then may be
    longer than ``max_length`` by the number of open actions).  Conditions are not
    checked: the order may well have ``P(A) = 0``.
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
        open_ = set(open_sets([h], open_)[-1])
        if h.kind is HappeningKind.START:
            started.add(h.action)
    if close:
        for a in sorted(open_):
            out.append(Happening(HappeningKind.END, a))
    return tuple(out)


@_composite
def plan_graphs(draw, problem: GroundProblem, max_steps: int = 4, relaxed: bool | None = None):
    """Draw a time-triggered plan of ``problem`` (1 to ``max_steps`` steps) and return its plan graph.

    With ``relaxed`` None, Π or its relaxation Π^f is drawn too.
    """
    from .partial_order import build_plan_graph, relax
    from .planning import PlanStep, TimedPlan

    names = sorted(problem.actions)
    steps = []
    for _ in range(draw(st.integers(1, max_steps))):
        a = draw(st.sampled_from(names))
        act = problem.actions[a]
        t = draw(st.sampled_from([0.0, 0.5, 1.0, 1.5, 2.0, 3.0]))
        steps.append(PlanStep(t, a, act.duration[0] if act.durative else None))
    graph = build_plan_graph(problem, TimedPlan(tuple(steps), "hypothesis"))
    if relaxed is None:
        relaxed = draw(st.booleans())
    return relax(graph) if relaxed else graph


@_composite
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


@_composite
def search_cases(draw, max_facts: int = 4, max_steps: int = 4) -> SearchCase:
    """Draw a whole search case: a problem, a model, a plan graph, a state and executing actions."""
    problem = draw(problems(max_facts=max_facts))
    model = draw(models(problem))
    graph = draw(plan_graphs(problem, max_steps))
    state = frozenset(draw(st.lists(st.sampled_from(problem.facts), unique=True)))
    durative = sorted(a for a in problem.actions if problem.actions[a].durative)
    executing = tuple(draw(st.lists(st.sampled_from(durative), unique=True, max_size=1))) if durative else ()
    return SearchCase(problem, model, graph, state, executing)


# ------------------------------------------------------------------------------------------------
# Checks
# ------------------------------------------------------------------------------------------------


def _fail(message: str):
    raise AssertionError(message)


def _pushes(problem, model, order, belief, executing):
    """``(i, h, P(A), P(A ∩ G))`` after each push of the incremental evaluator (i = 0: nothing pushed)."""
    from .evaluator import IncrementalEvaluator

    ev = IncrementalEvaluator(problem, model, belief, executing)
    yield 0, None, ev.p_actions, ev.p_success()
    for i, h in enumerate(order, 1):
        ev.push(h)
        yield i, h, ev.p_actions, ev.p_success()


def check_proposition_2(problem: GroundProblem, model: ProbabilityModel, order: Sequence[Happening],
                        belief: Mapping[str, float] | None = None, executing: Iterable[str] = (),
                        tol: float = 1e-12) -> None:
    """Check the paper's proposition 2: ``P(A)`` of a prefix never increases as happenings are appended.

    ``P(A)`` is the prefix value the search bounds with (the incremental
    evaluator's, every open action's over-all literals required so far).

    Raises
    ------
    AssertionError
        Naming the first happening whose push increased ``P(A)`` by more than ``tol``.
    """
    previous = None
    for i, h, p_a, _ in _pushes(problem, model, order, belief, tuple(executing)):
        if not (-tol <= p_a <= 1.0 + tol):
            _fail(f"proposition 2: P(A) = {p_a!r} after {i} happenings is not a probability")
        if previous is not None and p_a > previous + tol:
            _fail(f"proposition 2 fails: appending happening {i} ({h}) raised P(A) from {previous!r} to {p_a!r}")
        previous = p_a


def check_proposition_3(problem: GroundProblem, model: ProbabilityModel, order: Sequence[Happening],
                        belief: Mapping[str, float] | None = None, executing: Iterable[str] = (),
                        tol: float = 1e-12) -> None:
    """Check the paper's proposition 3: ``P(A) ≥ P(A ∩ G)``, for every prefix and for the whole order.

    The whole order is also evaluated as docs/MODEL.md defines it
    (:func:`olisipo_pgm.evaluator.evaluate_order`: actions left open carry no
    over-all requirement).

    Raises
    ------
    AssertionError
        Naming the first prefix with ``P(A ∩ G) > P(A) + tol``.
    """
    from .evaluator import evaluate_order

    executing = tuple(executing)
    for i, h, p_a, p_g in _pushes(problem, model, order, belief, executing):
        if p_g > p_a + tol or p_g < -tol:
            _fail(f"proposition 3 fails after {i} happenings ({h}): P(A ∩ G) = {p_g!r} > P(A) = {p_a!r}"
                  if p_g > p_a + tol else f"proposition 3: P(A ∩ G) = {p_g!r} < 0 after {i} happenings")
    e = evaluate_order(problem, model, order, belief, executing)
    if e.p_success > e.p_actions + tol:
        _fail(f"proposition 3 fails on the whole order: P(A ∩ G) = {e.p_success!r} > P(A) = {e.p_actions!r}")


def check_fast_equals_exact(problem: GroundProblem, model: ProbabilityModel, order: Sequence[Happening],
                            tol: float = 1e-9, belief: Mapping[str, float] | None = None,
                            executing: Iterable[str] = (), methods: Iterable[str] | None = None,
                            unpruned: bool = True) -> None:
    """Check that the fast evaluator's ``P(A)``, ``P(A ∩ G)`` equal exact inference within ``tol``.

    Parameters
    ----------
    methods : iterable of str, optional
        Exact methods of :data:`olisipo_pgm.exact.METHODS`; by default ``"ve"``
        and every other installed one.
    unpruned : bool
        Also evaluate the unpruned plan DBN (by variable elimination), which
        grows exponentially with the CPDs of long orders.

    Raises
    ------
    AssertionError
        Naming the method, the network and both values that differ.
    """
    from .evaluator import evaluate_order
    from .exact import METHODS, available_methods, evaluate_exact

    executing = tuple(executing)
    fast = evaluate_order(problem, model, order, belief, executing)
    names = list(methods) if methods is not None else available_methods()
    for name in names:
        if name not in METHODS:
            _fail(f"unknown exact method {name!r}; expected one of {', '.join(METHODS)}")
    runs = [(n, True) for n in names] + ([("ve", False)] if unpruned else [])
    for name, pruned in runs:
        r = evaluate_exact(problem, model, order, belief, executing, pruned=pruned, method=name)
        for what, a, b in (("P(A)", fast.p_actions, r.p_actions), ("P(A ∩ G)", fast.p_success, r.p_success)):
            if not abs(a - b) <= tol:
                _fail(f"fast != exact: {what} fast {a!r}, {name} on the {'pruned' if pruned else 'unpruned'}"
                      f" DBN {b!r} (|difference| {abs(a - b):.3g} > {tol:g}) for the order"
                      f" {[str(h) for h in order]}")


def check_search_optimal(problem: GroundProblem, model: ProbabilityModel, graph,
                         search: Callable | None = None, state: Iterable[str] | None = None,
                         executing: Iterable[str] = (), rel_tol: float = 1e-9):
    """Check that ``search`` finds an optimal order of ``graph``, against exhaustive enumeration.

    Parameters
    ----------
    search : callable, optional
        ``search(problem, model, graph, state, executing) -> SearchResult`` (or
        anything with ``order``, ``p_success`` and ``p_actions``); by default
        :func:`olisipo_pgm.search.pgen`.
    graph : PlanGraph
        Π or Π^f (:mod:`olisipo_pgm.partial_order`); keep it small, enumeration
        is factorial.

    Returns
    -------
    The search's result, once checked.

    Raises
    ------
    AssertionError
        If the order is invalid (not a path of the graph, or not executable
        from ``state`` under the deterministic semantics), its claimed values
        are not its values, or its ``P(A ∩ G)`` differs from the best of
        every valid order.
    """
    from .evaluator import evaluate_order
    from .model import belief_from_state
    from .search import exhaustive_search, pgen

    search = pgen if search is None else search
    s0 = problem.init if state is None else frozenset(state)
    executing = tuple(executing)
    best = exhaustive_search(problem, model, graph, s0, executing)
    got = search(problem, model, graph, s0, executing)
    name = getattr(search, "__name__", repr(search))
    order = tuple(got.order)
    if best.found and not got.p_success > 0.0:
        _fail(f"{name} found nothing; exhaustive enumeration finds P(A ∩ G) = {best.p_success!r} with"
              f" {[str(h) for h in best.order]}")
    if order or got.p_success > 0.0:   # an empty order is an answer when the goal already holds
        run = problem.run(order, s0, executing)   # valid: executable, the goal reached, nothing open
        if not run.valid:
            _fail(f"{name} returned an invalid order {[str(h) for h in order]}: {run.reason}")
        nodes = tuple(getattr(got, "nodes", ()))
        if nodes:
            from .partial_order import is_consistent

            if tuple(graph.happening(n) for n in nodes) != order or not is_consistent(graph, list(nodes)):
                _fail(f"{name} returned nodes {list(nodes)} that are not a consistent path of the graph"
                      f" giving {[str(h) for h in order]}")
        e = evaluate_order(problem, model, order, belief=belief_from_state(s0, problem.facts), executing=executing)
        for what, claimed, value in (("P(A ∩ G)", got.p_success, e.p_success), ("P(A)", got.p_actions, e.p_actions)):
            if not math.isclose(claimed, value, rel_tol=rel_tol, abs_tol=1e-15):
                _fail(f"{name} claims {what} = {claimed!r} for {[str(h) for h in order]}, whose value is {value!r}")
    if not math.isclose(got.p_success, best.p_success, rel_tol=rel_tol, abs_tol=1e-300):
        _fail(f"{name} is not optimal: P(A ∩ G) = {got.p_success!r} for {[str(h) for h in order]}; exhaustive"
              f" enumeration finds {best.p_success!r} with {[str(h) for h in best.order]}")
    return got
