"""PGen's goal bound on its own: a true upper bound, and the written-out closure == the reference.

Every valid solution order of a small random problem is enumerated
(:func:`olisipo_pgm.search.enumerate_orders`, written with plain sets); at
every proper prefix of every such order, ``P(A) · bound`` must be at least
the order's ``P(A ∩ G)``, and the hot closure of :meth:`GoalBound.bind` must
return exactly (``==``) what :meth:`GoalBound.reference` computes.
"""

from __future__ import annotations

from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from olisipo_pgm.data import bundled
from olisipo_pgm.bounds import GoalBound
from olisipo_pgm.evaluator import IncrementalEvaluator
from olisipo_pgm.model import belief_from_state
from olisipo_pgm.search import PGen, enumerate_orders

from test_search import search_cases


def _walk(searcher: PGen, ev: IncrementalEvaluator, nodes, state, executing):
    """Push ``nodes`` one by one; yield (used, open, deterministic state, remaining) after each push."""
    s, o = searcher._start_masks(frozenset(state), frozenset(executing))
    used = 0
    n = len(searcher._nodes)
    for k in nodes:
        s, o = searcher._step(k, s, o)
        used |= 1 << k
        ev.push_compiled(searcher._nodes[k].compiled)
        yield used, o, s, n - used.bit_count()


def _solutions(problem, model, graph, state, executing, limit=300):
    pos = {node: k for k, node in enumerate(graph.nodes())}
    out = []
    for nodes in enumerate_orders(problem, graph, state, executing):
        ev = IncrementalEvaluator(problem, model, belief_from_state(state, problem.facts), executing)
        for node in nodes:
            ev.push(graph.happening(node))
        out.append((tuple(pos[n] for n in nodes), ev.p_success()))
        if len(out) >= limit:
            break
    return out


@settings(max_examples=150)
@given(search_cases())
def test_the_bound_is_never_below_the_value_of_any_completion(case):
    problem, model, graph, state, executing = case
    searcher = PGen(problem, model, graph, bound=GoalBound)
    for nodes, value in _solutions(problem, model, graph, state, executing):
        ev = IncrementalEvaluator(problem, model, belief_from_state(state, problem.facts), executing)
        for used, o, s, remaining in _walk(searcher, ev, nodes, state, executing):
            if not remaining:
                break   # the search bounds only prefixes with something left to append
            bound = ev.p_actions * searcher.bound(ev, used, o, s, remaining)
            # a mathematical bound; the relative 1e-12 allows for the round-off of two products
            assert bound >= value * (1 - 1e-12), (nodes, used, bound, value)


@settings(max_examples=150)
@given(search_cases())
def test_the_written_out_bound_is_the_reference_bit_for_bit(case):
    """Also through the landmark cache: one bound object sees the same (used, open, state) many times."""
    problem, model, graph, state, executing = case
    searcher = PGen(problem, model, graph, bound=GoalBound)
    bound = searcher.bound
    hits = 0
    for nodes, _ in _solutions(problem, model, graph, state, executing):
        ev = IncrementalEvaluator(problem, model, belief_from_state(state, problem.facts), executing)
        factor = bound.bind(ev.chain_state())
        for used, o, s, remaining in _walk(searcher, ev, nodes, state, executing):
            hits += (used, o, s) in bound._landmark_cache
            assert factor((used, o, s), remaining, ev.layer) == bound.reference(ev, used, o, s, remaining)


@settings(max_examples=150)
@given(search_cases())
def test_push_is_at_most_p_actions_times_success_where_the_search_prunes_before_pushing(case):
    """The search cuts a child when ``P(A) · success <= best`` without pushing it: push never exceeds that."""
    problem, model, graph, state, executing = case
    searcher = PGen(problem, model, graph, bound=GoalBound)
    s0, o0 = searcher._start_masks(frozenset(state), frozenset(executing))
    ev = IncrementalEvaluator(problem, model, belief_from_state(state, problem.facts), executing)

    def rec(s, o, used, depth):
        pa = ev.p_actions
        for k, succ, comp, ns, no, nused, *_ in searcher._applicable_children(s, o, used):
            assert ev.push_compiled(comp) <= pa * succ
            if depth < 4:
                rec(ns, no, nused, depth + 1)
            ev.pop()

    rec(s0, o0, 0, 0)


@settings(max_examples=100)
@given(search_cases())
def test_applicable_children_are_the_written_out_step(case):
    problem, model, graph, state, executing = case
    searcher = PGen(problem, model, graph, bound=GoalBound)
    s0, o0 = searcher._start_masks(frozenset(state), frozenset(executing))
    frontier = [(s0, o0, 0)]
    for _ in range(30):
        if not frontier:
            break
        s, o, used = frontier.pop()
        kids = searcher._applicable_children(s, o, used)
        want = [(k, searcher._step(k, s, o)) for k in range(len(searcher._nodes)) if not used >> k & 1]
        want = [(k, nxt) for k, nxt in want if nxt is not None]
        assert [(c[0], (c[3], c[4])) for c in kids] == want
        frontier.extend((c[3], c[4], c[5]) for c in kids)


def test_the_landmark_cache_is_reused_and_still_the_reference(load_bundled):
    """On sf3/p1 many orders reach the same (used, open, state): the cached path is exercised."""
    from olisipo_pgm.data import bundled
    from olisipo_pgm.model import load_model
    from olisipo_pgm.partial_order import build_plan_graph, relax
    from olisipo_pgm.planning import parse_plan_text

    from test_search import SF3_PLAN

    problem = load_bundled("sf3")
    model = load_model(bundled("sf3/p1").model, problem)
    plan = parse_plan_text(SF3_PLAN, problem)
    graph = relax(build_plan_graph(problem, plan))
    searcher = PGen(problem, model, graph, bound=GoalBound)
    hits = checked = 0
    for nodes, _ in _solutions(problem, model, graph, problem.init, ()):
        ev = IncrementalEvaluator(problem, model, belief_from_state(problem.init, problem.facts))
        factor = searcher.bound.bind(ev.chain_state())
        for used, o, s, remaining in _walk(searcher, ev, nodes, problem.init, ()):
            hits += (used, o, s) in searcher.bound._landmark_cache
            assert factor((used, o, s), remaining, ev.layer) == searcher.bound.reference(ev, used, o, s, remaining)
            checked += 1
    assert checked > 10 and hits > 0


def test_a_needed_condition_that_holds_only_probably_is_counted_soft(tmp_path):
    """add_p's end makes (p) with probability 0.8; over_p needs (p) over all and makes the goal (s).

    After add_p, (p) holds in the deterministic state, so it is no landmark; before the soft
    requirements the bound ignored its 0.8 (bound 0.9, over_p's success).  Now the bound is the
    true optimum 0.9 * 0.8 (to DECAY_SLACK), and it still bounds the order's value.
    """
    from pathlib import Path

    from olisipo_pgm.model import load_model
    from olisipo_pgm.partial_order import build_plan_graph, relax
    from olisipo_pgm.pddl import load_problem
    from olisipo_pgm.planning import parse_plan_text

    toy = Path(__file__).parent / "data" / "toy"
    problem_file = tmp_path / "p.pddl"
    problem_file.write_text("(define (problem soft) (:domain toy) (:init) (:goal (s)))\n")
    model_file = tmp_path / "m.yaml"
    model_file.write_text("actions:\n  add_p: {effects: {p: 0.8}}\n  over_p: {success: 0.9}\n")
    problem = load_problem(toy / "domain.pddl", problem_file)
    model = load_model(model_file, problem)
    plan = parse_plan_text("0.0: (add_p) [1.0]\n1.01: (over_p) [1.0]\n", problem, "soft.plan")
    graph = relax(build_plan_graph(problem, plan))
    searcher = PGen(problem, model, graph, bound=GoalBound)
    order = [searcher.position[n] for n in graph.nodes()]   # add_p's start and end, then over_p's
    ev = IncrementalEvaluator(problem, model)
    walk = list(_walk(searcher, ev, order[:2], problem.init, ()))
    used, o, s, remaining = walk[-1]
    bound = ev.p_actions * searcher.bound(ev, used, o, s, remaining)
    assert bound == searcher.bound.reference(ev, used, o, s, remaining)
    result = searcher.search()
    assert result.optimal and abs(result.p_success - 0.72) < 1e-12
    assert result.p_success <= bound <= 0.72 * (1 + 1e-11)


def test_placed_actions_tighten_the_root_bound_of_sf3_and_still_bound_the_optimum(load_bundled):
    """SF3: each go_maintain_machine reads its own machine_is_working (decaying) and makes its goal.

    An action cannot both start early (before its machine decays) and end late (before its goal
    decays) for free, and three actions need six layers: the placement bound sees it, the bound
    without placements (the same object with none) does not.  Both must be at least the optimum.
    """
    from olisipo_pgm.model import load_model
    from olisipo_pgm.partial_order import build_plan_graph, relax
    from olisipo_pgm.planning import make_planner

    problem = load_bundled("sf3")
    model = load_model(bundled("sf3/p1").model, problem)
    graph = relax(build_plan_graph(problem, make_planner("tamer").plan(problem)))
    searcher = PGen(problem, model, graph, bound=GoalBound)
    assert all(len(p) == 1 for p in searcher.bound.placements)   # one placed action per goal
    ev = IncrementalEvaluator(problem, model)
    s, o = searcher._start_masks(problem.init, frozenset())
    n = len(searcher._nodes)
    placed = searcher.bound(ev, 0, o, s, n)
    assert placed == searcher.bound.reference(ev, 0, o, s, n)
    optimum = searcher.search().p_success
    searcher.bound.placements = tuple(() for _ in searcher.bound.placements)
    searcher.bound._landmark_cache.clear()
    plain = searcher.bound(ev, 0, o, s, n)
    assert optimum <= placed < plain * (1 - 1e-3), (optimum, placed, plain)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_the_placement_bound_holds_on_factory_problems_with_random_models(data, load_bundled):
    """SF3 and AF3 with every probability drawn (appear and disappear included), from random states.

    Their actions read facts of their own, so the placements apply; at every proper prefix of
    every solution, P(A) times the bound must be at least that solution's value.
    """
    from strategies import models

    name = data.draw(st.sampled_from(["sf3", "af3"]))
    problem = load_bundled(name)
    graph = _factory_graph(name, problem)
    model = data.draw(models(problem))
    state = frozenset(data.draw(st.lists(st.sampled_from(problem.facts), unique=True)))
    searcher = PGen(problem, model, graph, bound=GoalBound)
    assume(any(searcher.bound.placements))   # none where a machine's chain oscillates (λ < 0)
    for nodes, value in _solutions(problem, model, graph, state, (), limit=150):
        ev = IncrementalEvaluator(problem, model, belief_from_state(state, problem.facts), ())
        for used, o, s, remaining in _walk(searcher, ev, nodes, state, ()):
            if not remaining:
                break
            bound = ev.p_actions * searcher.bound(ev, used, o, s, remaining)
            assert bound >= value * (1 - 1e-12), (nodes, used, bound, value)
            assert searcher.bound(ev, used, o, s, remaining) == searcher.bound.reference(ev, used, o, s, remaining)


_FACTORY_GRAPHS: dict = {}


def _factory_graph(name, problem):
    from olisipo_pgm.partial_order import build_plan_graph, relax
    from olisipo_pgm.planning import make_planner

    if name not in _FACTORY_GRAPHS:
        _FACTORY_GRAPHS[name] = relax(build_plan_graph(problem, make_planner("tamer").plan(problem)))
    return _FACTORY_GRAPHS[name]
