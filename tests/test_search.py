"""PGen: branch and bound against exhaustive enumeration, budgets, and the rules of docs/MODEL.md section 5."""

from __future__ import annotations

import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from olisipo_pgm.data import bundled, expand_names
from olisipo_pgm.evaluator import evaluate_order
from olisipo_pgm.model import ProbabilityModel, belief_from_state, load_model
from olisipo_pgm.partial_order import build_plan_graph, is_consistent, relax
from olisipo_pgm.planning import PlanStep, TimedPlan, parse_plan_text
from olisipo_pgm.pddl import Happening
from olisipo_pgm.search import PGen, SearchResult, enumerate_orders, exhaustive_search, pgen

from strategies import models, problems

CONFIGS = expand_names(["sf3/p*", "af3/p*"], with_model=True)

SF3_PLAN = """
0.0: (go_maintain_machine m1) [1.0]
0.0: (go_maintain_machine m2) [1.0]
0.0: (go_maintain_machine m3) [1.0]
"""
AF3_PLAN = """
0.0: (maintain_machine m1) [1.0]
1.01: (go_to_machine m1 m2) [1.0]
2.02: (maintain_machine m2) [1.0]
3.03: (go_to_machine m2 m3) [1.0]
4.04: (maintain_machine m3) [1.0]
"""


@pytest.fixture(scope="module")
def factory_graphs(load_bundled):
    """Π^f of the planner's plan for sf3 and af3 (the bundled planner, as the benchmark uses)."""
    from olisipo_pgm.planning import make_planner

    out = {}
    for dom in ("sf3", "af3"):
        p = load_bundled(dom)
        out[dom] = (p, relax(build_plan_graph(p, make_planner("tamer").plan(p))))
    return out


def assert_valid(result: SearchResult, problem, model, graph, state=None, executing=()):
    """The order is a valid candidate and its claimed values are its values."""
    s0 = problem.init if state is None else frozenset(state)
    assert len(set(result.nodes)) == len(result.nodes)
    assert tuple(graph.happening(n) for n in result.nodes) == result.order
    assert problem.run(result.order, s0, executing).valid
    assert is_consistent(graph, result.nodes)
    e = evaluate_order(problem, model, result.order, belief=belief_from_state(s0, problem.facts),
                       executing=executing)
    assert math.isclose(e.p_success, result.p_success, rel_tol=1e-9, abs_tol=1e-15)
    assert math.isclose(e.p_actions, result.p_actions, rel_tol=1e-9, abs_tol=1e-15)
    assert 0.0 < result.p_success <= result.p_actions <= 1.0


@pytest.mark.parametrize("name", CONFIGS)
def test_branch_and_bound_equals_exhaustive_on_the_paper_configurations(name, factory_graphs):
    b = bundled(name)
    problem, graph = factory_graphs[name.split("/")[0]]
    model = load_model(b.model, problem)
    best = exhaustive_search(problem, model, graph)
    got = pgen(problem, model, graph)
    assert got.found and got.optimal
    assert math.isclose(got.p_success, best.p_success, rel_tol=1e-9)
    assert_valid(got, problem, model, graph)
    # no order of Π^f does better than what B&B returns: the bound pruned nothing better
    belief = belief_from_state(problem.init, problem.facts)
    for nodes in enumerate_orders(problem, graph):
        e = evaluate_order(problem, model, [graph.happening(n) for n in nodes], belief=belief)
        assert e.p_success <= got.p_success * (1 + 1e-9)
    nt = PGen(problem, model, graph).search(transpositions=False)
    assert math.isclose(nt.p_success, got.p_success, rel_tol=1e-9)
    assert nt.stats.transpositions == 0


@pytest.mark.parametrize("name", ["sf3/p1", "sf3/p6", "af3/p3"])
def test_fixed_plans_from_intermediate_states(name, load_bundled):
    b = bundled(name)
    problem = load_bundled(name.split("/")[0])
    model = load_model(b.model, problem)
    graph = relax(build_plan_graph(problem, parse_plan_text(SF3_PLAN if name.startswith("sf") else AF3_PLAN,
                                                            problem)))
    searcher = PGen(problem, model, graph)
    if name.startswith("sf"):
        cases = [(problem.init, ()),
                 (problem.init | {"(machine_is_maintained m2)"}, ("(go_maintain_machine m1)",)),
                 (frozenset({"(machine_is_working m1)", "(machine_is_working m3)"}), ()),   # m2 broke
                 (problem.init | {"(machine_is_maintained m1)", "(machine_is_maintained m2)",
                                  "(machine_is_maintained m3)"}, ())]
    else:
        cases = [(frozenset({"(robot_at m2)", "(machine_is_working m1)", "(machine_is_working m2)",
                             "(machine_is_working m3)", "(machine_is_maintained m1)"}), ()),
                 (frozenset({"(machine_is_working m1)", "(machine_is_working m2)", "(machine_is_working m3)",
                             "(machine_is_maintained m1)"}), ("(go_to_machine m1 m2)",)),
                 (frozenset({"(robot_at m3)", "(machine_is_working m1)", "(machine_is_working m2)",
                             "(machine_is_working m3)"}), ())]
    for state, executing in cases:
        best = exhaustive_search(problem, model, graph, state, executing)
        got = searcher.search(state, executing)
        assert got.optimal
        assert got.found == best.found
        if best.found:
            assert math.isclose(got.p_success, best.p_success, rel_tol=1e-9)
            assert_valid(got, problem, model, graph, state, executing)


def test_goal_already_holding_gives_the_empty_order(sf3):
    model = ProbabilityModel.default(sf3)
    graph = relax(build_plan_graph(sf3, parse_plan_text(SF3_PLAN, sf3)))
    done = sf3.init | {f"(machine_is_maintained m{i})" for i in (1, 2, 3)}
    r = pgen(sf3, model, graph, done)
    assert r.found and r.order == () and r.p_success == 1.0 and r.optimal


def test_search_from_init_keeps_the_model_layer0_belief_and_agrees_with_evaluate(sf3):
    """Issue 9's wrong number: without an observed state, PGen's value of Γ is evaluate_order's."""
    import dataclasses
    from types import MappingProxyType

    base = load_model(bundled("sf3/p1").model, sf3)
    model = dataclasses.replace(base, initial=MappingProxyType({"(machine_is_working m1)": 0.9,
                                                                "(machine_is_maintained m2)": 0.3}))
    graph = relax(build_plan_graph(sf3, parse_plan_text(SF3_PLAN, sf3)))
    got = pgen(sf3, model, graph)
    assert got.found and got.optimal
    want = evaluate_order(sf3, model, got.order)   # the model's belief, as ``olisipo evaluate`` uses it
    assert (got.p_success, got.p_actions) == (want.p_success, want.p_actions)
    # an observed state is certain: the same facts observed give another, larger value
    observed = pgen(sf3, model, graph, sf3.init)
    assert observed.p_success > got.p_success
    assert math.isclose(exhaustive_search(sf3, model, graph).p_success, got.p_success, rel_tol=1e-12)


def test_nothing_found(sf3):
    model = ProbabilityModel.default(sf3)
    graph = relax(build_plan_graph(sf3, parse_plan_text(SF3_PLAN, sf3)))
    r = pgen(sf3, model, graph, {"(machine_is_working m1)", "(machine_is_working m2)"})   # m3 broke
    assert not r.found and r.order == () and r.nodes == () and r.p_success == 0.0 and r.optimal
    assert r.stats.pruned_inapplicable + r.stats.pruned_bound > 0
    assert r.to_json()["found"] is False


def test_executing_start_is_excluded_and_end_only_while_open(sf3):
    model = ProbabilityModel.default(sf3)
    graph = relax(build_plan_graph(sf3, parse_plan_text(SF3_PLAN, sf3)))
    r = pgen(sf3, model, graph, sf3.init, ["(go_maintain_machine m1)"])
    starts = [str(h) for h in r.order if h.is_start]
    assert "start (go_maintain_machine m1)" not in starts
    assert r.found and [str(h) for h in r.order].count("end (go_maintain_machine m1)") == 1
    # an end of a non-executing action never comes before its start
    for h in r.order:
        if h.is_end and h.action != "(go_maintain_machine m1)":
            assert r.order.index(Happening.parse(f"start {h.action}")) < r.order.index(h)


def test_temporal_bounds_are_checked_not_only_the_order(sf3):
    # m1's maintenance takes 1; m2's starts 0.5 after m1's start and an interference-free
    # plan lets them overlap.  A hand-made graph edge "end m1 at most 0.2 after start m2"
    # forbids starting m2 after m1's end even though no edge is reversed.
    model = ProbabilityModel.default(sf3)
    plan = parse_plan_text("0.0: (go_maintain_machine m1) [1.0]\n0.5: (go_maintain_machine m2) [1.0]\n"
                           "0.5: (go_maintain_machine m3) [1.0]", sf3)
    g = relax(build_plan_graph(sf3, plan))
    start2 = g.nodes_of(Happening.parse("start (go_maintain_machine m2)"))[0]
    end1 = g.nodes_of(Happening.parse("end (go_maintain_machine m1)"))[0]
    g.graph.add_edge(start2, end1, key="interference", kind="interference", lower=0.0, upper=0.6,
                     strict=True, facts=())
    r = pgen(sf3, model, g)
    assert r.found
    assert r.nodes.index(start2) < r.nodes.index(end1)
    orders = list(enumerate_orders(sf3, g))
    assert orders and all(o.index(start2) < o.index(end1) for o in orders)
    assert all(is_consistent(g, o) for o in orders)


def test_hints_and_budget(factory_graphs):
    problem, graph = factory_graphs["sf3"]
    model = load_model(bundled("sf3/p1").model, problem)
    full = pgen(problem, model, graph)
    cut = pgen(problem, model, graph, max_nodes=2)
    assert not cut.optimal
    # the plan's own order is the first incumbent, so even a tiny budget returns a valid order
    assert cut.found
    assert_valid(cut, problem, model, graph)
    assert cut.p_success <= full.p_success * (1 + 1e-12)
    # hinting the optimum: the search proves it and returns an order as good
    hinted = pgen(problem, model, graph, hints=[full.nodes])
    assert math.isclose(hinted.p_success, full.p_success, rel_tol=1e-12) and hinted.optimal
    assert hinted.stats.expanded <= full.stats.expanded
    # invalid hints are ignored
    bad = pgen(problem, model, graph, hints=[(2, 1), (99,), (1, 1)])
    assert math.isclose(bad.p_success, full.p_success, rel_tol=1e-12)
    timed = pgen(problem, model, graph, budget=0.0)
    assert timed.found  # the plan's order, at least


# ------------------------------------------------------------------------------------------------
# Random small problems
# ------------------------------------------------------------------------------------------------


@st.composite
def search_cases(draw):
    problem = draw(problems(max_facts=4, max_durative=2, max_instant=2))
    model = draw(models(problem))
    names = sorted(problem.actions)
    steps = []
    for _ in range(draw(st.integers(1, 4))):
        a = draw(st.sampled_from(names))
        act = problem.actions[a]
        t = draw(st.sampled_from([0.0, 0.5, 1.0, 1.5, 2.0, 3.0]))
        steps.append(PlanStep(t, a, act.duration[0] if act.durative else None))
    graph = build_plan_graph(problem, TimedPlan(tuple(steps), "hypothesis"))
    if draw(st.booleans()):
        graph = relax(graph)
    state = frozenset(draw(st.lists(st.sampled_from(problem.facts), unique=True)))
    durative = sorted(a for a in names if problem.actions[a].durative)
    executing = tuple(draw(st.lists(st.sampled_from(durative), unique=True, max_size=1))) if durative else ()
    return problem, model, graph, state, executing


@settings(max_examples=80)
@given(search_cases())
def test_branch_and_bound_equals_exhaustive_on_random_problems(case):
    problem, model, graph, state, executing = case
    best = exhaustive_search(problem, model, graph, state, executing)
    got = pgen(problem, model, graph, state, executing)
    assert got.optimal
    assert got.found == best.found
    if best.found:
        assert math.isclose(got.p_success, best.p_success, rel_tol=1e-9, abs_tol=1e-300)
        assert_valid(got, problem, model, graph, state, executing)
    else:
        assert got.p_success == 0.0 and got.order == ()
    nt = PGen(problem, model, graph).search(state, executing, transpositions=False, hints=())
    assert math.isclose(nt.p_success, got.p_success, rel_tol=1e-9, abs_tol=1e-300)


@settings(max_examples=40)
@given(search_cases(), st.integers(1, 6))
def test_budgeted_answers_are_valid(case, nodes):
    problem, model, graph, state, executing = case
    best = exhaustive_search(problem, model, graph, state, executing)
    got = pgen(problem, model, graph, state, executing, max_nodes=nodes)
    if got.found:
        assert_valid(got, problem, model, graph, state, executing)
        assert got.p_success <= best.p_success * (1 + 1e-9)
    # the anytime bound is a bound on the optimum
    assert got.p_bound >= best.p_success * (1 - 1e-9)
    if got.optimal:
        assert math.isclose(got.p_success, best.p_success, rel_tol=1e-9, abs_tol=1e-300)


# ------------------------------------------------------------------------------------------------
# The greedy, locally improved incumbent (issue 12): a strict lower bound that changes no result
# ------------------------------------------------------------------------------------------------


def assert_same_result(a: SearchResult, b: SearchResult) -> None:
    """The same order and values, bit for bit (what the committed reproduction relies on)."""
    assert (a.nodes, a.p_success, a.p_actions, a.optimal, a.p_bound) == (
        b.nodes, b.p_success, b.p_actions, b.optimal, b.p_bound)


@st.composite
def larger_search_cases(draw):
    """Like :func:`search_cases` with plans of up to 6 steps (no enumeration: results are compared)."""
    problem = draw(problems(max_facts=5, max_durative=3, max_instant=2))
    model = draw(models(problem))
    names = sorted(problem.actions)
    steps = []
    for _ in range(draw(st.integers(1, 6))):
        a = draw(st.sampled_from(names))
        act = problem.actions[a]
        t = draw(st.sampled_from([0.0, 0.5, 1.0, 1.5, 2.0, 3.0]))
        steps.append(PlanStep(t, a, act.duration[0] if act.durative else None))
    graph = relax(build_plan_graph(problem, TimedPlan(tuple(steps), "hypothesis")))
    state = frozenset(draw(st.lists(st.sampled_from(problem.facts), unique=True)))
    return problem, model, graph, state, ()


@settings(max_examples=80)
@given(search_cases())
def test_with_the_incumbent_branch_and_bound_still_equals_exhaustive(case):
    problem, model, graph, state, executing = case
    best = exhaustive_search(problem, model, graph, state, executing)
    searcher = PGen(problem, model, graph)
    for hints, after in ((None, 1), ((), 1), (None, 3), ((), 2)):
        with_inc = searcher.search(state, executing, hints=hints, incumbent=True, incumbent_after=after)
        without = searcher.search(state, executing, hints=hints, incumbent=False)
        assert_same_result(with_inc, without)
        assert with_inc.optimal and with_inc.found == best.found
        if best.found:
            assert math.isclose(with_inc.p_success, best.p_success, rel_tol=1e-9, abs_tol=1e-300)
            assert_valid(with_inc, problem, model, graph, state, executing)
        # the incumbent is a valid order's value: never above the optimum
        assert with_inc.stats.incumbent <= best.p_success * (1 + 1e-12)


@settings(max_examples=60, deadline=None)
@given(larger_search_cases(), st.booleans(), st.integers(1, 12))
def test_the_incumbent_changes_no_completed_result(case, transpositions, after):
    problem, model, graph, state, executing = case
    searcher = PGen(problem, model, graph)
    plain = searcher.search(state, executing, transpositions=transpositions, incumbent=False)
    fresh = PGen(problem, model, graph).search(state, executing, transpositions=transpositions, incumbent=True,
                                               incumbent_after=after)
    again = searcher.search(state, executing, transpositions=transpositions, incumbent=True, incumbent_after=after)
    # the plan's own order reversed and rotated as floors: strict lower bounds too
    nodes = graph.nodes()
    floored = searcher.search(state, executing, transpositions=transpositions, incumbent_after=after,
                              floors=[nodes[::-1], nodes[1:] + nodes[:1], nodes])
    assert_same_result(plain, fresh)
    assert_same_result(plain, again)
    assert_same_result(plain, floored)


@settings(max_examples=40)
@given(search_cases(), st.integers(1, 6))
def test_budgeted_answers_with_the_incumbent_are_valid_and_bounded(case, nodes):
    problem, model, graph, state, executing = case
    best = exhaustive_search(problem, model, graph, state, executing)
    got = pgen(problem, model, graph, state, executing, max_nodes=nodes, hints=())
    if got.found:
        assert_valid(got, problem, model, graph, state, executing)
        assert got.p_success <= best.p_success * (1 + 1e-9)
        # the answer is at least the incumbent's value
        assert got.p_success >= got.stats.incumbent
    assert got.p_bound >= best.p_success * (1 - 1e-9)


@pytest.mark.parametrize("name", ["sf3/p1", "af3/p4"])
def test_the_incumbent_changes_no_result_on_the_paper_configurations(name, factory_graphs):
    problem, graph = factory_graphs[name.split("/")[0]]
    model = load_model(bundled(name).model, problem)
    searcher = PGen(problem, model, graph)
    nodes = graph.nodes()
    # from :init and from the states after each prefix of the plan's own order
    for cut in range(len(nodes)):
        run = problem.run(tuple(graph.happening(n) for n in nodes[:cut]), require_goal=False)
        if not run.valid:
            break
        state, executing = run.state, run.executing
        a = searcher.search(state, executing, incumbent=True, incumbent_after=1)
        b = searcher.search(state, executing, incumbent=False)
        c = searcher.search(state, executing, incumbent_after=5, floors=[nodes, nodes[cut:]])
        assert_same_result(a, b)
        assert_same_result(c, b)


def test_the_incumbent_is_returned_when_the_budget_ends_the_search_first(factory_graphs):
    problem, graph = factory_graphs["af3"]
    model = load_model(bundled("af3/p4").model, problem)
    full = PGen(problem, model, graph).search()
    # no hints and one node: the branch and bound records nothing, the greedy order is the answer
    got = PGen(problem, model, graph).search(hints=(), max_nodes=1)
    assert not got.optimal and got.found
    assert got.p_success == got.stats.incumbent > 0.0
    assert_valid(got, problem, model, graph)
    assert got.p_success <= full.p_success and got.p_bound >= full.p_success
    assert got.stats.first_solution is not None and got.stats.first_solution <= got.stats.seconds


# ------------------------------------------------------------------------------------------------
# The command line
# ------------------------------------------------------------------------------------------------


def test_cli_search_json(capsys, tmp_path):
    import json

    from olisipo_pgm.cli import main

    assert main(["search", "sf3/p1", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) >= {"order", "p_success", "p_actions", "optimal", "stats"}
    assert len(out["order"]) == 6 and out["optimal"] is True and 0 < out["p_success"] <= out["p_actions"]
    assert out["stats"]["expanded"] > 0
    state = tmp_path / "state.json"
    state.write_text('["(machine_is_working m1)", "(machine_is_working m2)", "(machine_is_working m3)",'
                     ' "(machine_is_maintained m2)"]')
    assert main(["search", "sf3/p1", "--state", str(state), "--executing", "(go_maintain_machine m1)",
                 "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert "start (go_maintain_machine m1)" not in out["order"]
    assert out["order"].count("end (go_maintain_machine m1)") == 1
    assert not any("m2" in h for h in out["order"])   # m2 is maintained already
    assert main(["search", "sf3", "--model", "sf3/p1", "--exhaustive", "--json"]) == 0
    ex = json.loads(capsys.readouterr().out)
    assert math.isclose(ex["p_success"], 0.1575428921068853, rel_tol=1e-9)


def test_cli_search_text_and_errors(capsys, tmp_path):
    from olisipo_pgm.cli import main

    assert main(["search", "af3/p3", "--max-nodes", "3"]) == 0
    text = capsys.readouterr().out
    assert "Γ from :init: 10 happenings" in text and "not proven optimal" in text
    broken = tmp_path / "broken.yaml"
    broken.write_text("- (machine_is_working m1)\n")   # m2 and m3 broke
    assert main(["search", "sf3/p1", "--state", str(broken)]) == 1
    assert "no order of Π^f reaches the goal" in capsys.readouterr().out
    bad = tmp_path / "bad.yaml"
    bad.write_text("- (robot_at nowhere)\n")
    assert main(["search", "sf3/p1", "--state", str(bad)]) == 2
    assert str(bad) in capsys.readouterr().err
    notalist = tmp_path / "map.yaml"
    notalist.write_text("a: 1\n")
    assert main(["search", "sf3/p1", "--state", str(notalist)]) == 2
    assert "expected a list of facts" in capsys.readouterr().err
    assert main(["search", "sf3/p1", "--executing", "(nothing m1)"]) == 2
    assert "--executing" in capsys.readouterr().err


# ------------------------------------------------------------------------------------------------
# Below the smallest float: the search in log space (docs/MODEL.md section 9)
# ------------------------------------------------------------------------------------------------

from dataclasses import replace as _replace  # noqa: E402
from types import MappingProxyType  # noqa: E402

from olisipo_pgm.generator import ModelRanges, factory_domain, factory_problem, write_factory  # noqa: E402


def _tiny(model: ProbabilityModel, problem, factor: float) -> ProbabilityModel:
    return _replace(model, successes=MappingProxyType({a: model.success(a) * factor for a in problem.actions}))


def _log_pass(problem, model, graph, state, executing):
    """PGen's pass in log space, forced (the search engages it only on underflow)."""
    import time

    from olisipo_pgm.search import SearchOptions, _Counters, _Search

    return _Search(PGen(problem, model, graph), state, executing, SearchOptions(), time.perf_counter(),
                   _Counters(), log_space=True).run()


def test_two_orders_below_the_smallest_float_are_told_apart(tmp_path):
    """Both orders' plain P(A ∩ G) are 0.0; their logs differ, and PGen returns the better one."""
    from olisipo_pgm.pddl import load_problem

    (tmp_path / "d.pddl").write_text(factory_domain("sf"))
    (tmp_path / "p.pddl").write_text(factory_problem("sf", 2))
    problem = load_problem(tmp_path / "d.pddl", tmp_path / "p.pddl")
    w1, w2 = "(machine_is_working m1)", "(machine_is_working m2)"
    model = ProbabilityModel(successes={a: 1e-170 for a in problem.actions},
                             effects={(a, f): 0.9 for a, act in problem.actions.items()
                                      for f in (lit.fact for lit in act.end_effects)},
                             appears={}, disappears={w1: 0.3, w2: 0.01}, init=problem.init, source="<test>")
    plan = parse_plan_text("0.0: (go_maintain_machine m1) [1.0]\n1.01: (go_maintain_machine m2) [1.0]\n",
                           problem, "sf2.plan")
    graph = relax(build_plan_graph(problem, plan))
    orders = {}
    for first, second in (("m1", "m2"), ("m2", "m1")):
        order = [Happening.parse(f"{k} (go_maintain_machine {m})") for m in (first, second) for k in ("start", "end")]
        orders[first] = e = evaluate_order(problem, model, order)
        assert e.p_success == 0.0 and e.log10_p_success > -700   # plain: 0.0; in fact about 10^-341
    assert orders["m1"].log10_p_success > orders["m2"].log10_p_success + 0.1
    got = PGen(problem, model, graph).search()
    best = exhaustive_search(problem, model, graph)
    assert got.found and got.optimal and got.p_success == 0.0
    assert got.log10_p_success >= orders["m1"].log10_p_success
    assert math.isclose(got.log10_p_success, best.log10_p_success, rel_tol=0, abs_tol=1e-9)
    assert problem.run(got.order).valid
    e = evaluate_order(problem, model, got.order)
    assert got.log10_p_success == e.log10_p_success and got.log10_p_actions == e.log10_p_actions
    out = got.to_json()
    assert out["p_success"] is None and out["log10_p_success"] == got.log10_p_success and out["found"]


@settings(max_examples=60)
@given(search_cases())
def test_the_log_space_pass_is_the_plain_search_where_floats_suffice(case):
    problem, model, graph, state, executing = case
    plain = pgen(problem, model, graph, state, executing)
    logs = _log_pass(problem, model, graph, state, executing)
    assert plain.log10_p_success is None           # nothing fell below the smallest float
    assert logs.found == plain.found and logs.optimal
    assert math.isclose(logs.p_success, plain.p_success, rel_tol=1e-12, abs_tol=0.0)
    if logs.nodes == plain.nodes:
        assert (logs.p_success, logs.p_actions) == (plain.p_success, plain.p_actions)   # bit for bit


@settings(max_examples=60)
@given(search_cases(), st.sampled_from([1e-120, 1e-300]))
def test_branch_and_bound_equals_exhaustive_below_the_smallest_float(case, factor):
    problem, model, graph, state, executing = case
    model = _tiny(model, problem, factor)
    best = exhaustive_search(problem, model, graph, state, executing)
    got = pgen(problem, model, graph, state, executing)
    assert got.optimal and got.found == best.found
    if best.found:
        lb = best.log10_p_success if best.log10_p_success is not None else math.log10(best.p_success)
        lg = got.log10_p_success if got.log10_p_success is not None else math.log10(got.p_success)
        assert math.isclose(lg, lb, rel_tol=1e-12, abs_tol=1e-9)
        assert problem.run(got.order, state, executing).valid and is_consistent(graph, got.nodes)


@pytest.mark.slow   # 7 s: a search at a size the fast tier's small CLI searches do not reach
def test_cli_search_returns_an_order_on_a_160_happening_factory(tmp_path, capsys):
    """SF with 80 machines, spontaneous losses and no gains: every order's P(A ∩ G) is below 1e-308."""
    import json

    from olisipo_pgm.cli import main

    g = write_factory(tmp_path, "sf", 80, seed=0, ranges=ModelRanges(appear=(0.0, 0.0), disappear=(0.05, 0.1)))
    plan = tmp_path / "plan.plan"
    plan.write_text("".join(f"{i * 1.01:.2f}: (go_maintain_machine m{i + 1}) [1.0]\n" for i in range(80)))
    args = ["search", str(g.domain), str(g.problem), "--plan", str(plan), "--model", str(g.models[0]),
            "--budget", "2"]
    assert main([*args, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["found"] and len(out["order"]) == 160
    assert out["p_success"] is None and -600 < out["log10_p_success"] < -308
    assert main(args) == 0
    text = capsys.readouterr().out
    assert "Γ from :init: 160 happenings, P(A ∩ G) = 10^-" in text and "log space" in text


def test_floors_change_no_result_among_exactly_tied_orders(factory_graphs):
    """Powers of two and no drift: many orders tie exactly, and the search must still return its own.

    The greedy order often reaches the optimum by another path than the depth-first search's first
    one; only a strict lower bound (nextafter) lets the search record its own order at that value.
    """
    import itertools
    from dataclasses import replace
    from types import MappingProxyType

    problem, graph = factory_graphs["sf3"]
    default = ProbabilityModel.default(problem)
    acts = sorted(problem.actions)
    differ = 0
    for vals in itertools.product((1.0, 0.5, 0.25), repeat=len(acts)):
        model = replace(default, successes=MappingProxyType(dict(zip(acts, vals))))
        searcher = PGen(problem, model, graph)
        plain = searcher.search(hints=(), incumbent=False)
        lifted = PGen(problem, model, graph).search(hints=(), incumbent=True, incumbent_after=1)
        floored = searcher.search(hints=(), incumbent=False, incumbent_after=1, floors=[graph.nodes()])
        assert_same_result(plain, lifted)
        assert_same_result(plain, floored)
        differ += tuple(graph.nodes()) != plain.nodes
    assert differ   # the plan's own order (a floor above) is not always the search's answer


def _tiny_chain(tmp_path, successes, effects=0.9, disappears=None):
    """sf with 3 machines, one plan m1, m2, m3, and every start's success ``successes``."""
    from olisipo_pgm.pddl import load_problem

    (tmp_path / "d.pddl").write_text(factory_domain("sf"))
    (tmp_path / "p.pddl").write_text(factory_problem("sf", 3))
    problem = load_problem(tmp_path / "d.pddl", tmp_path / "p.pddl")
    working = [f"(machine_is_working m{i})" for i in (1, 2, 3)]
    model = ProbabilityModel(
        successes={a: successes for a in problem.actions},
        effects={(a, f): effects for a, act in problem.actions.items() for f in (lit.fact for lit in act.end_effects)},
        appears={}, disappears=dict(zip(working, disappears or (0.0, 0.0, 0.0))), init=problem.init, source="<t>")
    plan = parse_plan_text("0.0: (go_maintain_machine m1) [1.0]\n1.01: (go_maintain_machine m2) [1.0]\n"
                           "2.02: (go_maintain_machine m3) [1.0]\n", problem, "p.plan")
    return problem, model, relax(build_plan_graph(problem, plan))


@pytest.mark.parametrize("successes, effects, disappears", [
    (1e-50, 1e-70, None),              # P(A ∩ G)'s plain product is exactly 0 at the solution
    (1e-150, 0.9, (0.3, 0.01, 0.1)),   # P(A) · success and the goal bound underflow while pruning
    (1e-200, 0.9, (0.3, 0.01, 0.1)),   # and the goal bound's own product underflows in the log pass
])
def test_underflow_in_a_product_the_evaluator_does_not_hold_is_caught(tmp_path, successes, effects, disappears):
    """Found by review: products outside the evaluator (the solution's goal, the bounds) underflowed to 0.

    Each 0 was taken for a true 0: the search reported no order, or a worse one as proven optimal.
    """
    problem, model, graph = _tiny_chain(tmp_path, successes, effects, disappears)
    best = exhaustive_search(problem, model, graph)
    assert best.found and best.log10_p_success is not None
    for hints in (None, ()):
        got = PGen(problem, model, graph).search(hints=hints)
        assert got.found and got.optimal
        assert got.log10_p_success == pytest.approx(best.log10_p_success, abs=1e-9)
        assert got.log10_p_bound >= best.log10_p_success - 1e-9


def test_a_budgeted_search_pauses_the_cyclic_collector_and_restores_it(factory_graphs):
    """A collection can pause for a tenth of a second: a budget in seconds keeps it for after the call."""
    import gc

    problem, graph = factory_graphs["af3"]
    model = load_model(bundled("af3/p1").model, problem)
    seen = []

    class Probe(PGen):
        def _passes(self, *args):
            seen.append(gc.isenabled())
            return super()._passes(*args)

    searcher = Probe(problem, model, graph)
    assert gc.isenabled()
    searcher.search(budget=5.0)
    searcher.search()
    assert seen == [False, True] and gc.isenabled()
    gc.disable()
    try:
        searcher.search(budget=5.0)
        assert not gc.isenabled()   # left as the caller had it
    finally:
        gc.enable()
