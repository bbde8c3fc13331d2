"""PGen at scale: merging, dead ends, the layer-price bound and the incumbent strategies, each exact.

Every claim is checked against exhaustive enumeration (:func:`olisipo_pgm.search.enumerate_orders`,
written with plain sets) or against the search with the piece switched off.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from olisipo_pgm.evaluator import IncrementalEvaluator, evaluate_order
from olisipo_pgm.generator import factory_domain, factory_problem, random_model
from olisipo_pgm.incumbents import beam_order, move_improve
from olisipo_pgm.layer_bound import LayerPriceBound, MinBound, placement_values
from olisipo_pgm.model import belief_from_state
from olisipo_pgm.partial_order import IncrementalSTN, build_plan_graph, is_consistent, relax
from olisipo_pgm.planning import parse_plan_text
from olisipo_pgm.pddl import load_problem
from olisipo_pgm.search import PGen, enumerate_orders, exhaustive_search

from test_search import assert_valid, search_cases


def _factory(tmp_path, kind: str, machines: int, seed: int):
    """A generated factory with a random model, planned as the generator's own sequential plan."""
    d = tmp_path / f"{kind}{machines}"
    d.mkdir(exist_ok=True)
    (d / "domain.pddl").write_text(factory_domain(kind))
    (d / "problem.pddl").write_text(factory_problem(kind, machines))
    problem = load_problem(d / "domain.pddl", d / "problem.pddl")
    model = random_model(problem, np.random.default_rng([seed, 1]))
    if kind == "sf":
        text = "".join(f"0.0: (go_maintain_machine m{i}) [1.0]\n" for i in range(1, machines + 1))
    else:
        lines, t = [], 0.0
        for i in range(1, machines + 1):
            lines.append(f"{t:.2f}: (maintain_machine m{i}) [1.0]")
            t += 1.01
            if i < machines:
                lines.append(f"{t:.2f}: (go_to_machine m{i} m{i + 1}) [1.0]")
                t += 1.01
        text = "\n".join(lines) + "\n"
    plan = parse_plan_text(text, problem, "generated.plan")
    return problem, model, relax(build_plan_graph(problem, plan))


def _solutions(problem, model, graph, state=None, executing=()):
    """Every solution order as ``(node indices of PGen, P(A ∩ G))``."""
    pos = {node: k for k, node in enumerate(graph.nodes())}
    belief = None if state is None else belief_from_state(frozenset(state), problem.facts)
    out = []
    for nodes in enumerate_orders(problem, graph, state, executing):
        e = evaluate_order(problem, model, [graph.happening(n) for n in nodes], belief=belief, executing=executing)
        out.append((tuple(pos[n] for n in nodes), e.p_success))
    return out


FACTORIES = [("sf", 3, 1), ("sf", 4, 2), ("sf", 4, 5), ("af", 3, 3), ("af", 4, 4)]


@pytest.mark.parametrize("kind,machines,seed", FACTORIES)
def test_the_search_equals_exhaustive_enumeration_on_generated_factories(tmp_path, kind, machines, seed):
    """Merging, the dead-end test, the layer prices and the incumbents: the exhaustive optimum, exactly."""
    problem, model, graph = _factory(tmp_path, kind, machines, seed)
    best = exhaustive_search(problem, model, graph)
    for options in ({}, {"incumbent_after": 1}, {"transpositions": False}, {"incumbent": False}):
        got = PGen(problem, model, graph).search(**options)
        assert got.optimal and math.isclose(got.p_success, best.p_success, rel_tol=1e-12), options
        assert_valid(got, problem, model, graph)
    merged = PGen(problem, model, graph).search()
    plain = PGen(problem, model, graph).search(transpositions=False)
    assert merged.nodes == plain.nodes


def test_merging_happens_and_changes_nothing(tmp_path):
    """On SF5 prefixes are merged (transpositions > 0), and the result is the unmerged one."""
    problem, model, graph = _factory(tmp_path, "sf", 5, 2)
    merged = PGen(problem, model, graph).search(incumbent=False)
    plain = PGen(problem, model, graph).search(incumbent=False, transpositions=False)
    assert merged.stats.transpositions > 0
    assert merged.stats.expanded < plain.stats.expanded
    assert merged.nodes == plain.nodes and merged.p_success == plain.p_success


_THREE_DURATIONS = """
(define (domain three)
(:requirements :strips :durative-actions)
(:predicates (g1) (g2) (g3))
(:durative-action a1 :parameters () :duration (= ?duration 1) :condition () :effect (at end (g1)))
(:durative-action a2 :parameters () :duration (= ?duration 2) :condition () :effect (at end (g2)))
(:durative-action a3 :parameters () :duration (= ?duration 3) :condition () :effect (at end (g3)))
)
"""
_THREE_PROBLEM = "(define (problem three) (:domain three) (:init) (:goal (and (g1) (g2) (g3))))"


def test_prefixes_that_differ_only_in_time_are_not_merged(tmp_path):
    """The six orders of the three starts share used nodes, open actions, state and beliefs.

    Only ``start a3, start a2, start a1`` (each a time unit after the last) lets the ends come
    as ``a3, a2, a1``, which the decay rates make best (g1 decays fastest, so it is made last);
    the depth-first search meets that start order last.  Merging the six on their facts alone
    would skip it; their projections of the STN tell them apart.
    """
    (tmp_path / "d.pddl").write_text(_THREE_DURATIONS)
    (tmp_path / "p.pddl").write_text(_THREE_PROBLEM)
    problem = load_problem(tmp_path / "d.pddl", tmp_path / "p.pddl")
    from olisipo_pgm.model import ProbabilityModel

    model = ProbabilityModel(successes={}, effects={}, appears={},
                             disappears={"(g1)": 0.3, "(g2)": 0.1, "(g3)": 0.01}, init=problem.init, source="<test>")
    plan = parse_plan_text("0.0: (a1) [1.0]\n0.0: (a2) [2.0]\n0.0: (a3) [3.0]\n", problem, "three.plan")
    graph = relax(build_plan_graph(problem, plan))
    best = exhaustive_search(problem, model, graph)
    assert [str(h) for h in best.order] == ["start (a3)", "start (a2)", "start (a1)", "end (a3)", "end (a2)",
                                            "end (a1)"]
    for options in ({}, {"incumbent": False}, {"incumbent_after": 1}):
        got = PGen(problem, model, graph).search(**options)
        assert got.p_success == best.p_success and got.order == best.order, options


@settings(max_examples=150)
@given(search_cases())
def test_no_prefix_of_a_solution_is_a_dead_end(case):
    problem, model, graph, state, executing = case
    searcher = PGen(problem, model, graph)
    for nodes, _ in _solutions(problem, model, graph, state, executing)[:200]:
        s, o = searcher._start_masks(frozenset(state), frozenset(executing))
        used = 0
        for k in nodes:
            s, o = searcher.step(k, s, o)
            used |= 1 << k
            assert not searcher.dead_end(used, o, s), (nodes, k)


@settings(max_examples=150)
@given(search_cases())
def test_the_search_with_every_piece_equals_exhaustive_on_random_problems(case):
    problem, model, graph, state, executing = case
    best = exhaustive_search(problem, model, graph, state, executing)
    got = PGen(problem, model, graph).search(state, executing, incumbent_after=1)
    assert got.found == best.found
    if best.found:
        assert math.isclose(got.p_success, best.p_success, rel_tol=1e-9, abs_tol=1e-300)


def _walk_bound(problem, model, graph, bound_factory, state=None, executing=()):
    """Every proper prefix of every solution: (P(A) · factor, value of the solution)."""
    searcher = PGen(problem, model, graph, bound=bound_factory)
    st_ = problem.init if state is None else frozenset(state)
    belief = None if state is None else belief_from_state(st_, problem.facts)
    s0, o0 = searcher._start_masks(st_, frozenset(executing))
    root_ev = IncrementalEvaluator(problem, model, belief=belief, executing=executing)
    prepared = searcher.bound.prepare(root_ev.chain_state(), (0, o0, s0))
    out = []
    for nodes, value in _solutions(problem, model, graph, state, executing)[:400]:
        ev = IncrementalEvaluator(problem, model, belief=belief, executing=executing)
        factor = searcher.bound.bind(ev.chain_state(), root=(0, o0, s0))
        s, o, used = s0, o0, 0
        for i, k in enumerate(nodes[:-1]):
            s, o = searcher.step(k, s, o)
            used |= 1 << k
            pa = ev.push_compiled(searcher.nodes[k].compiled)
            out.append((pa * factor((used, o, s), len(searcher.nodes) - used.bit_count(), i + 1), value))
    return prepared, out


@pytest.mark.parametrize("kind,machines,seed", FACTORIES)
def test_the_layer_price_bound_is_never_below_any_completion(tmp_path, kind, machines, seed):
    problem, model, graph = _factory(tmp_path, kind, machines, seed)
    prepared, pairs = _walk_bound(problem, model, graph,
                                  lambda *a: LayerPriceBound(*a, activate_after=1))
    assert pairs
    if kind == "sf":
        assert prepared   # every node is needed and every machine is a group: the bound applies
    for bound, value in pairs:
        assert bound >= value * (1 - 1e-12), (bound, value)


def test_the_layer_price_bound_at_the_root_is_the_optimum_without_time_on_sf4(tmp_path):
    """Every machine's start and end may go anywhere: the relaxation is the optimum of all interleavings."""
    problem, model, graph = _factory(tmp_path, "sf", 4, 3)
    searcher = PGen(problem, model, graph, bound=lambda *a: LayerPriceBound(*a, activate_after=1))
    ev = IncrementalEvaluator(problem, model)
    s0, o0 = searcher._start_masks(problem.init, frozenset())
    assert searcher.bound.prepare(ev.chain_state(), (0, o0, s0))
    root = searcher.bound.bind(ev.chain_state(), root=(0, o0, s0))((0, o0, s0), len(searcher.nodes), 0)
    # every interleaving of starts and ends, temporal constraints or not
    haps = [graph.happening(n) for n in graph.nodes()]
    best = 0.0
    for perm in itertools.permutations(range(len(haps))):
        order = [haps[k] for k in perm]
        if problem.run(order, problem.init, ()).valid:
            best = max(best, evaluate_order(problem, model, order).p_success)
    assert best <= root <= best * (1 + 1e-6)


@settings(max_examples=100)
@given(search_cases())
def test_the_default_bound_is_never_below_any_completion_on_random_problems(case):
    from olisipo_pgm.bounds import GoalBound

    problem, model, graph, state, executing = case

    def factory(*a):
        return MinBound(GoalBound(*a), LayerPriceBound(*a, activate_after=1))

    _, pairs = _walk_bound(problem, model, graph, factory, state, executing)
    for bound, value in pairs:
        assert bound >= value * (1 - 1e-12), (bound, value)


def test_placement_values_are_the_evaluators_values(tmp_path):
    """A machine's placements, valued alone, times the others' = the evaluator on the whole order."""
    problem, model, graph = _factory(tmp_path, "sf", 3, 4)
    searcher = PGen(problem, model, graph)
    cm = searcher.cm
    order = ["start (go_maintain_machine m2)", "start (go_maintain_machine m1)", "end (go_maintain_machine m2)",
             "start (go_maintain_machine m3)", "end (go_maintain_machine m1)", "end (go_maintain_machine m3)"]
    pos = {str(h): k for k, h in enumerate(searcher.happenings)}
    layer_of = {pos[h]: i + 1 for i, h in enumerate(order)}
    total = 0.0
    beliefs = {f: (1.0 if f in problem.init else 0.0) for f in problem.facts}
    for nodes, facts in searcher.structure.groups(0):
        ks = sorted((k for k in range(len(searcher.nodes)) if nodes >> k & 1), key=lambda k: layer_of[k])
        fs = [f for f in range(len(problem.facts)) if facts >> f & 1]
        table = dict(placement_values(cm, searcher.bound.bounds[1].compiled, ks, beliefs, (), fs, 1, len(order)))
        total += table[tuple(layer_of[k] for k in ks)]
    want = evaluate_order(problem, model, [problem.happening(h) for h in order]).p_success
    assert math.isclose(math.exp(total), want, rel_tol=1e-12)


@pytest.mark.parametrize("kind,machines,seed", [("sf", 4, 1), ("af", 4, 2)])
def test_the_beam_and_the_moves_return_valid_orders_worth_what_they_say(tmp_path, kind, machines, seed):
    problem, model, graph = _factory(tmp_path, kind, machines, seed)
    searcher = PGen(problem, model, graph)
    ev = IncrementalEvaluator(problem, model)
    s0, o0 = searcher._start_masks(problem.init, frozenset())
    stn = IncrementalSTN(graph)
    factor = searcher.bound.bind(ev.chain_state(), root=(0, o0, s0))
    best = exhaustive_search(problem, model, graph).p_success
    for width in (1, 4, 32):
        got = beam_order(searcher, ev, stn, s0, o0, factor, 0.0, None, width)
        assert got is not None and len(stn) == 0 and ev.layer == 0
        ps, pa, nodes = got
        order = [searcher.happenings[k] for k in nodes]
        assert problem.run(order, problem.init, ()).valid
        assert is_consistent(graph, [searcher.node_ids[k] for k in nodes])
        assert math.isclose(evaluate_order(problem, model, order).p_success, ps, rel_tol=1e-12)
        assert ps <= best * (1 + 1e-12)
        moved = move_improve(searcher, ev, stn, s0, o0, got, None)
        assert moved[0] >= ps and len(stn) == 0 and ev.layer == 0
        order = [searcher.happenings[k] for k in moved[2]]
        assert problem.run(order, problem.init, ()).valid
        assert math.isclose(evaluate_order(problem, model, order).p_success, moved[0], rel_tol=1e-12)


@pytest.mark.slow   # 200 examples take 14 s on CI; the dominance pruning's other properties run in the fast tier
@settings(max_examples=200)
@given(search_cases(), st.data())
def test_equal_future_projections_admit_the_same_futures(case, data):
    """Two orders of the same used nodes whose future projections agree: the same completions are consistent."""
    problem, model, graph, state, executing = case
    nodes = list(graph.nodes())
    if len(nodes) < 2:
        return
    used = data.draw(st.lists(st.sampled_from(nodes), unique=True, min_size=1, max_size=min(4, len(nodes))))
    other = data.draw(st.permutations(used))
    later = [n for n in nodes if n not in used]
    projections = []
    for prefix in (used, other):
        stn = IncrementalSTN(graph)
        if not all(stn.push(n) for n in prefix):
            return
        projections.append(stn.future_projection(set(later)))
    if projections[0] != projections[1]:
        return
    for rest in itertools.permutations(later):
        assert is_consistent(graph, [*used, *rest]) == is_consistent(graph, [*other, *rest]), (used, other, rest)


_FOLD_DOMAIN = """
(define (domain fold)
(:requirements :strips)
(:predicates (g) (c) (h))
(:action x :parameters () :precondition (c) :effect (g))
(:action z :parameters () :precondition () :effect (and (g) (h)))
)
"""


def test_fact_classes_fold_only_goal_facts_nothing_left_reads_or_sets(tmp_path):
    """After x: g is a goal fact z may still set (live: its belief now may not be its last word), c is
    read by nothing left and is no goal (irrelevant); after x and z, g is folded (it only drifts)."""
    (tmp_path / "d.pddl").write_text(_FOLD_DOMAIN)
    (tmp_path / "p.pddl").write_text("(define (problem fold) (:domain fold) (:init (c)) (:goal (and (g) (h))))")
    problem = load_problem(tmp_path / "d.pddl", tmp_path / "p.pddl")
    from olisipo_pgm.model import ProbabilityModel

    plan = parse_plan_text("0: (x)\n1: (z)\n", problem, "fold.plan")
    searcher = PGen(problem, ProbabilityModel.default(problem), relax(build_plan_graph(problem, plan)))
    idx, pos = problem.fact_index, {str(h): k for k, h in enumerate(searcher.happenings)}
    x, z = 1 << pos["(x)"], 1 << pos["(z)"]
    live, folded = searcher.fact_classes(x)
    assert live == 1 << idx["(g)"] and folded == 0
    live, folded = searcher.fact_classes(x | z)
    assert live == 0 and folded == (1 << idx["(g)"]) | (1 << idx["(h)"])
