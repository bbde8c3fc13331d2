"""The explicit plan DBN: structure, CPDs (docs/MODEL.md §3), the pruning rules and the direct pruned build."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from olisipo_pgm.data import bundled
from olisipo_pgm.errors import InputError
from olisipo_pgm.dbn import RULES, build_dbn, build_pruned_dbn, prune, prune_barren, prune_conditions, prune_effects
from olisipo_pgm.drawing import draw_dbn, to_dot
from olisipo_pgm.model import load_model
from olisipo_pgm.pddl import Happening

from strategies import cases

H = Happening.parse
M = "(go_maintain_machine m{})"


@pytest.fixture(scope="module")
def sf3p1(sf3):
    return sf3, load_model(bundled("sf3/p1").model, sf3)


@pytest.fixture(scope="module")
def overlapping_order():
    return [H("start " + M.format(1)), H("start " + M.format(2)), H("end " + M.format(1)),
            H("end " + M.format(2))]


def test_unpruned_structure_and_cpds(sf3p1, overlapping_order):
    problem, model = sf3p1
    dbn = build_dbn(problem, model, overlapping_order)
    n = len(overlapping_order)
    facts = [f for f in dbn.nodes if dbn.kinds[f] == "fact"]
    assert len(facts) == len(problem.facts) * (n + 1)
    assert "(machine_is_working m1)@3" in dbn.nodes and "start (go_maintain_machine m1)@1" in dbn.nodes
    # Over-all chain of m1 over S1, S2 (started at 1, ended at 3); of m2 over S2, S3.
    assert [x for x in dbn.nodes if dbn.kinds[x] == "overall"] == [
        "overall (go_maintain_machine m1)@1", "overall (go_maintain_machine m1)@2",
        "overall (go_maintain_machine m2)@2", "overall (go_maintain_machine m2)@3"]
    end1 = "end (go_maintain_machine m1)@3"
    assert dbn.parents[end1] == ("(machine_is_working m1)@2", "start (go_maintain_machine m1)@1",
                                 "overall (go_maintain_machine m1)@2")
    t = dbn.tables[end1]
    assert t[1, 1, 1, 1] == 1.0 and t[1].sum() == 1.0       # only all-true succeeds
    start1 = "start (go_maintain_machine m1)@1"
    assert dbn.parents[start1] == ("(machine_is_working m1)@0",)
    assert dbn.tables[start1][1].tolist() == [0.0, 0.75]
    # The end's effect: maintained m1 in S3 has parents (S2 value, end node).
    eff = "(machine_is_maintained m1)@3"
    assert dbn.parents[eff] == ("(machine_is_maintained m1)@2", end1)
    assert dbn.tables[eff][1].tolist() == [[0.01, 0.85], [0.99, 0.85]]   # [prev, H]
    # Spontaneous change of working m3: disappears with 0.08, never appears.
    w3 = "(machine_is_working m3)@2"
    assert dbn.tables[w3][1].tolist() == [0.0, 0.92]
    assert dbn.evidence[end1] == 1 and dbn.goal == "goal@4"
    assert dbn.parents["goal@4"] == tuple(f"(machine_is_maintained m{i})@4" for i in (1, 2, 3))
    assert dbn.network.check_model()


def test_direct_overall_parents_are_model_md(sf3p1, overlapping_order):
    problem, model = sf3p1
    dbn = build_dbn(problem, model, overlapping_order, overall="direct")
    assert dbn.parents["end (go_maintain_machine m1)@3"] == (
        "(machine_is_working m1)@2", "start (go_maintain_machine m1)@1", "(machine_is_working m1)@1")
    assert not [x for x in dbn.nodes if dbn.kinds[x] == "overall"]
    assert dbn.network.check_model()


def test_pruned_network_by_rules(sf3p1, overlapping_order):
    problem, model = sf3p1
    dbn = build_dbn(problem, model, overlapping_order)
    pruned, records = prune(dbn)
    by_rule = {r.rule: r for r in records}
    # Rule 2 fixes the working facts the happenings and over-all chains need.
    assert by_rule[2].fixed == {"(machine_is_working m1)@0": 1, "(machine_is_working m1)@1": 1,
                                "(machine_is_working m1)@2": 1, "(machine_is_working m2)@1": 1,
                                "(machine_is_working m2)@2": 1, "(machine_is_working m2)@3": 1}
    # Rule 3 cuts maintained m1 / m2 from their past at the ends.
    assert set(by_rule[3].removed_edges) == {("(machine_is_maintained m1)@2", "(machine_is_maintained m1)@3"),
                                             ("(machine_is_maintained m2)@3", "(machine_is_maintained m2)@4")}
    # Rule 1 removes working m3 (never required) and the past of maintained m1 / m2.
    removed = set(by_rule[1].removed_nodes)
    assert {f"(machine_is_working m3)@{j}" for j in range(5)} <= removed
    assert {f"(machine_is_maintained m1)@{j}" for j in range(3)} <= removed
    assert "(machine_is_working m1)@3" in removed and "(machine_is_working m2)@4" in removed
    assert "(machine_is_maintained m3)@0" in pruned.nodes      # a goal fact's chain stays
    # Happenings and over-all nodes are roots now.
    assert all(not pruned.parents[x] for x in pruned.nodes if pruned.kinds[x] in ("happening", "overall"))
    assert pruned.parents["(machine_is_maintained m1)@3"] == ("end (go_maintain_machine m1)@3",)
    assert np.allclose(pruned.tables["(machine_is_maintained m1)@3"], [[0.15, 0.15], [0.85, 0.85]])
    assert pruned.network.check_model()
    again, more = prune(pruned)
    assert not more and again.same_as(pruned)


@settings(max_examples=60)
@given(cases(), st.sampled_from(["chain", "direct"]))
def test_direct_pruned_build_is_the_fixed_point_of_the_rules(case, overall):
    args = (case.problem, case.model, case.order, case.belief, case.executing, overall)
    by_rules, _ = prune(build_dbn(*args))
    direct = build_pruned_dbn(*args)
    assert by_rules.same_as(direct), by_rules.difference(direct)
    assert by_rules.nodes == direct.nodes


@settings(max_examples=40)
@given(cases(), st.permutations(RULES))
def test_the_fixed_point_does_not_depend_on_the_rule_order(case, rules):
    dbn = build_dbn(case.problem, case.model, case.order, case.belief, case.executing)
    changed = True
    while changed:
        changed = False
        for rule in rules:
            dbn, rec = rule(dbn)
            changed |= rec.changed
    direct = build_pruned_dbn(case.problem, case.model, case.order, case.belief, case.executing)
    assert dbn.same_as(direct), dbn.difference(direct)


@settings(max_examples=40)
@given(cases())
def test_every_cpd_is_a_distribution(case):
    for dbn in (build_dbn(case.problem, case.model, case.order, case.belief, case.executing),
                build_pruned_dbn(case.problem, case.model, case.order, case.belief, case.executing)):
        for n in dbn.nodes:
            t = dbn.tables[n]
            assert t.shape == (2,) * (1 + len(dbn.parents[n]))
            assert np.all(t >= 0) and np.allclose(t.sum(axis=0), 1.0)


def test_each_rule_records_only_its_own_kind_of_change(sf3p1, overlapping_order):
    problem, model = sf3p1
    dbn = build_dbn(problem, model, overlapping_order)
    _, r1 = prune_barren(dbn)
    assert r1.removed_nodes and not r1.removed_edges and not r1.fixed
    _, r2 = prune_conditions(dbn)
    assert r2.removed_edges and r2.fixed and not r2.removed_nodes
    _, r3 = prune_effects(dbn)
    assert r3.removed_edges and not r3.fixed and not r3.removed_nodes


def test_invalid_orders_are_refused(sf3p1):
    problem, model = sf3p1
    with pytest.raises(InputError, match="not open"):
        build_dbn(problem, model, [H("end " + M.format(1))])
    with pytest.raises(InputError, match="already open"):
        build_pruned_dbn(problem, model, [H("start " + M.format(1))] * 2)
    with pytest.raises(InputError, match="unknown action"):
        build_dbn(problem, model, [H("start (fly m1)")])
    with pytest.raises(ValueError, match="overall"):
        build_dbn(problem, model, [], overall="sideways")


def test_executing_action_has_an_overall_chain_from_layer_zero(sf3p1):
    problem, model = sf3p1
    dbn = build_dbn(problem, model, [H("end " + M.format(1))], executing=[M.format(1)])
    assert dbn.parents["end (go_maintain_machine m1)@1"] == ("(machine_is_working m1)@0",
                                                            "overall (go_maintain_machine m1)@0")
    assert dbn.parents["overall (go_maintain_machine m1)@0"] == ("(machine_is_working m1)@0",)


def test_dot_and_drawings(sf3p1, overlapping_order, tmp_path):
    problem, model = sf3p1
    pruned = build_pruned_dbn(problem, model, overlapping_order)
    dot = to_dot(pruned, colours={"(machine_is_maintained m3)@0": "red"})
    assert dot.startswith("digraph") and "shape=box" in dot and "shape=ellipse" in dot
    assert '"start (go_maintain_machine m1)@1"' in dot and "fillcolor=\"red\"" in dot
    assert dot.count("->") == len(pruned.edges)
    assert draw_dbn(pruned, tmp_path / "p.dot") == "dot"
    assert (tmp_path / "p.dot").read_text() == to_dot(pruned)
    method = draw_dbn(pruned, tmp_path / "p.png")
    assert method in ("graphviz", "matplotlib")
    assert (tmp_path / "p.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_drawings_have_a_legend_of_kinds_and_pruning_colours(sf3p1, overlapping_order, tmp_path):
    from olisipo_pgm.drawing import draw_matplotlib, pruning_colours, to_dot
    from olisipo_pgm.errors import InputError

    problem, model = sf3p1
    full = build_dbn(problem, model, overlapping_order)
    _, records = prune(full)
    colours, edge_colours, meanings = pruning_colours(records)
    assert meanings["lightgrey"] == "node removed by a pruning rule"
    assert any(m.startswith("edge cut by rule") for m in meanings.values())
    assert set(colours.values()) | set(edge_colours.values()) <= set(meanings)
    # DOT: a legend cluster on request, with no edges of its own; none by default
    dot = to_dot(full, colours=colours, edge_colours=edge_colours, legend=True, colour_meanings=meanings)
    assert "cluster_legend" in dot and "node removed by a pruning rule" in dot and "goal G" in dot
    assert dot.count("->") == len(full.edges)
    assert "cluster_legend" not in to_dot(full)
    # matplotlib: the legend names the node kinds and what each colour means
    ax = draw_matplotlib(full, colours=colours, edge_colours=edge_colours, colour_meanings=meanings)
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "fact (one per layer)" in texts and "node removed by a pruning rule" in texts
    assert draw_matplotlib(full, legend=False).get_legend() is None
    import matplotlib.pyplot as plt

    plt.close("all")
    assert draw_dbn(full, tmp_path / "f.png", colours=colours, colour_meanings=meanings) in ("graphviz",
                                                                                              "matplotlib")
    # a format nothing can write, and a directory that does not exist: one-line input errors
    with pytest.raises(InputError, match="cannot draw to 'xyz'"):
        draw_dbn(full, tmp_path / "f.xyz")
    with pytest.raises(InputError, match="cannot write the drawing"):
        draw_dbn(full, tmp_path / "missing" / "f.dot")
