"""The plan graph Π, its relaxation Π^f, the incremental STN and the DOT/JSON exports."""

from __future__ import annotations

import itertools
import json
import math
from fractions import Fraction
from pathlib import Path

import networkx as nx
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from strategies import problems

from olisipo_pgm.errors import InputError
from olisipo_pgm.partial_order import (EDGE_KINDS, IncrementalSTN, PlanGraph, build_plan_graph,
                                       graph_to_json, is_consistent, relax, to_dot)
from olisipo_pgm.pddl import Happening, HappeningKind, load_problem
from olisipo_pgm.planning import (PlanStep, TimedPlan, available_engines, lpg_binary, make_planner,
                                  parse_plan_text)

DATA = Path(__file__).parent / "data"


@pytest.fixture(scope="module")
def toy():
    return load_problem(DATA / "toy" / "domain.pddl", DATA / "toy" / "problem.pddl")


def edge_set(g: PlanGraph) -> set[tuple[int, int, str]]:
    return {(u, v, k) for u, v, k in g.graph.edges(keys=True)}


def facts_of(g: PlanGraph, u: int, v: int, kind: str) -> tuple[str, ...]:
    return g.graph.edges[u, v, kind]["facts"]


# -- hand-made plans whose graph is known ------------------------------------------------------------


def test_threat_undone_effect_and_over_all_support(toy):
    # 1 start add_p, 2 end add_p (+p), 3 start over_p (over all p), 4 end over_p, 5 start del_p (-p), 6 end
    plan = parse_plan_text("0: (add_p) [1]\n1.01: (over_p) [1]\n2.02: (del_p) [1]\n", toy)
    g = build_plan_graph(toy, plan)
    assert [str(g.happening(n)) for n in g.nodes()] == [
        "start (add_p)", "end (add_p)", "start (over_p)", "end (over_p)", "start (del_p)", "end (del_p)"]
    assert edge_set(g) == {
        (0, 1, "start"),
        (1, 2, "duration"), (3, 4, "duration"), (5, 6, "duration"),
        (2, 3, "causal"),          # over-all support: the start of over_p needs (p) from add_p's end
        (4, 5, "interference"),    # the threat: del_p deletes an over-all condition of over_p
        (2, 5, "interference"),    # del_p undoes add_p's effect
    }
    assert facts_of(g, 2, 3, "causal") == ("(p)",)
    assert facts_of(g, 4, 5, "interference") == ("(p)",)
    causal = g.graph.edges[2, 3, "causal"]
    assert (causal["lower"], causal["upper"], causal["strict"]) == (0.0, math.inf, True)
    dur = g.graph.edges[1, 2, "duration"]
    assert (dur["lower"], dur["upper"], dur["strict"]) == (1.0, 1.0, False)
    # node 3 loses its only incoming edge in Π^f and is tied to the plan start instead
    pf = relax(g)
    assert pf.relaxed and not g.relaxed
    assert edge_set(pf) == (edge_set(g) - {(2, 3, "causal")}) | {(0, 3, "start")}
    # relax does not touch Π
    assert (2, 3, "causal") in edge_set(g)


def test_supported_negative_condition(toy):
    # 1 start del_r (needs r), 2 end del_r (-r), 3 start needs_not_r (needs not r), 4 end
    plan = parse_plan_text("0: (del_r) [1]\n1.01: (needs_not_r) [1]\n", toy)
    g = build_plan_graph(toy, plan)
    assert edge_set(g) == {
        (0, 1, "start"),
        (1, 2, "duration"), (3, 4, "duration"),
        (1, 2, "interference"),    # del_r's end deletes its own start's condition (r)
        (2, 3, "causal"),          # the negative condition (not (r)) is established by a delete
    }
    assert facts_of(g, 2, 3, "causal") == ("(not (r))",)
    assert facts_of(g, 1, 2, "interference") == ("(r)",)


def test_latest_establisher_and_instantaneous_actions(toy):
    # (p) is added twice; use_p's precondition is linked to the latest add only
    plan = parse_plan_text("0: (add_p) [1]\n1.01: (add_p) [1]\n2.02: (use_p)\n", toy)
    g = build_plan_graph(toy, plan)
    assert [str(g.happening(n)) for n in g.nodes()] == [
        "start (add_p)", "end (add_p)", "start (add_p)", "end (add_p)", "(use_p)"]
    causal = {(u, v) for u, v, k in edge_set(g) if k == "causal"}
    assert causal == {(4, 5)}
    assert g.nodes_of(g.happening(1)) == (1, 3)
    # no incoming edge at all for the second start: tied to node 0
    assert (0, 3, "start") in edge_set(g)


def test_every_edge_of_every_kind_is_kept(af3):
    # the original kept one constraint per source node; here 4 -> 5, 4 -> 6, 4 -> 7 all stay,
    # and a causal and an interference edge may join the same pair
    plan = make_planner("tamer").plan(af3)
    g = build_plan_graph(af3, plan)
    happ = {n: str(g.happening(n)) for n in g.nodes()}
    arrive = next(n for n, h in happ.items() if h == "end (go_to_machine m1 m2)")
    targets = {v for u, v, k in edge_set(g) if u == arrive and k == "causal"}
    assert {happ[v] for v in targets} == {"start (maintain_machine m2)", "end (maintain_machine m2)",
                                         "start (go_to_machine m2 m3)"}
    leave = next(n for n, h in happ.items() if h == "start (go_to_machine m2 m3)")
    assert (arrive, leave, "causal") in edge_set(g) and (arrive, leave, "interference") in edge_set(g)


def test_sf3_graph(sf3):
    g = build_plan_graph(sf3, make_planner("tamer").plan(sf3))
    assert len(g) == 7 and g.count("duration") == 3
    assert g.count("causal") == 0 and g.count("interference") == 0
    assert g.time(0) == 0.0 and g.graph.nodes[0]["happening"] is None
    with pytest.raises(InputError):
        g.happening(0)


def test_af3_graph_has_all_kinds(af3):
    g = build_plan_graph(af3, make_planner("tamer").plan(af3))
    for kind in ("causal", "interference", "duration"):
        assert g.count(kind) > 0
    assert relax(g).count("causal") == 0
    # every edge goes forward in plan order, from node 0 or a happening
    assert all(u < v for u, v, _ in edge_set(g))
    assert nx.is_directed_acyclic_graph(g.graph)


# -- the STN -------------------------------------------------------------------------------------------


def test_plan_order_is_consistent(af3, sf3):
    for problem in (af3, sf3):
        g = build_plan_graph(problem, make_planner("tamer").plan(problem))
        assert is_consistent(g, g.nodes()) and is_consistent(relax(g), g.nodes())


def test_strict_bounds_are_exact_infinitesimals():
    # a -> b strict (0, inf), b -> c [0, 0], and c -> a [0, inf): needs t(a) < t(b) = t(c) <= ... <= t(a)
    g = nx.MultiDiGraph()
    g.add_node(0, happening=None, time=0.0)
    for n in (1, 2, 3):
        g.add_node(n, happening=None, time=0.0)
    g.add_edge(1, 2, key="interference", kind="interference", lower=0.0, upper=math.inf, strict=True, facts=())
    g.add_edge(2, 3, key="duration", kind="duration", lower=0.0, upper=0.0, strict=False, facts=())
    pg = PlanGraph(g)
    assert is_consistent(pg, [1, 2, 3])
    assert not is_consistent(pg, [2, 1])            # t(2) <= t(1) against t(1) < t(2)
    assert is_consistent(pg, [3, 2])                # t(3) <= t(2) with t(3) = t(2): fine, not strict
    g.add_edge(3, 1, key="causal", kind="causal", lower=0.0, upper=math.inf, strict=False, facts=())
    assert not is_consistent(pg, [1, 2, 3])         # the ε of 1 -> 2 closes a negative cycle
    g.edges[1, 2, "interference"]["strict"] = False
    assert is_consistent(PlanGraph(g), [1, 2, 3])   # all equal times are fine without ε


def test_duration_bounds_are_checked_not_only_the_order():
    # 1 -> 2 lasts exactly 1; 1 -> 3 at least 2 after; 3 -> 2 at least 0: 2 >= 3 >= 1 + 2 > 1 + 1
    g = nx.MultiDiGraph()
    for n in range(4):
        g.add_node(n, happening=None, time=0.0)
    g.add_edge(1, 2, key="duration", kind="duration", lower=1.0, upper=1.0, strict=False, facts=())
    g.add_edge(1, 3, key="duration", kind="duration", lower=2.0, upper=math.inf, strict=False, facts=())
    pg = PlanGraph(g)
    assert is_consistent(pg, [1, 3]) and is_consistent(pg, [1, 2])
    assert is_consistent(pg, [1, 2, 3])
    assert not is_consistent(pg, [1, 3, 2])  # the order puts 3 before 2: t(3) <= t(2) = t(1) + 1


def test_decimal_bounds_are_exact():
    # 0.1 + 0.2 == 0.3 exactly: a float sum would make this cycle 5.5e-17 negative
    g = nx.MultiDiGraph()
    for n in range(4):
        g.add_node(n, happening=None, time=0.0)
    g.add_edge(1, 2, key="duration", kind="duration", lower=0.1, upper=0.1, strict=False, facts=())
    g.add_edge(2, 3, key="duration", kind="duration", lower=0.2, upper=0.2, strict=False, facts=())
    g.add_edge(1, 3, key="interference", kind="interference", lower=0.3, upper=0.3, strict=False, facts=())
    assert is_consistent(PlanGraph(g), [1, 2, 3])
    g.edges[1, 3, "interference"]["strict"] = True
    assert not is_consistent(PlanGraph(g), [1, 2, 3])


def test_edges_outside_the_prefix_are_ignored(af3):
    g = build_plan_graph(af3, make_planner("tamer").plan(af3))
    last = g.nodes()[-1]
    # the last end alone: its duration edge's start is not in the prefix
    assert is_consistent(g, [last])
    assert not is_consistent(g, [last, last - 1])


def test_push_pop_restore(af3):
    g = relax(build_plan_graph(af3, make_planner("tamer").plan(af3)))
    nodes = g.nodes()
    stn = IncrementalSTN(g)
    assert stn.push(nodes[0]) and stn.push(nodes[1])
    before = stn.schedule()
    for n in nodes[2:]:
        assert stn.push(n)
    while len(stn) > 2:
        stn.pop()
    assert stn.prefix() == (nodes[0], nodes[1])
    assert stn.schedule() == before
    # a refused push leaves the prefix and the schedule unchanged
    start_go = nodes[2]                      # start (go_to_machine m1 m2), after end (maintain m1)
    stn2 = IncrementalSTN(g)
    assert stn2.push(start_go)
    snap = stn2.schedule()
    assert not stn2.push(nodes[0])           # start (maintain m1) after the move that breaks it
    assert stn2.prefix() == (start_go,) and stn2.schedule() == snap
    assert nodes[0] not in stn2 and start_go in stn2
    with pytest.raises(InputError, match="already in the prefix"):
        stn.push(nodes[0])
    with pytest.raises(InputError, match="not in the plan graph"):
        stn.push(99)
    stn.pop()
    stn.pop()
    with pytest.raises(IndexError):
        stn.pop()


def test_schedule_satisfies_the_constraints(af3):
    g = build_plan_graph(af3, make_planner("tamer").plan(af3))
    stn = IncrementalSTN(g)
    for n in g.nodes():
        assert stn.push(n)
    t = stn.schedule()
    order = g.nodes()
    assert all(t[a] <= t[b] for a, b in zip(order, order[1:]))
    for u, v, d in g.edges():
        if u == 0:
            continue
        delta = t[v] - t[u]
        assert delta > d["lower"] if d["strict"] else delta >= d["lower"] - 1e-12
        assert delta <= d["upper"] + 1e-12


# -- the STN against a reference: Floyd-Warshall in Q[ε] --------------------------------------------------


def _reference(nodes: list[int], edges: list[tuple[int, int, Fraction, Fraction | None, bool]]) -> bool:
    """Consistency by Floyd-Warshall over pairs (real, ε-coefficient), compared lexicographically."""
    idx = {n: i for i, n in enumerate(nodes)}
    big = (Fraction(10 ** 9), 0)
    k = len(nodes)
    d = [[(Fraction(0), 0) if i == j else big for j in range(k)] for i in range(k)]

    def add(i, j, w):
        if w < d[i][j]:
            d[i][j] = w

    for a, b in zip(nodes, nodes[1:]):
        add(idx[b], idx[a], (Fraction(0), 0))
    for u, v, lo, hi, strict in edges:
        if u in idx and v in idx:
            if hi is not None:
                add(idx[u], idx[v], (hi, 0))
            add(idx[v], idx[u], (-lo, -1 if strict else 0))
    for m in range(k):
        for i in range(k):
            for j in range(k):
                s = (d[i][m][0] + d[m][j][0], d[i][m][1] + d[m][j][1])
                if s < d[i][j]:
                    d[i][j] = s
    return all(d[i][i] >= (0, 0) for i in range(k))


@st.composite
def stn_cases(draw):
    n = draw(st.integers(2, 7))
    edges = []
    for u, v in draw(st.lists(st.tuples(st.integers(1, n), st.integers(1, n)).filter(lambda e: e[0] != e[1]),
                              max_size=12, unique=True)):
        lo = Fraction(draw(st.integers(0, 6)), draw(st.sampled_from([1, 2, 4, 10])))
        hi = draw(st.one_of(st.none(), st.integers(0, 8).map(lambda x: lo + Fraction(x, 2))))
        edges.append((u, v, lo, hi, draw(st.booleans())))
    order = draw(st.permutations(range(1, n + 1)))
    length = draw(st.integers(1, n))
    return n, edges, list(order[:length])


def _graph(n, edges) -> PlanGraph:
    g = nx.MultiDiGraph()
    for i in range(n + 1):
        g.add_node(i, happening=None, time=0.0)
    for u, v, lo, hi, strict in edges:
        g.add_edge(u, v, key="interference", kind="interference", lower=float(lo),
                   upper=math.inf if hi is None else float(hi), strict=strict, facts=())
    return PlanGraph(g)


@settings(max_examples=200)
@given(stn_cases())
def test_incremental_stn_matches_floyd_warshall(case):
    n, edges, order = case
    pg = _graph(n, edges)
    stn = IncrementalSTN(pg)
    for i, node in enumerate(order):
        expect = _reference(order[:i + 1], edges)
        got = stn.push(node)
        assert got == expect
        if not got:
            assert stn.prefix() == tuple(order[:i])
            break
    # popping back and pushing again gives the same answers
    while len(stn) > 1:
        stn.pop()
        assert _reference(list(stn.prefix()), edges)
    for node in order[len(stn):]:
        if not stn.push(node):
            assert not _reference(list(stn.prefix()) + [node], edges)
            break


# -- the property: orders that respect Π and its STN are valid plans ------------------------------------


def _plans():
    """(name, engine) pairs of plans to test; planners that are not installed are left out."""
    out = [("sf3", "tamer"), ("af3", "tamer")]
    if "aries" in available_engines():
        out.append(("af3", "aries"))
    if lpg_binary() is not None:
        out += [("af3", "lpg"), ("delivery/w4_m3_g2", "lpg"), ("delivery/w5_m4_g3", "lpg")]
    return out


@pytest.fixture(scope="module")
def plan_graphs(load_bundled):
    out = []
    for name, engine in _plans():
        problem = load_bundled(name)
        plan = make_planner(engine).plan(problem)
        out.append((f"{name}/{engine}", problem, build_plan_graph(problem, plan)))
    return out


def test_the_plans_own_order_passes(plan_graphs):
    for _, problem, g in plan_graphs:
        assert is_consistent(g, g.nodes())
        assert problem.run(g.order()).valid


@settings(max_examples=60)
@given(data=st.data())
def test_orders_respecting_pi_and_its_stn_are_valid(plan_graphs, data):
    label, problem, g = data.draw(st.sampled_from(plan_graphs), label="plan")
    # a random linear extension of Π's edges (node 0 is the plan start: always placed)
    preds = {n: {u for u in g.graph.predecessors(n) if u != 0} for n in g.nodes()}
    placed: list[int] = []
    stn = IncrementalSTN(g)
    remaining = set(g.nodes())
    while remaining:
        ready = sorted(n for n in remaining if preds[n] <= set(placed))
        n = data.draw(st.sampled_from(ready))
        placed.append(n)
        remaining.discard(n)
        if not stn.push(n):
            return  # an order the STN refuses: nothing to check
    assert is_consistent(g, placed)
    check = problem.run([g.happening(n) for n in placed])
    assert check.valid, f"{label}: {[str(g.happening(n)) for n in placed]}: {check.reason}"


@settings(max_examples=60)
@given(data=st.data())
def test_any_permutation_the_stn_accepts_is_valid(plan_graphs, data):
    label, problem, g = data.draw(st.sampled_from(plan_graphs[:2]), label="plan")
    order = data.draw(st.permutations(g.nodes()))
    if is_consistent(g, order):
        assert problem.run([g.happening(n) for n in order]).valid


def test_every_linear_extension_of_small_graphs(toy, sf3):
    # exhaustively, on graphs small enough: consistent <=> respects the edges, and all are valid plans
    cases = [(sf3, make_planner("tamer").plan(sf3)),
             (toy, parse_plan_text("0: (add_p) [1]\n1.01: (over_p) [1]\n2.02: (del_p) [1]\n", toy))]
    for problem, plan in cases:
        g = build_plan_graph(problem, plan)
        for order in itertools.permutations(g.nodes()):
            if is_consistent(g, order):
                assert problem.run([g.happening(n) for n in order], require_goal=False).valid


# -- exports ---------------------------------------------------------------------------------------------


def test_dot_export(af3):
    g = build_plan_graph(af3, make_planner("tamer").plan(af3))
    dot = to_dot(g)
    assert dot.startswith("digraph plan {") and dot.rstrip().endswith("}")
    assert dot.count(" -> ") == g.graph.number_of_edges()
    assert '"0: plan start' not in dot and 'label="plan start' in dot
    assert "causal (0, inf)" in dot and "duration [1, 1]" in dot
    assert to_dot(relax(g)).startswith("digraph relaxed_plan {")


def test_json_export(af3):
    g = build_plan_graph(af3, make_planner("tamer").plan(af3))
    js = graph_to_json(g)
    json.dumps(js, allow_nan=False)  # upper inf is null
    assert js["nodes"][0] == {"id": 0, "happening": None, "time": 0.0}
    assert js["nodes"][1]["happening"] == "start (maintain_machine m1)"
    kinds = {e["kind"] for e in js["edges"]}
    assert kinds <= set(EDGE_KINDS) and {"causal", "interference", "duration"} <= kinds
    causal = next(e for e in js["edges"] if e["kind"] == "causal")
    assert causal["upper"] is None and causal["strict"] is True and causal["lower"] == 0.0


# -- the property on random problems: Π's linearisations keep the plan valid and its final state ---------


@st.composite
def valid_plans(draw):
    """A random ground problem and a plan of it valid in the deterministic semantics (goal aside)."""
    problem = draw(problems(max_facts=4, max_durative=3, max_instant=2))
    state, open_, started, order = problem.init, set(), set(), []
    for _ in range(draw(st.integers(1, 8))):
        options = []
        for a in problem.actions.values():
            if not a.durative:
                options.append(Happening(HappeningKind.INSTANT, a.name))
            elif a.name in open_:
                options.append(Happening(HappeningKind.END, a.name))
            elif a.name not in started:
                options.append(Happening(HappeningKind.START, a.name))
        ok = [h for h in options if problem.run([h], state=state, executing=open_, require_goal=False).valid]
        if not ok:
            break
        h = draw(st.sampled_from(sorted(ok)))
        state = problem.successor(state, h)
        order.append(h)
        if h.kind is HappeningKind.START:
            open_.add(h.action)
            started.add(h.action)
        elif h.kind is HappeningKind.END:
            open_.discard(h.action)
    for a in sorted(open_):  # close what is open, if the ends can run
        order.append(Happening(HappeningKind.END, a))
    if not problem.run(order, require_goal=False).valid:
        order = [h for h in order if h.action not in open_]
    assume(order and problem.run(order, require_goal=False).valid)
    # one time unit per happening keeps the plan's order exactly
    steps, where = [], {}
    for i, h in enumerate(order):
        if h.kind is HappeningKind.END:
            s = where[h.action]
            steps[s] = PlanStep(steps[s].time, h.action, float(i) - steps[s].time)
        else:
            where[h.action] = len(steps)
            steps.append(PlanStep(float(i), h.action, None if h.kind is HappeningKind.INSTANT else 0.0))
    return problem, TimedPlan(tuple(steps), "random"), tuple(order)


@settings(max_examples=100)
@given(case=valid_plans(), data=st.data())
def test_random_plans_linearisations_are_valid(case, data):
    problem, plan, order = case
    g = build_plan_graph(problem, plan)
    assert g.order() == order
    final = problem.run(order, require_goal=False).state
    preds = {n: {u for u in g.graph.predecessors(n) if u != 0} for n in g.nodes()}
    for _ in range(3):
        placed: list[int] = []
        remaining = set(g.nodes())
        while remaining:
            n = data.draw(st.sampled_from(sorted(m for m in remaining if preds[m] <= set(placed))))
            placed.append(n)
            remaining.discard(n)
        # every linear extension of Π's edges (the STN aside: durations differ here) is valid ...
        check = problem.run([g.happening(n) for n in placed], require_goal=False)
        assert check.valid, (order, [str(g.happening(n)) for n in placed], check.reason)
        # ... and ends in the same state, so it reaches the goal exactly when the plan does
        assert check.state == final
    perm = data.draw(st.permutations(g.nodes()))
    if is_consistent(g, perm):
        check = problem.run([g.happening(n) for n in perm], require_goal=False)
        assert check.valid and check.state == final
