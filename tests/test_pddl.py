"""Reading PDDL 2.1 with unified-planning into ground problems; the deterministic semantics."""

from __future__ import annotations

from pathlib import Path

import pytest

from olisipo_pgm.data import DATA_DIR, bundled, bundled_names
from olisipo_pgm.errors import InputError, PDDLError, UnsupportedFeatureError
from olisipo_pgm.pddl import (Happening, HappeningKind, Literal, canonical_fact, load_problem, parse_fact,
                              parse_literal)

DATA = Path(__file__).parent / "data"
PAIRS = sorted({bundled(n).pddl_paths() for n in bundled_names()})


def _id(pair):
    d, p = pair
    return f"{Path(d).parent.name}/{Path(p).stem}"


# -- every bundled problem ---------------------------------------------------------------------------


@pytest.mark.parametrize("pair", PAIRS, ids=[_id(p) for p in PAIRS])
def test_every_bundled_problem_parses(pair):
    problem = load_problem(*pair)
    assert problem.facts and problem.actions and problem.goal
    assert list(problem.facts) == sorted(set(problem.facts))
    assert problem.init <= set(problem.facts)
    for lit in problem.goal:
        assert lit.fact in problem.fact_index
    items = list(problem.actions.items())
    for name, act in items[::max(1, len(items) // 400)]:  # a spread-out sample of large groundings
        assert name == canonical_fact(act.schema, act.arguments)
        for lits in (act.start_conditions, act.overall_conditions, act.end_conditions, act.start_effects,
                     act.end_effects):
            assert all(lit.fact in problem.fact_index for lit in lits)
        lo, hi = act.duration
        assert 0 <= lo <= hi
        for h in act.happenings():
            assert problem.happening(str(h)) == h
            assert Happening.parse(str(h)) == h
    assert problem.domain_path == pair[0] and problem.problem_path == pair[1]


def test_bundled_counts():
    assert len(PAIRS) == 2 + 30 + 15 + 2 * 7  # sf3, af3, delivery, skip_door, 7 IPC domains × p01, p02


def test_sf3(sf3):
    assert sf3.facts == ("(machine_is_maintained m1)", "(machine_is_maintained m2)", "(machine_is_maintained m3)",
                         "(machine_is_working m1)", "(machine_is_working m2)", "(machine_is_working m3)")
    a = sf3.action("(GO_MAINTAIN_MACHINE  m2)")
    assert a.durative and a.duration == (1.0, 1.0) and a.schema == "go_maintain_machine"
    assert a.start_conditions == a.overall_conditions == a.end_conditions == (Literal("(machine_is_working m2)"),)
    assert a.start_effects == () and a.end_effects == (Literal("(machine_is_maintained m2)"),)
    assert sf3.goal == tuple(Literal(f"(machine_is_maintained m{i})") for i in (1, 2, 3))
    assert sf3.init == {f"(machine_is_working m{i})" for i in (1, 2, 3)}
    assert sf3.domain_name == "factory_robot" and sf3.predicates["machine_is_working"] == ("machine",)


def test_af3_effects_at_start_and_end(af3):
    a = af3.action("(go_to_machine m1 m2)")
    assert a.start_conditions == (Literal("(robot_at m1)"),)
    assert a.start_effects == (Literal("(robot_at m1)", False),)
    assert a.end_effects == (Literal("(robot_at m2)"),)
    assert af3.effects(a.start) == a.start_effects and af3.effects(a.end) == a.end_effects
    assert af3.conditions(a.end) == ()
    assert af3.invariants("(maintain_machine m3)") == (Literal("(machine_is_working m3)"),
                                                      Literal("(robot_at m3)"))
    assert len(af3.actions) == 3 + 9  # go_to_machine includes m -> m


def test_static_durations_from_numeric_fluents(load_bundled):
    p = load_bundled("delivery/w4_m3_g2")
    assert p.action("(goto_waypoint robot0 wp0 wp1)").duration == (30.0, 30.0)
    assert p.action("(goto_waypoint robot0 machine1 wp0)").duration == (3.0, 3.0)
    # the distance from a waypoint to itself is undefined: that instance cannot be applied
    assert "(goto_waypoint robot0 wp0 wp0)" not in p.actions
    # type hierarchy: a machine is a waypoint
    assert "(robot_at robot0 machine1)" in p.fact_index
    assert p.objects["machine1"] == "machine"


def test_variable_durations_and_instantaneous_actions():
    p = load_problem(DATA / "toy" / "domain.pddl", DATA / "toy" / "problem.pddl")
    assert p.action("(slow)").duration == (2.0, 5.0)
    use = p.action("(use_p)")
    assert not use.durative and use.start == Happening(HappeningKind.INSTANT, "(use_p)")
    with pytest.raises(InputError, match="instantaneous"):
        use.end
    assert str(use.start) == "(use_p)" and use.happenings() == (use.start,)


def test_add_wins_over_delete(tmp_path):
    (tmp_path / "d.pddl").write_text("""
(define (domain both) (:requirements :strips :durative-actions)
(:predicates (p) (q))
(:durative-action flip :parameters () :duration (= ?duration 1)
 :condition (and) :effect (and (at end (p)) (at end (not (p))) (at end (not (q))))))""")
    (tmp_path / "p.pddl").write_text("(define (problem b) (:domain both) (:init (q)) (:goal (p)))")
    p = load_problem(tmp_path / "d.pddl", tmp_path / "p.pddl")
    a = p.action("(flip)")
    assert a.end_effects == (Literal("(p)"), Literal("(q)", False))
    assert p.successor(frozenset({"(q)"}), a.end) == {"(p)"}


# -- vocabulary ------------------------------------------------------------------------------------------


def test_parse_fact_forms():
    assert parse_fact("(Robot_At r1  WP2)") == "(robot_at r1 wp2)"
    assert parse_fact("robot_at(r1, wp2)") == "(robot_at r1 wp2)"
    assert parse_fact("robot_at#r1#wp2") == "(robot_at r1 wp2)"
    assert parse_fact("(p)") == "(p)"
    for bad in ("", "()", "a##b"):
        with pytest.raises(InputError):
            parse_fact(bad)


def test_literals():
    assert parse_literal("(not (p a))") == Literal("(p a)", False)
    assert parse_literal("(p a)") == Literal("(p a)")
    lit = Literal("(p a)", False)
    assert str(lit) == "(not (p a))" and lit.negated() == Literal("(p a)")
    assert lit.holds(frozenset()) and not lit.holds(frozenset({"(p a)"}))


def test_happenings(af3):
    h = Happening.parse("  start   (Go_To_Machine M1 M2) ")
    assert h == Happening(HappeningKind.START, "(go_to_machine m1 m2)") and h.is_start and not h.is_end
    assert str(Happening.parse("end (maintain_machine m1)")) == "end (maintain_machine m1)"
    with pytest.raises(InputError, match="expected a happening"):
        Happening.parse("begin (a)")
    with pytest.raises(InputError, match="unknown action"):
        af3.happening("start (fly m1)")
    with pytest.raises(InputError, match="is durative"):
        af3.happening("(maintain_machine m1)")
    toy = load_problem(DATA / "toy" / "domain.pddl", DATA / "toy" / "problem.pddl")
    with pytest.raises(InputError, match="is instantaneous"):
        toy.happening("start (use_p)")
    with pytest.raises(KeyError, match="unknown action"):
        af3.action("(fly m1)")


def test_facts_of_and_fact(af3):
    assert af3.facts_of("robot_at") == ("(robot_at m1)", "(robot_at m2)", "(robot_at m3)")
    assert af3.fact("ROBOT_AT#M2") == "(robot_at m2)"
    with pytest.raises(InputError, match="unknown fact"):
        af3.fact("(robot_at m7)")


def test_check_state(af3):
    assert af3.check_state(["robot_at#m1", "(machine_is_working m2)"]) == {"(robot_at m1)",
                                                                          "(machine_is_working m2)"}
    with pytest.raises(InputError, match=r"obs.txt: unknown fact \(robot_at m7\)"):
        af3.check_state(["(robot_at m7)"], "obs.txt")


# -- deterministic semantics -----------------------------------------------------------------------------


def H(t):
    return Happening.parse(t)


def test_run_valid_plan(af3):
    order = [H("start (maintain_machine m1)"), H("end (maintain_machine m1)"), H("start (go_to_machine m1 m2)"),
             H("end (go_to_machine m1 m2)"), H("start (maintain_machine m2)"), H("end (maintain_machine m2)"),
             H("start (go_to_machine m2 m3)"), H("end (go_to_machine m2 m3)"), H("start (maintain_machine m3)"),
             H("end (maintain_machine m3)")]
    check = af3.run(order)
    assert check.valid and check.failed_at is None and check.executing == frozenset()
    assert {"(machine_is_maintained m1)", "(robot_at m3)"} <= check.state
    partial = af3.run(order[:3])
    assert not partial.valid and "goal not reached" in partial.reason
    prefix = af3.run(order[:3], require_goal=False)
    assert prefix.valid and prefix.executing == {"(go_to_machine m1 m2)"}
    assert "(robot_at m1)" not in prefix.state


@pytest.mark.parametrize("order, at, reason", [
    (["start (maintain_machine m2)"], 0, "condition (robot_at m2) does not hold"),
    (["end (maintain_machine m1)"], 0, "is not executing"),
    (["start (maintain_machine m1)", "start (maintain_machine m1)"], 1, "is already executing"),
    (["start (maintain_machine m1)", "start (go_to_machine m1 m2)"], 1,
     "breaks over-all condition (robot_at m1) of (maintain_machine m1)"),
])
def test_run_failures(af3, order, at, reason):
    check = af3.run([H(h) for h in order], require_goal=False)
    assert not check.valid and check.failed_at == at and reason in check.reason


def test_run_from_state_and_executing(af3):
    # m1 being maintained already: only its end, from a state where the robot is there
    state = frozenset({"(robot_at m1)", "(machine_is_working m1)"})
    check = af3.run([H("end (maintain_machine m1)")], state=state, executing=["(maintain_machine m1)"],
                    require_goal=False)
    assert check.valid and "(machine_is_maintained m1)" in check.state
    still = af3.run([], state=state, executing=["(maintain_machine m1)"])
    assert not still.valid and "goal not reached" in still.reason


def test_goal_holds_but_actions_executing(sf3):
    state = frozenset(f"(machine_is_maintained m{i})" for i in (1, 2, 3)) | sf3.init
    check = sf3.run([H("start (go_maintain_machine m1)")], state=state)
    assert not check.valid and "still executing" in check.reason


# -- refused input -------------------------------------------------------------------------------------


def test_missing_files(tmp_path):
    d = DATA / "toy" / "domain.pddl"
    with pytest.raises(PDDLError, match="no such file") as e:
        load_problem(d, tmp_path / "nope.pddl")
    assert e.value.path == str(tmp_path / "nope.pddl")
    with pytest.raises(PDDLError, match="no such file"):
        load_problem(tmp_path / "nope.pddl", DATA / "toy" / "problem.pddl")


def test_original_delivery_domain():
    orig = DATA_DIR / "delivery" / "original" / "domain_robot_delivery.pddl"
    with pytest.raises(PDDLError, match=r"\(PDDL requires \(:predicates \.\.\.\) before \(:functions") as e:
        load_problem(orig, DATA_DIR / "delivery" / "free" / "w4_m3_g2.pddl")
    assert (e.value.path, e.value.line, e.value.col) == (str(orig), 14, 1)


def _write(tmp_path, domain: str, problem: str = "(define (problem x) (:domain feat) (:objects o1 o2 - obj)"
           " (:init (p o1)) (:goal (q)))"):
    d, p = tmp_path / "domain.pddl", tmp_path / "problem.pddl"
    d.write_text(domain)
    p.write_text(problem)
    return d, p


FEAT = """(define (domain feat)
(:requirements :strips :typing :negative-preconditions :universal-preconditions
  :existential-preconditions :disjunctive-preconditions :equality :conditional-effects :fluents)
(:types obj)
(:predicates (p ?x - obj) (q) (r))
(:functions (fuel))
(:action a
 :parameters (?x ?y - obj)
 :precondition {pre}
 :effect {eff})
)"""


@pytest.mark.parametrize("pre, eff, feature", [
    ("(exists (?z - obj) (p ?z))", "(q)", "quantified conditions (exists)"),
    ("(imply (q) (p ?x))", "(q)", "implications (imply) on a fact actions change (q)"),
    ("(forall (?z - obj) (imply (q) (p ?z)))", "(q)", "implications (imply) on a fact actions change (q)"),
    ("(imply (r) (imply (q) (p ?x)))", "(q)", "implications (imply) on a fact actions change (q)"),   # nested
    ("(imply (or (r) (p ?x)) (p ?y))", "(q)", "disjunctive conditions (or)"),
    ("(or (p ?x) (r))", "(q)", "disjunctive conditions (or)"),
    ("(> (fuel) 1)", "(q)", "numeric conditions"),
    ("(not (and (p ?x) (r)))", "(q)", "negation of a compound condition"),
    ("(p ?x)", "(when (r) (q))", "conditional effects (when)"),
    ("(p ?x)", "(and (q) (increase (fuel) 1))", "numeric change (increase)"),
    ("(p ?x)", "(and (q) (decrease (fuel) 1))", "numeric change (decrease)"),
    ("(p ?x)", "(and (q) (assign (fuel) 1))", "numeric change (assign)"),
    ("(p ?x)", "(forall (?z - obj) (not (p ?z)))", "quantified formulas (forall)"),
])
def test_unsupported_features_are_named(tmp_path, pre, eff, feature):
    d, p = _write(tmp_path, FEAT.format(pre=pre, eff=eff))
    with pytest.raises(UnsupportedFeatureError) as e:
        load_problem(d, p)
    assert f"unsupported PDDL feature: {feature}" in str(e.value)
    assert e.value.path == str(d) and e.value.line in (9, 10)
    # the place is the construct itself: its line and column
    text = d.read_text().splitlines()[e.value.line - 1]
    assert e.value.col is not None and text[e.value.col - 1] == "(", (text, e.value.col)
    assert "\n" not in str(e.value)


QUANTIFIED = """(define (domain quant)
(:requirements :strips :typing :universal-preconditions :disjunctive-preconditions)
(:types area truck)
(:predicates (closer ?a ?b - area) (free ?a - area ?t - truck) (in ?a - area ?t - truck) (done))
(:action load
 :parameters (?t - truck ?a - area)
 :precondition (and (free ?a ?t) (forall (?b - area) (imply (closer ?b ?a) (free ?b ?t))))
 :effect (and (not (free ?a ?t)) (in ?a ?t)))
(:action finish
 :parameters (?t - truck)
 :precondition (forall (?a - area) (in ?a ?t))
 :effect (done))
)"""


def test_universal_conditions_and_static_implications_are_ground_per_object(tmp_path):
    # trucks (IPC 2006): load into an area only when every closer area is free; (closer ...) is static
    d, p = _write(tmp_path, QUANTIFIED, "(define (problem x) (:domain quant) (:objects a1 a2 a3 - area t - truck)"
                  " (:init (closer a1 a2) (closer a1 a3) (closer a2 a3) (free a1 t) (free a2 t) (free a3 t))"
                  " (:goal (and (done) (forall (?a - area) (imply (closer ?a a3) (in ?a t))))))")
    problem = load_problem(d, p)
    cond = {n: sorted(str(lit) for lit in a.start_conditions) for n, a in problem.actions.items()}
    assert cond["(load t a1)"] == ["(free a1 t)"]
    assert cond["(load t a3)"] == ["(free a1 t)", "(free a2 t)", "(free a3 t)"]
    assert cond["(finish t)"] == ["(in a1 t)", "(in a2 t)", "(in a3 t)"]
    assert sorted(str(g) for g in problem.goal) == ["(done)", "(in a1 t)", "(in a2 t)"]
    # the ground semantics: an area is loaded while every closer one is free, so from the back (a3) first
    run = problem.run([problem.happening(h) for h in ("(load t a1)", "(load t a2)")])
    assert not run.valid and "(free a1 t)" in run.reason
    order = [problem.happening(h) for h in ("(load t a3)", "(load t a2)", "(load t a1)", "(finish t)")]
    final = problem.run(order)
    assert final.valid and problem.goal_holds(final.state)


def test_derived_predicates_and_requirements(tmp_path):
    d, p = _write(tmp_path, """(define (domain feat) (:requirements :strips :typing :derived-predicates)
(:types obj) (:predicates (p ?x - obj) (q)) (:action a :parameters () :precondition (q) :effect (q)))""")
    with pytest.raises(UnsupportedFeatureError, match="derived predicates") as e:
        load_problem(d, p)
    assert e.value.line == 1
    d.write_text("""(define (domain feat) (:requirements :strips :typing)
(:types obj) (:predicates (p ?x - obj) (q))
(:derived (q) (p o1))
(:action a :parameters () :precondition (q) :effect (q)))""")
    with pytest.raises(UnsupportedFeatureError, match="derived predicates") as e:
        load_problem(d, p)
    assert e.value.line == 3
    d.write_text("(define (domain feat) (:requirements :strips :quantum)\n(:predicates (q)))")
    with pytest.raises(PDDLError, match="unknown requirement :quantum"):
        load_problem(d, p)


def test_timed_initial_literals_refused(tmp_path):
    d, p = _write(tmp_path, FEAT.format(pre="(p ?x)", eff="(q)"),
                  "(define (problem x) (:domain feat) (:objects o1 - obj)\n(:init (p o1)\n (at 5 (r)))\n(:goal (q)))")
    with pytest.raises(UnsupportedFeatureError, match="timed initial literals") as e:
        load_problem(d, p)
    assert (e.value.path, e.value.line) == (str(p), 3)


def test_syntax_errors_name_the_right_file(tmp_path):
    d, p = _write(tmp_path, FEAT.format(pre="(p ?x)", eff="(q)"),
                  "(define (problem x) (:domain feat)\n(:objects o1 - obj)\n(:init (p o1)\n(:goal (q)))")
    with pytest.raises(PDDLError, match="PDDL syntax error in the problem") as e:
        load_problem(d, p)
    assert e.value.path == str(p) and e.value.line is not None


def test_undeclared_symbols_name_the_file_and_line(tmp_path):
    d, p = _write(tmp_path, FEAT.format(pre="(p ?x)", eff="(q)"),
                  "(define (problem x) (:domain feat) (:objects o1 - obj)\n(:init (p o1)\n  (s o1))\n(:goal (q)))")
    with pytest.raises(PDDLError, match=r"cannot read '\(s o1\)'") as e:
        load_problem(d, p)
    assert (e.value.path, e.value.line, e.value.col) == (str(p), 3, 3)
    d.write_text(FEAT.format(pre="(p ?x)", eff="(and (q)\n  (zz))"))
    p.write_text("(define (problem x) (:domain feat) (:objects o1 - obj) (:init (p o1)) (:goal (q)))")
    with pytest.raises(PDDLError, match="cannot read 'zz'") as e:
        load_problem(d, p)
    assert (e.value.path, e.value.line) == (str(d), 11)


def test_problem_of_another_domain(tmp_path):
    d, p = _write(tmp_path, FEAT.format(pre="(p ?x)", eff="(q)"),
                  "(define (problem x)\n (:domain other) (:objects o1 - obj) (:init (p o1)) (:goal (q)))")
    with pytest.raises(PDDLError, match="the problem is for domain 'other'") as e:
        load_problem(d, p)
    assert (e.value.path, e.value.line) == (str(p), 2)


def test_bad_values_are_input_errors_and_value_errors(sf3):
    # InputError is the library's one error for bad input (the CLI prints it as one line), and a
    # ValueError, so code that catches ValueError keeps working
    from olisipo_pgm.errors import OlisipoError

    for bad in (lambda: sf3.fact("(robot_at m9)"), lambda: sf3.happening("start (nope)"),
                lambda: Happening.parse("nope")):
        with pytest.raises(InputError) as e:
            bad()
        assert isinstance(e.value, OlisipoError) and isinstance(e.value, ValueError)


# -- standard PDDL of the IPC temporal domains (issue 8) ---------------------------------------------

DUR = """(define (domain dur)
(:requirements :typing :durative-actions :fluents :equality)
(:types place vehicle - object truck - vehicle)
(:predicates (at ?v - vehicle ?p - place) (pointing ?v - vehicle ?p - place))
(:functions (distance ?a ?b - place) (speed ?v - vehicle))
(:durative-action drive
 :parameters (?v - truck ?a ?b - place)
 :duration (= ?duration (/ (distance ?a ?b) (speed ?v)))
 :condition (and (at start (at ?v ?a)) (over all (not (= ?a ?b))))
 :effect (and (at start (not (at ?v ?a))) (at end (at ?v ?b))))
(:durative-action turn
 :parameters (?v - truck ?a - place)
 :duration (= ?duration (+ 1 (* 2 (speed ?v))))
 :condition (at start (= ?a ?a))
 :effect (at end (pointing ?v ?a)))
)"""

DUR_PROBLEM = """(define (problem d1) (:domain dur)
(:objects p1 p2 p3 - place t1 - truck)
(:init (at t1 p1) (= (distance p1 p2) 10) (= (distance p2 p1) 10) (= (distance p1 p1) 0)
       (= (speed t1) 4))
(:goal (and (at t1 p2) (not (= p1 p2)))))"""


def test_equality_and_arithmetic_durations_are_ground(tmp_path):
    # Satellite: (not (= ?d_new ?d_prev)); Depots Time: (/ (distance ?y ?z) (speed ?x))
    d, p = _write(tmp_path, DUR, DUR_PROBLEM)
    prob = load_problem(d, p)
    drives = sorted(n for n in prob.actions if n.startswith("(drive"))
    # (distance p1 p1) is defined but (= ?a ?b) rules drive t1 p1 p1 out; undefined distances leave
    # their instances out
    assert drives == ["(drive t1 p1 p2)", "(drive t1 p2 p1)"]
    assert prob.actions["(drive t1 p1 p2)"].duration == (2.5, 2.5)
    assert prob.actions["(turn t1 p3)"].duration == (9.0, 9.0)
    assert prob.actions["(turn t1 p3)"].start_conditions == ()
    assert [str(g) for g in prob.goal] == ["(at t1 p2)"]
    # no fact of equality
    assert not any(f.startswith("(=") for f in prob.facts)


def test_equality_in_the_goal_decides_the_goal(tmp_path):
    d, p = _write(tmp_path, DUR, DUR_PROBLEM.replace("(not (= p1 p2))", "(= p1 p2)"))
    with pytest.raises(PDDLError, match="the goal is statically false"):
        load_problem(d, p)


EITHER = """(define (domain zeno)
(:requirements :durative-actions :typing)
(:types aircraft person city - object)
(:predicates (at ?x - (either person aircraft) ?c - city)
             (in ?p - person ?a - aircraft))
(:durative-action board
 :parameters (?p - person ?a - aircraft ?c - city)
 :duration (= ?duration 20)
 :condition (and (at start (at ?p ?c)) (over all (at ?a ?c)))
 :effect (and (at start (not (at ?p ?c))) (at end (in ?p ?a))))
)"""

EITHER_PROBLEM = """(define (problem z1) (:domain zeno)
(:objects plane1 - aircraft person1 - person city0 city1 - city)
(:init (at plane1 city0) (at person1 city0))
(:goal (in person1 plane1)))"""


def test_either_types_are_read(tmp_path):
    # ZenoTravel: (either person aircraft) was reported as a syntax error
    d, p = _write(tmp_path, EITHER, EITHER_PROBLEM)
    prob = load_problem(d, p)
    assert prob.predicates["at"] == ("(either aircraft person)", "city")
    assert "(at plane1 city1)" in prob.facts and "(at person1 city1)" in prob.facts
    assert not any(f.startswith("(at city") for f in prob.facts)
    assert prob.objects["plane1"] == "aircraft"
    # grounding keeps the reachable instance; the other one is ground when named
    assert sorted(prob.actions) == ["(board person1 plane1 city0)"]
    assert prob.actions["(board person1 plane1 city1)"].start_conditions[0].fact == "(at person1 city1)"


def test_overlapping_either_types_are_refused_with_their_place(tmp_path):
    dom = EITHER.replace("(in ?p - person ?a - aircraft)", "(in ?p - (either person city) ?a - aircraft)")
    d, p = _write(tmp_path, dom, EITHER_PROBLEM)
    with pytest.raises(UnsupportedFeatureError, match="either types that overlap") as e:
        load_problem(d, p)
    assert (e.value.path, e.value.line, e.value.col) == (str(d), 5, 23)


STORAGE = """(define (domain store)
(:requirements :typing :durative-actions)
(:types hoist surface place area - object
        depot - place
        storearea transitarea - area
        area crate - surface)
(:predicates (in ?x - (either storearea crate) ?p - place) (at ?h - hoist ?a - area) (on ?c - crate ?s - storearea))
(:durative-action drop
 :parameters (?h - hoist ?c - crate ?a - storearea ?p - place)
 :duration (= ?duration 1)
 :condition (and (at start (at ?h ?a)) (over all (in ?a ?p)))
 :effect (and (at end (on ?c ?a)) (at end (in ?c ?p))))
)"""

STORAGE_PROBLEM = """(define (problem s1) (:domain store)
(:objects h - hoist c - crate a1 - storearea t1 - transitarea d - depot)
(:init (at h a1) (in a1 d))
(:goal (in c d)))"""


def test_an_either_over_types_with_different_parents_types_a_predicate(tmp_path):
    # Storage (IPC 2006): (either storearea crate) with storearea - area - surface and crate - surface, and
    # area declared twice (its last declaration counts): the parameter is a surface, its atoms the members'
    d, p = _write(tmp_path, STORAGE, STORAGE_PROBLEM)
    prob = load_problem(d, p)
    assert prob.predicates["in"] == ("(either crate storearea)", "place")
    assert sorted(f for f in prob.facts if f.startswith("(in ")) == ["(in a1 d)", "(in c d)"]   # not t1
    assert sorted(prob.actions) == ["(drop h c a1 d)"]
    final = prob.run(list(prob.actions["(drop h c a1 d)"].happenings()))
    assert final.valid and prob.goal_holds(final.state)
    # one union typing two parameters at once filters both
    two = STORAGE.replace("(on ?c - crate ?s - storearea))",
                          "(on ?c - crate ?s - storearea) (near ?x ?y - (either storearea crate)))")
    d, p = _write(tmp_path, two, STORAGE_PROBLEM)
    near = sorted(f for f in load_problem(d, p).facts if f.startswith("(near "))
    assert near == ["(near a1 a1)", "(near a1 c)", "(near c a1)", "(near c c)"]     # t1, a transit area: neither
    # the common ancestor must not let an action name an atom the union forbids (t1 is a transit area)
    wrong = STORAGE.replace("(:durative-action drop", "(:durative-action put :parameters (?x ?y - surface ?p - place)"
                            " :duration (= ?duration 1) :condition (at start (in ?x ?p)) :effect (at end (in ?y ?p)))"
                            "\n(:durative-action drop")
    d, p = _write(tmp_path, wrong, STORAGE_PROBLEM)
    with pytest.raises(PDDLError, match=r"uses \(in t1 d\), whose object is outside the type \(either crate"):
        load_problem(d, p)
    # as an action parameter's type it would widen the action: still refused, at its place
    dom = STORAGE.replace(":parameters (?h - hoist ?c - crate", ":parameters (?h - hoist ?c - (either storearea crate)")
    d, p = _write(tmp_path, dom, STORAGE_PROBLEM)
    with pytest.raises(UnsupportedFeatureError, match="different parents .* as the type of an action parameter") as e:
        load_problem(d, p)
    assert (e.value.path, e.value.line) == (str(d), 9)


CLASH = """(define (domain tiles)
(:requirements :typing :durative-actions)
(:types robot tile - object)
(:predicates (robot-at ?r - robot ?x - tile) (up ?x - tile ?y - tile) (clear ?x - tile))
(:durative-action up
 :parameters (?r - robot ?x - tile ?y - tile)
 :duration (= ?duration 3)
 :condition (and (at start (robot-at ?r ?x)) (at start (clear ?y)) (over all (up ?y ?x)))
 :effect (and (at start (not (robot-at ?r ?x))) (at end (robot-at ?r ?y))
              (at start (not (clear ?y))) (at end (clear ?x))))
)"""

CLASH_PROBLEM = """(define (problem t1) (:domain tiles)
(:objects r1 - robot a b - tile)
(:init (robot-at r1 a) (clear b) (up b a))
(:goal (robot-at r1 b)))"""


def test_a_name_shared_by_an_action_and_a_predicate(tmp_path):
    # Floortile: predicate (up ?x ?y) and action up; unified-planning keeps one namespace
    d, p = _write(tmp_path, CLASH, CLASH_PROBLEM)
    prob = load_problem(d, p)
    assert "(up b a)" in prob.init and "(up b a)" in prob.facts
    act = prob.actions["(up r1 a b)"]
    assert [str(c) for c in act.overall_conditions] == ["(up b a)"]
    assert prob.predicates["up"] == ("tile", "tile")
    assert prob.up_fluent_name("up") != "up"      # renamed inside, for unified-planning only
    assert prob.up_problem.has_action("up")
    from olisipo_pgm.planning import problem_from_state
    upp = problem_from_state(prob, frozenset({"(robot-at r1 a)", "(clear b)", "(up b a)"}))
    em = upp.environment.expression_manager
    fl = upp.fluent(prob.up_fluent_name("up"))
    assert upp.initial_value(em.FluentExp(fl, [upp.object("b"), upp.object("a")])).is_true()


def test_an_object_declared_with_two_types_is_refused_with_its_place(tmp_path):
    # Temporal Machine Shop: kiln0 - kiln8 and kiln0 - kiln20 in the same :objects
    d, p = _write(tmp_path, CLASH, CLASH_PROBLEM.replace("(:objects r1 - robot a b - tile)",
                                                         "(:objects r1 - robot a b - tile\n r1 - tile)"))
    with pytest.raises(UnsupportedFeatureError, match="object r1 declared with two types") as e:
        load_problem(d, p)
    assert (e.value.path, e.value.line, e.value.col) == (str(p), 3, 2)


def test_duration_in_an_effect_is_numeric_change_with_its_place(tmp_path):
    # Rovers Time: (increase (energy ?x) (* ?duration (recharge-rate ?x))) gave "Undefined name found:
    # duration" against the problem file
    dom = DUR.replace("(at end (at ?v ?b))))",
                      "(at end (at ?v ?b))\n   (at end (increase (speed ?v) (* ?duration 2)))))")
    d, p = _write(tmp_path, dom, DUR_PROBLEM)
    with pytest.raises(UnsupportedFeatureError, match=r"numeric change \(increase\) with \?duration") as e:
        load_problem(d, p)
    assert (e.value.path, e.value.line, e.value.col) == (str(d), 11, 12)


# -- goals no plan can reach (issue 13) ------------------------------------------------------------


@pytest.mark.parametrize("goal, why", [
    ("(and (at t1 p2) (not (at t1 p2)))", "the goal requires both (at t1 p2) and (not (at t1 p2))"),
    # the same fact after grounding: names are case-insensitive, equality is decided
    ("(and (AT T1 P2) (not (= p1 p2)) (not (at t1 p2)))",
     "the goal requires both (at t1 p2) and (not (at t1 p2))"),
])
def test_a_contradictory_goal_is_refused_at_its_place(tmp_path, goal, why):
    d, p = _write(tmp_path, DUR, DUR_PROBLEM.replace("(:goal (and (at t1 p2) (not (= p1 p2))))",
                                                     f"\n  (:goal {goal})"))
    with pytest.raises(PDDLError) as e:
        load_problem(d, p)
    assert str(e.value) == f"{p}:6:3: {why}: no plan can reach it"


@pytest.mark.parametrize("init, goal, why", [
    ("(p o1)", "(and (q) (r))", "the goal requires (r), which no action adds and :init lacks"),
    ("(p o1)", "(and (q) (not (p o1)))", "the goal requires (not (p o1)), which no action deletes and :init has"),
])
def test_a_goal_on_a_fact_no_action_changes_is_refused(tmp_path, init, goal, why):
    d, p = _write(tmp_path, FEAT.format(pre="(p ?x)", eff="(q)"),
                  f"(define (problem x) (:domain feat) (:objects o1 o2 - obj)\n(:init {init})\n(:goal {goal}))")
    with pytest.raises(PDDLError) as e:
        load_problem(d, p)
    assert str(e.value) == f"{p}:3:1: {why}: no plan can reach it"


def test_a_static_goal_that_holds_in_init_is_accepted_and_unreachable_from_a_state(tmp_path):
    from olisipo_pgm.planning import make_planner

    d, p = _write(tmp_path, FEAT.format(pre="(p ?x)", eff="(q)"),
                  "(define (problem x) (:domain feat) (:objects o1 o2 - obj) (:init (p o1)) (:goal (and (q) (p o1))))")
    problem = load_problem(d, p)
    assert problem.unreachable_goal() is None
    why = "the goal requires (p o1), which no action adds and the observed state lacks"
    assert problem.unreachable_goal(frozenset({"(p o2)"})) == why
    # inside a trial that is "no plan", found without calling the planner (this command would fail)
    planner = make_planner(command="exit 3 {domain} {problem}")
    assert planner.plan(problem, frozenset({"(p o2)"})) is None
    assert planner.last_failure == why and planner.last_error is None


# -- grounding by relaxed reachability (issue 19) ---------------------------------------------------


def _both_groundings(name):
    from olisipo_pgm.pddl.grounding import ground
    from olisipo_pgm.pddl.reading import _read_up

    paths = bundled(name).pddl_paths()
    upp, rw = _read_up(*paths)
    return upp, ground(upp, *paths, rw.names, reachable=False), ground(upp, *paths, rw.names)


def _reference_reachable(instances, init):
    """Relaxed reachability over ground instances, written plainly: the reference of the lifted join."""
    reached = set(init)
    kept = set()
    changed = True
    while changed:
        changed = False
        for a in instances:
            new = []
            if all(lit.fact in reached for lit in a.start_conditions if lit.positive):
                new += [lit.fact for lit in a.start_effects if lit.positive]
                if all(lit.fact in reached for lit in a.overall_conditions + a.end_conditions if lit.positive):
                    kept.add(a.name)
                    new += [lit.fact for lit in a.end_effects if lit.positive]
            for f in new:
                if f not in reached:
                    reached.add(f)
                    changed = True
    return kept, reached


# the fast tier grounds one IPC problem; the others (2-6 s each, unified-planning's unfiltered grounding) are slow
REACHABILITY_CASES = ["sf3", "af3/p5", "delivery/w4_m3_g2", "skip_door/r2_w3", "ipc/depots/p01"] + [
    pytest.param(name, marks=pytest.mark.slow)
    for name in ("ipc/driverlog/p01", "ipc/floortile/p01", "ipc/matchcellar/p02", "ipc/rovers/p01",
                 "ipc/satellite/p02", "ipc/zenotravel/p01")]


@pytest.mark.parametrize("name", REACHABILITY_CASES)
def test_reachable_grounding_keeps_what_unified_planning_s_unfiltered_grounding_reaches(name):
    from unified_planning.plans import ActionInstance
    from unified_planning.shortcuts import CompilationKind, Compiler

    upp, full, pruned = _both_groundings(name)
    # unified-planning's grounder without its static pruning: every instance over the typed objects
    with Compiler(name="up_grounder", params={"prune_actions": False}) as grounder:
        res = grounder.compile(upp, CompilationKind.GROUNDING)
    up_names = set()
    for act in res.problem.actions:
        back = res.map_back_action_instance(ActionInstance(act))
        up_names.add(canonical_fact(back.action.name, (str(p) for p in back.actual_parameters)))
    assert set(full.actions) <= up_names
    # every instance of unified-planning's that is not statically impossible, as the pruned problem grounds it
    instances = [pruned.actions[n] for n in sorted(up_names) if n in pruned.actions]
    assert sorted(a.name for a in instances) == sorted(full.actions)
    kept, reached = _reference_reachable(instances, pruned.init)
    assert sorted(pruned.actions) == sorted(kept)
    assert pruned.reachable_facts == frozenset(reached)
    # the kept instances are the very same actions; the vocabulary of facts does not move
    assert all(pruned.actions[n] == full.actions[n] for n in pruned.actions)
    assert pruned.facts == full.facts and pruned.init == full.init and pruned.goal == full.goal


@pytest.mark.parametrize("name", ["ipc/depots/p01", "ipc/zenotravel/p01"])
def test_a_plan_validates_on_the_pruned_and_the_unpruned_grounding(name):
    from olisipo_pgm.planning import make_planner, validate_plan

    _, full, pruned = _both_groundings(name)
    assert len(pruned.actions) < len(full.actions)
    plan = make_planner("lpg", timeout=60).plan(full)
    assert plan is not None and all(step.action in pruned.actions for step in plan.steps)
    assert validate_plan(plan, pruned, up_check=False) == plan


def test_an_unreachable_instance_is_ground_on_demand_and_in_widened_tables(tmp_path):
    import pickle

    from olisipo_pgm.model import load_model

    d, p = _write(tmp_path, EITHER, EITHER_PROBLEM)
    prob = load_problem(d, p)
    far = "(board person1 plane1 city1)"
    assert far not in list(prob.actions) and far in prob.actions
    assert "(board person1 person1 city1)" not in prob.actions   # wrong type: no instance
    assert "(at person1 city1)" not in prob.reachable_facts
    # a world that may move the person to city1 makes that instance possible: the tables cover it
    widened = [a.name for a in prob.actions.widen({"(at person1 city1)", "(at plane1 city1)"})]
    assert widened == ["(board person1 plane1 city0)", far]
    m = tmp_path / "m.yaml"
    m.write_text("actions:\n  board: {success: 0.5}\nfacts:\n  (at person1 city1): {appear: 0.1}\n")
    assert load_model(m, prob).success(far) == 1.0     # the plane never reaches city1: never applicable
    m.write_text("actions:\n  board: {success: 0.5}\nfacts:\n  at: {appear: 0.1}\n")
    model = load_model(m, prob)
    assert model.success(far) == 0.5 and model.success("(board person1 plane1 city0)") == 0.5
    # from a state outside the reached facts the goal test judges the widened actions
    assert prob.unreachable_goal(frozenset({"(at person1 city1)", "(at plane1 city1)"})) is None
    assert pickle.loads(pickle.dumps(prob.actions))[far] == prob.actions[far]


def test_world_actions_are_the_reachable_ones_and_those_a_fact_the_world_may_make_true_enables(tmp_path):
    # the exact ceiling and olisipo-plus's rollouts iterate over these, not over the reachable actions alone
    from olisipo_pgm.model import load_model, world_actions
    from olisipo_pgm.optimal import MAX_STATES, _tables

    d, p = _write(tmp_path, EITHER, EITHER_PROBLEM)
    prob = load_problem(d, p)
    far = "(board person1 plane1 city1)"
    m = tmp_path / "m.yaml"
    m.write_text("actions:\n  board: {success: 0.5}\n")
    assert world_actions(prob, load_model(m, prob)) == list(prob.actions.values())
    m.write_text("actions:\n  board: {success: 0.5}\nfacts:\n  at: {appear: 0.1}\n")
    model = load_model(m, prob)
    names = [a.name for a in world_actions(prob, model)]
    assert far in names and far not in list(prob.actions) and names == sorted(names)
    assert far in {a.name for a in _tables(prob, model, MAX_STATES).actions}


def test_static_facts_and_reachability_prune_peg_solitaire_jumps(tmp_path):
    domain = """(define (domain peg) (:requirements :typing :durative-actions) (:types loc)
(:predicates (in-line ?x ?y ?z - loc) (occupied ?l - loc) (free ?l - loc))
(:durative-action jump :parameters (?from ?over ?to - loc) :duration (= ?duration 1)
 :condition (and (over all (in-line ?from ?over ?to)) (at start (occupied ?from)) (at start (occupied ?over))
                 (at start (free ?to)))
 :effect (and (at start (not (occupied ?from))) (at start (not (occupied ?over))) (at start (not (free ?to)))
              (at end (free ?from)) (at end (free ?over)) (at end (occupied ?to)))))"""
    # a row of 25 holes with two pegs at its head, and a row of 5 empty holes no peg can reach
    row = [f"l{i}" for i in range(25)]
    empty = [f"m{i}" for i in range(5)]
    lines = " ".join(f"(in-line {r[i]} {r[i + 1]} {r[i + 2]}) (in-line {r[i + 2]} {r[i + 1]} {r[i]})"
                     for r in (row, empty) for i in range(len(r) - 2))
    problem = (f"(define (problem p) (:domain peg) (:objects {' '.join(row + empty)} - loc)\n(:init {lines}"
               " (occupied l0) (occupied l1) " + " ".join(f"(free {x})" for x in row[2:] + empty)
               + ")\n(:goal (occupied l2)))")
    d, p = _write(tmp_path, domain, problem)
    prob = load_problem(d, p)
    # 27,000 instances over the objects, 52 in line (static facts), the 46 of the row with pegs (reachability)
    assert len(prob.actions) == 46
    assert "(jump l0 l1 l2)" in list(prob.actions) and "(jump m0 m1 m2)" not in list(prob.actions)
    assert "(jump m0 m1 m2)" in prob.actions      # still a possible instance, ground when named
    assert len(prob.facts) == 30 ** 3 + 60


def test_an_end_waiting_on_another_action_s_start_effect_is_kept(tmp_path):
    # a's start adds (p); b needs (p) to add (q); a's end waits for (q): a cycle through a's start
    domain = """(define (domain cyc) (:requirements :durative-actions)
(:predicates (p) (q) (done) (go))
(:durative-action a :parameters () :duration (= ?duration 5)
 :condition (and (at start (go)) (at end (q))) :effect (and (at start (p)) (at end (done))))
(:durative-action b :parameters () :duration (= ?duration 1)
 :condition (and (at start (p))) :effect (and (at end (q)))))"""
    d, p = _write(tmp_path, domain, "(define (problem c) (:domain cyc) (:init (go)) (:goal (done)))")
    assert sorted(load_problem(d, p).actions) == ["(a)", "(b)"]


# -- the ground-problem cache (issue 19) ---------------------------------------------------------------


def test_a_cached_problem_is_the_same_and_parses_unified_planning_s_problem_when_asked(tmp_path, monkeypatch):
    from olisipo_pgm.pddl import cache, loading

    folder = tmp_path / "cache"
    monkeypatch.setenv("OLISIPO_CACHE_DIR", str(folder))
    d, p = _write(tmp_path, EITHER, EITHER_PROBLEM)
    first = load_problem(d, p)
    assert len(list(folder.glob("*.pickle"))) == 1
    parses = []
    real = loading._read_up
    monkeypatch.setattr(loading, "_read_up", lambda *a: parses.append(a) or real(*a))
    again = load_problem(d, p)
    assert parses == []                                   # read from the cache: nothing parsed
    assert again == first
    assert dict(again.actions) == dict(first.actions) and again.reachable_facts == first.reachable_facts
    assert again.up_names == first.up_names and again.fact_index == first.fact_index
    assert "(board person1 plane1 city1)" in again.actions   # on-demand grounding survives the cache
    upp = again.up_problem                               # parsed now, once
    assert len(parses) == 1 and upp is again.up_problem and len(parses) == 1
    assert {a.name for a in upp.actions} == {a.name for a in first.up_problem.actions}
    # another copy of the same files is the same entry, with its own paths
    other = tmp_path / "elsewhere"
    other.mkdir()
    d2, p2 = _write(other, EITHER, EITHER_PROBLEM)
    moved = load_problem(d2, p2)
    assert (moved.domain_path, moved.problem_path) == (str(d2), str(p2)) and len(parses) == 1
    # an edited file is a new key; an unreadable entry is a miss, and is removed
    p.write_text(EITHER_PROBLEM.replace("city0 city1", "city0 city1 city2"))
    assert "(at plane1 city2)" in load_problem(d, p).facts
    assert len(list(folder.glob("*.pickle"))) == 2
    for f in folder.glob("*.pickle"):
        f.write_bytes(b"not a pickle")
    assert load_problem(d, p).objects["city2"] == "city"
    assert len(list(folder.glob("*.pickle"))) == 2 and not list(folder.glob("*.part"))
    assert cache.read_cached(folder, "0" * 64) is None


def test_the_cache_is_bounded_and_can_be_turned_off(tmp_path, monkeypatch):
    from olisipo_pgm.pddl import cache

    monkeypatch.setattr(cache, "MAX_ENTRIES", 2)
    folder = tmp_path / "cache"
    monkeypatch.setenv("OLISIPO_CACHE_DIR", str(folder))
    for k in range(4):
        sub = tmp_path / str(k)
        sub.mkdir()
        load_problem(*_write(sub, EITHER, EITHER_PROBLEM.replace("(problem z1)", f"(problem z{k})")))
    assert len(list(folder.glob("*.pickle"))) == 2
    monkeypatch.setenv("OLISIPO_CACHE_DIR", "off")
    assert cache.cache_dir() is None
    monkeypatch.delenv("OLISIPO_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert cache.cache_dir() == tmp_path / "xdg" / "olisipo_pgm" / "ground"


def test_a_problem_with_more_typed_atoms_than_the_limit_is_refused_before_any_is_built(tmp_path, monkeypatch):
    # 2,000 objects and a ternary predicate: 8 billion facts, refused in one line instead of never ending
    domain = """(define (domain big) (:requirements :typing :durative-actions) (:types obj)
(:predicates (near ?x ?y ?z - obj) (seen ?x - obj))
(:durative-action look :parameters (?x - obj) :duration (= ?duration 1)
 :condition (at start (near ?x ?x ?x)) :effect (at end (seen ?x))))"""
    objects = " ".join(f"o{i}" for i in range(2_000))
    problem = f"(define (problem p) (:domain big) (:objects {objects} - obj) (:init (near o0 o0 o0)) (:goal (seen o0)))"
    d, p = tmp_path / "d.pddl", tmp_path / "p.pddl"
    d.write_text(domain)
    p.write_text(problem)
    limit = r"8,000,002,000 facts .* more than the limit of 2,000,000; OLISIPO_MAX_FACTS"
    with pytest.raises(PDDLError, match=limit) as e:
        load_problem(d, p)
    assert str(e.value).startswith(str(p)) and "\n" not in str(e.value)
    monkeypatch.setenv("OLISIPO_MAX_FACTS", "100")
    small = tmp_path / "small.pddl"
    small.write_text(problem.replace(objects, "o0 o1 o2 o3 o4"))   # 130 facts
    with pytest.raises(PDDLError, match="130 facts"):
        load_problem(d, small)
    monkeypatch.setenv("OLISIPO_MAX_FACTS", "many")
    with pytest.raises(PDDLError, match="OLISIPO_MAX_FACTS: expected a whole number"):
        load_problem(d, small)


def test_a_plan_of_the_quantified_domain_passes_unified_planning_s_validator_too(tmp_path):
    # the ground conditions are ours; unified-planning's validator reads the quantifiers as written
    from olisipo_pgm.planning import make_planner

    durative = """(define (domain quant)
(:requirements :strips :typing :universal-preconditions :disjunctive-preconditions :durative-actions)
(:types area truck)
(:predicates (closer ?a ?b - area) (free ?a - area ?t - truck) (in ?a - area ?t - truck) (done))
(:durative-action load
 :parameters (?t - truck ?a - area) :duration (= ?duration 1)
 :condition (and (at start (free ?a ?t)) (at start (forall (?b - area) (imply (closer ?b ?a) (free ?b ?t)))))
 :effect (and (at start (not (free ?a ?t))) (at end (in ?a ?t))))
(:durative-action finish
 :parameters (?t - truck) :duration (= ?duration 1)
 :condition (at start (forall (?a - area) (in ?a ?t)))
 :effect (at end (done)))
)"""
    d, p = _write(tmp_path, durative, "(define (problem x) (:domain quant) (:objects a1 a2 - area t - truck)"
                  " (:init (closer a1 a2) (free a1 t) (free a2 t)) (:goal (done)))")
    problem = load_problem(d, p)
    plan = make_planner("tamer", timeout=60).plan(problem)     # validated by both checkers from :init
    assert sorted(s.action for s in plan.steps) == ["(finish t)", "(load t a1)", "(load t a2)"]
    assert plan.steps[-1].action == "(finish t)"
