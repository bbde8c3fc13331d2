"""Time-triggered plans: engines, LPG, plan files, commands, validation, replanning, caching."""

from __future__ import annotations

import re
import shlex
import sys
from fractions import Fraction
from pathlib import Path

import pytest

from olisipo_pgm.errors import InputError, PlanError, PlannerError
from olisipo_pgm.pddl import Happening, load_problem
from olisipo_pgm.planning import (PLANNERS, CachedPlanner, CommandPlanner, LPGPlanner, NoPlan, PlanFilePlanner,
                                  Planner, PlannerSpec, PlanStep, SupportsPlan, TimedPlan, UPPlanner,
                                  available_engines, default_planner, describe_planners, installed_planners, lpg_binary,
                                  make_planner, parse_plan_text, problem_from_state, read_plan_file,
                                  register_planner, sort_simultaneous_steps, up_verdict, validate_plan)
from olisipo_pgm.planning import check_timed_happenings

DATA = Path(__file__).parent / "data"
needs_lpg = pytest.mark.skipif(lpg_binary() is None, reason="up-lpg (the lpg extra) is not installed")
needs_aries = pytest.mark.skipif("aries" not in available_engines(), reason="up-aries is not installed")

AF3_PLAN = """\
; a hand-written AF3 plan
0.000: (maintain_machine m1) [1.000]
1.010: (go_to_machine m1 m2) [1.000]
2.020: (maintain_machine m2) [1.000]
3.030: (go_to_machine m2 m3) [1.000]
4.040: (maintain_machine m3) [1.000]
"""


@pytest.fixture(scope="module")
def toy():
    return load_problem(DATA / "toy" / "domain.pddl", DATA / "toy" / "problem.pddl")


def H(text: str) -> Happening:
    return Happening.parse(text)


# -- TimedPlan -----------------------------------------------------------------------------------


def test_timed_happenings_ties_ends_before_starts_then_plan_order(sf3):
    plan = TimedPlan((PlanStep(1.0, "(go_maintain_machine m3)", 1.0),
                      PlanStep(0.0, "(go_maintain_machine m2)", 1.0),
                      PlanStep(1.0, "(go_maintain_machine m1)", 1.0)), "t")
    got = [(t, str(h)) for t, h in plan.timed_happenings(sf3)]
    assert got == [(0.0, "start (go_maintain_machine m2)"),
                   (1.0, "end (go_maintain_machine m2)"),
                   (1.0, "start (go_maintain_machine m3)"),
                   (1.0, "start (go_maintain_machine m1)"),
                   (2.0, "end (go_maintain_machine m3)"),
                   (2.0, "end (go_maintain_machine m1)")]
    assert plan.order(sf3) == tuple(h for _, h in plan.timed_happenings(sf3))
    assert plan.makespan(sf3) == 2.0


def test_end_times_are_exact_decimals(toy):
    # 0.1 + 0.2 != 0.3 in binary floating point; the plan's decimals must still tie.
    plan = parse_plan_text("0.1: (slow) [2.2]\n2.3: (use_p)", toy)
    order = [str(h) for h in plan.order(toy)]
    assert order == ["start (slow)", "end (slow)", "(use_p)"]


def test_instantaneous_actions_in_the_order(toy):
    plan = parse_plan_text("0: (add_p) [1]\n1.5: (use_p)\n", toy)
    assert [str(h) for h in plan.order(toy)] == ["start (add_p)", "end (add_p)", "(use_p)"]
    assert plan.steps[1].duration is None
    assert plan.to_json() == [{"time": 0.0, "action": "(add_p)", "duration": 1.0},
                              {"time": 1.5, "action": "(use_p)", "duration": None}]


# -- engines ---------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["sf3", "af3"])
def test_tamer_plans_and_validates(load_bundled, name):
    problem = load_bundled(name)
    plan = make_planner("tamer").plan(problem)
    assert plan is not None and plan.source == "tamer"
    assert problem.run(plan.order(problem)).valid
    assert validate_plan(plan, problem) is plan


def test_default_planner_is_tamer():
    assert isinstance(make_planner(), UPPlanner) and make_planner().name == "tamer"


def test_tamer_replans_from_a_state(af3):
    state = frozenset({"(robot_at m2)", "(machine_is_working m1)", "(machine_is_working m2)",
                       "(machine_is_working m3)", "(machine_is_maintained m1)"})
    plan = make_planner("tamer").plan(af3, state)
    assert plan is not None
    assert af3.run(plan.order(af3), state=state).valid
    # from :init, robot_at m1 holds and m1 is not maintained: the replanned plan must not solve it
    assert not af3.run(plan.order(af3)).valid
    actions = {s.action for s in plan.steps}
    assert "(maintain_machine m1)" not in actions


def test_no_plan_returns_none(af3):
    # nothing works: no machine can be maintained
    assert make_planner("tamer").plan(af3, frozenset({"(robot_at m1)"})) is None


def test_replan_refuses_unknown_facts(af3):
    with pytest.raises(Exception, match="unknown fact"):
        make_planner("tamer").plan(af3, frozenset({"(robot_at m9)"}))


def test_problem_from_state_sets_every_boolean_fluent(af3):
    state = frozenset({"(robot_at m3)"})
    upp = problem_from_state(af3, state)
    true = {str(k) for k, v in upp.initial_values.items() if v.is_true()}
    assert true == {"robot_at(m3)"}
    # the original is untouched
    assert any(str(k) == "robot_at(m1)" and v.is_true() for k, v in af3.up_problem.initial_values.items())


def test_unknown_engine():
    with pytest.raises(PlannerError, match="unknown planner 'nope'"):
        make_planner("nope")


def test_one_source_only():
    with pytest.raises(PlannerError, match="one plan source"):
        make_planner("tamer", plan_file="x.plan")


def test_an_engine_refusal_in_the_child_is_raised_here_with_the_engines_limit(load_bundled, monkeypatch):
    # the error is raised in tamer's child process (forked from this one, so the patch holds there) and
    # raised again here; the patch gives tamer delivery's type hierarchy as written, not its ground encoding
    from olisipo_pgm.planning.up_engine import UPPlanner

    monkeypatch.setattr(UPPlanner, "_engine_problem", lambda self, request: (request.up_problem, None))
    problem = load_bundled("delivery/w4_m3_g2")
    with pytest.raises(PlannerError, match=r"planner tamer cannot solve .*type hierarchies \(machine - waypoint\),"
                                           r" a limit of tamer, not of the domain; use another planner"):
        make_planner("tamer", timeout=30).plan(problem)


@needs_aries
def test_aries_plans_af3(af3):
    plan = make_planner("aries").plan(af3)
    assert plan is not None and af3.run(plan.order(af3)).valid


@needs_lpg
@pytest.mark.parametrize("name", ["af3", "delivery/w4_m3_g2"])
def test_lpg_plans(load_bundled, name):
    problem = load_bundled(name)
    planner = make_planner("lpg")
    assert isinstance(planner, LPGPlanner)
    plan = planner.plan(problem)
    assert plan is not None and plan.source == "lpg"
    assert problem.run(plan.order(problem)).valid
    # the fixed seed makes LPG repeatable
    assert planner.plan(problem) == plan


@needs_lpg
def test_lpg_replans_delivery(load_bundled):
    problem = load_bundled("delivery/w4_m3_g2")
    plan = make_planner("lpg").plan(problem)
    order = plan.order(problem)
    # the first prefix after which nothing is executing: its state is a fair place to replan from
    k = next(k for k in range(1, len(order)) if not problem.run(order[:k], require_goal=False).executing)
    state = problem.run(order[:k], require_goal=False).state
    replan = make_planner("lpg").plan(problem, state)
    assert replan is not None
    assert problem.run(replan.order(problem), state=state).valid
    assert len(replan.steps) < len(plan.steps)


@needs_lpg
def test_lpg_crash_on_a_hopeless_state_is_no_plan(load_bundled):
    problem = load_bundled("delivery/w4_m3_g2")
    # every robot abandoned mid-move: no robot is anywhere (LPG-td dies on a signal here)
    state = frozenset(f for f in problem.init if not f.startswith("(robot_at"))
    assert make_planner("lpg").plan(problem, state) is None


# -- plan files ------------------------------------------------------------------------------------


def test_parse_plan_file_format(af3):
    plan = parse_plan_text(AF3_PLAN, af3, "af3.plan")
    assert [s.action for s in plan.steps][:2] == ["(maintain_machine m1)", "(go_to_machine m1 m2)"]
    assert plan.steps[0] == PlanStep(0.0, "(maintain_machine m1)", 1.0)
    assert [s.line for s in plan.steps] == [2, 3, 4, 5, 6]
    assert validate_plan(plan, af3) is plan


def test_parse_accepts_case_comments_and_lpg_stray_paren(af3):
    text = ("; LPG-td output\n\n0.0002:   (MAINTAIN_MACHINE M1) [1.0000])\n"
            "1.0008:   (GO_TO_MACHINE M1 M2) [1.0000]) ; moving\n")
    plan = parse_plan_text(text, af3)
    assert [(s.time, s.action, s.duration) for s in plan.steps] == [
        (0.0002, "(maintain_machine m1)", 1.0), (1.0008, "(go_to_machine m1 m2)", 1.0)]


def test_duration_optional(toy):
    plan = parse_plan_text("0: (add_p)\n1.01: (use_p)\n", toy)
    assert plan.steps[0].duration == 1.0  # fixed duration taken from the domain
    assert plan.steps[1].duration is None
    with pytest.raises(PlanError, match=r"expected a duration \[d\] for \(slow\)") as e:
        parse_plan_text("0: (slow)", toy, "s.plan")
    assert e.value.path == "s.plan" and e.value.line == 1


def test_variable_duration_in_bounds(toy):
    assert parse_plan_text("0: (slow) [3.5]", toy).steps[0].duration == 3.5
    with pytest.raises(PlanError, match=r"duration 7 of \(slow\): expected in \[2, 5\]") as e:
        parse_plan_text("\n0: (slow) [7]", toy, "s.plan")
    assert e.value.line == 2


@pytest.mark.parametrize("text, line, what", [
    ("0: (add_p) [1]\nbanana\n", 2, "malformed plan line"),
    ("0: (add_p) [1]\n\n; c\n1 (add_p) [1]\n", 4, "malformed plan line"),
    ("0: add_p [1]\n", 1, "malformed plan line"),
    ("0: (add_p) [x]\n", 1, "malformed plan line"),
    ("0: () [1]\n", 1, "expected an action"),
    ("0: (add_p) [1]\n1: (fly_away) [1]\n", 2, "unknown action (fly_away)"),
    ("0: (add_p extra) [1]\n", 1, "action schema add_p has no instance (add_p extra)"),
    ("-1: (add_p) [1]\n", 1, "negative start time"),
])
def test_malformed_plan_lines(toy, text, line, what):
    with pytest.raises(PlanError) as e:
        parse_plan_text(text, toy, "bad.plan")
    assert what in str(e.value)
    assert e.value.path == "bad.plan" and e.value.line == line
    assert str(e.value).startswith(f"bad.plan:{line}:")


def test_missing_plan_file(af3, tmp_path):
    missing = tmp_path / "none.plan"
    with pytest.raises(PlanError, match="no such file") as e:
        read_plan_file(missing, af3)
    assert e.value.path == str(missing)


def test_plan_file_planner(af3, tmp_path):
    f = tmp_path / "af3.plan"
    f.write_text(AF3_PLAN)
    planner = make_planner(plan_file=f)
    assert isinstance(planner, PlanFilePlanner)
    plan = planner.plan(af3)
    assert plan.source == str(f) and len(plan.steps) == 5
    with pytest.raises(PlannerError, match="cannot replan from an observed state"):
        planner.plan(af3, af3.init)


# -- validation ------------------------------------------------------------------------------------


def test_plan_that_misses_the_goal(af3, tmp_path):
    f = tmp_path / "short.plan"
    f.write_text("\n".join(AF3_PLAN.splitlines()[:3]) + "\n")
    with pytest.raises(PlanError, match=r"invalid plan: goal not reached: \(machine_is_maintained m2\)"
                       r" \(machine_is_maintained m3\)") as e:
        make_planner(plan_file=f).plan(af3)
    assert e.value.path == str(f)


def test_plan_with_a_failing_happening_names_it_and_its_line(af3, tmp_path):
    f = tmp_path / "bad.plan"
    # maintaining m2 before going there
    f.write_text("0: (maintain_machine m1) [1]\n1.01: (maintain_machine m2) [1]\n")
    with pytest.raises(PlanError) as e:
        make_planner(plan_file=f).plan(af3)
    msg = str(e.value)
    assert msg.startswith(f"{f}:2: invalid plan: happening 3 at time 1.01 fails:")
    assert "start (maintain_machine m2): condition (robot_at m2) does not hold" in msg


def test_plan_breaking_an_over_all_condition(toy):
    plan = parse_plan_text("0: (add_p) [1]\n1.01: (over_p) [1]\n1.5: (del_p) [1]\n", toy, "o.plan")
    with pytest.raises(PlanError, match=r"breaks over-all condition \(p\) of \(over_p\)") as e:
        validate_plan(plan, toy)
    assert e.value.line == 3


def test_simultaneous_dependent_happenings_refused_by_pddl21_timing(af3):
    # the deterministic order is fine, but PDDL 2.1 needs an epsilon between dependent happenings
    text = AF3_PLAN.replace("1.010", "1.000").replace("2.020", "2.000")
    plan = parse_plan_text(text, af3, "tie.plan")
    assert af3.run(plan.order(af3)).valid
    # conditions at a time point hold before it: (robot_at m2), added by the end of go_to_machine at 2,
    # is not there for the start of maintain_machine at 2; unified-planning agrees
    with pytest.raises(PlanError, match=r"at time 2 fails: start \(maintain_machine m2\): condition"
                       r" \(robot_at m2\) does not hold") as e:
        validate_plan(plan, af3)
    assert e.value.line == 4
    assert up_verdict(plan, af3) is not None


def test_validate_from_a_state(af3):
    state = frozenset({"(robot_at m3)", "(machine_is_working m3)", "(machine_is_maintained m1)",
                       "(machine_is_maintained m2)"})
    plan = parse_plan_text("0: (maintain_machine m3) [1]", af3, "one.plan")
    assert validate_plan(plan, af3, state) is plan
    with pytest.raises(PlanError, match=r"condition \(robot_at m3\) does not hold"):
        validate_plan(plan, af3)


# -- commands --------------------------------------------------------------------------------------


def _fake_planner(tmp_path: Path, body: str) -> str:
    script = tmp_path / "fake_planner.py"
    script.write_text(body)
    return f"{shlex.quote(sys.executable)} {shlex.quote(str(script))}"


def test_command_planner_reads_the_last_plan_on_stdout(af3, tmp_path):
    # an anytime planner printing a worse plan first, with noise around
    body = ("import sys\n"
            "d, p = sys.argv[1:3]\n"
            "assert d.endswith('domain.pddl') and p.endswith('.pddl')\n"
            "print('Parsing...')\n"
            "print('; Plan found with metric 9')\n"
            "print('0.0: (go_to_machine m1 m2) [1.0]')\n"
            "print('; Plan found with metric 5')\n"
            f"print({AF3_PLAN!r})\n"
            "print('; done')\n")
    cmd = _fake_planner(tmp_path, body) + " {domain} {problem}"
    planner = make_planner(command=cmd)
    assert isinstance(planner, CommandPlanner)
    plan = planner.plan(af3)
    assert len(plan.steps) == 5 and plan.source == cmd


def test_command_planner_with_plan_file_and_replanning(af3, tmp_path):
    # the fake planner reads the (re-initialised) problem it is given and plans for where the robot is
    body = ("import re, sys\n"
            "d, p, out = sys.argv[1:4]\n"
            "text = open(p).read().lower()\n"
            "m = re.search(r'\\(robot_at (m\\d)\\)', text)\n"
            "here = m.group(1)\n"
            "open(out, 'w').write(f'0: (maintain_machine {here}) [1]\\n')\n")
    cmd = _fake_planner(tmp_path, body) + " {domain} {problem} {plan}"
    state = frozenset({"(robot_at m2)", "(machine_is_working m2)", "(machine_is_maintained m1)",
                       "(machine_is_maintained m3)"})
    plan = make_planner(command=cmd).plan(af3, state)
    assert [s.action for s in plan.steps] == ["(maintain_machine m2)"]
    # from :init the same planner's plan does not reach the goal: refused
    with pytest.raises(PlanError, match="goal not reached"):
        make_planner(command=cmd).plan(af3)


def test_command_planner_no_plan_and_failure(af3, tmp_path):
    quiet = _fake_planner(tmp_path, "print('no solution')\n") + " {domain} {problem}"
    assert make_planner(command=quiet).plan(af3) is None
    crash = _fake_planner(tmp_path, "import sys\nsys.stderr.write('boom\\n')\nsys.exit(3)\n")
    with pytest.raises(PlannerError, match="failed with status 3: boom"):
        make_planner(command=crash + " {domain} {problem}").plan(af3)


def test_command_template_needs_fields():
    with pytest.raises(PlannerError, match=r"expected a \{problem\} field"):
        make_planner(command="popf {domain}")
    with pytest.raises(PlannerError, match="bad template"):
        make_planner(command="popf {domain} {problem} {nope}")


@needs_lpg
def test_command_planner_runs_lpg(load_bundled):
    problem = load_bundled("delivery/w4_m3_g2")
    cmd = shlex.quote(lpg_binary()) + " -o {domain} -f {problem} -n 1 -seed 1 -out {plan}"
    plan = make_planner(command=cmd).plan(problem)
    assert plan is not None and problem.run(plan.order(problem)).valid


# -- cache -----------------------------------------------------------------------------------------


class _Counting:
    name = "counting"

    def __init__(self, inner):
        self.inner = inner
        self.n = 0

    def plan(self, problem, state=None):
        self.n += 1
        return self.inner.plan(problem, state)


def test_cached_planner(af3, sf3):
    inner = _Counting(make_planner("tamer"))
    cached = CachedPlanner(inner)
    p1 = cached.plan(af3)
    assert cached.plan(af3) is p1
    state = frozenset({"(robot_at m2)", "(machine_is_working m2)", "(machine_is_working m3)",
                       "(machine_is_maintained m1)"})
    p2 = cached.plan(af3, set(state))  # any iterable of facts, keyed as a frozenset
    assert cached.plan(af3, state) is p2 and p2 is not p1
    cached.plan(sf3)
    assert (cached.calls, cached.hits, cached.misses, inner.n) == (5, 2, 3, 3)
    assert cached.name == "counting"
    # "no plan" is cached too
    none_state = frozenset({"(robot_at m1)"})
    assert cached.plan(af3, none_state) is None and cached.plan(af3, none_state) is None
    assert inner.n == 4


# -- the planner base ------------------------------------------------------------------------------


class _Fixed(Planner):
    """An adapter that returns a fixed plan text, as a planner would print it."""

    def __init__(self, text, sort=False, timeout=None):
        super().__init__(timeout)
        self.text = text
        self.name = "fixed"
        self.sort_simultaneous = sort

    def _plan(self, request):
        if self.text is None:
            return NoPlan("fixed: nothing to say")
        return parse_plan_text(self.text, request.problem, self.name)


def test_the_base_validates_every_adapter(af3):
    # an adapter that never calls validate_plan still cannot return an invalid plan
    bad = _Fixed("0: (maintain_machine m2) [1]\n")
    with pytest.raises(PlanError, match=r"condition \(robot_at m2\) does not hold"):
        bad.plan(af3)
    assert bad.plan(af3, in_trial=True) is None
    assert "robot_at m2" in bad.last_failure and bad.calls == 2 and bad.seconds > 0
    good = _Fixed(AF3_PLAN)
    assert len(good.plan(af3).steps) == 5 and good.last_failure is None


def test_no_plan_carries_its_reason(af3):
    p = _Fixed(None)
    assert p.plan(af3) is None and p.last_failure == "fixed: nothing to say"


def test_the_base_sorts_simultaneous_steps_only_when_asked(toy):
    text = "0: (slow) [2]\n0: (add_p) [1]\n1.01: (over_p) [1]\n2.1: (use_p)\n"
    kept = _Fixed(text).plan(toy)
    assert [s.action for s in kept.steps][:2] == ["(slow)", "(add_p)"]
    ordered = _Fixed(text, sort=True).plan(toy)
    assert [s.action for s in ordered.steps][:2] == ["(add_p)", "(slow)"]
    assert sort_simultaneous_steps(kept) == ordered


def test_the_base_refuses_unknown_facts_before_planning(af3):
    p = _Fixed(AF3_PLAN)
    with pytest.raises(InputError, match=r"unknown fact \(robot_at m9\)"):
        p.plan(af3, frozenset({"(robot_at m9)"}))
    assert p.calls == 0


def test_tolerant_wrapper_turns_failures_into_no_plan(af3, tmp_path):
    crash = _fake_planner(tmp_path, "import sys\nsys.stderr.write('boom\\n')\nsys.exit(3)\n")
    planner = make_planner(command=crash + " {domain} {problem}")
    with pytest.raises(PlannerError):
        planner.plan(af3)
    tolerant = planner.tolerant()
    assert isinstance(tolerant, SupportsPlan) and tolerant.name == planner.name
    assert tolerant.plan(af3) is None
    assert "failed with status 3: boom" in tolerant.last_failure
    # a cache over it keeps the reason with the answer
    cached = CachedPlanner(tolerant)
    assert cached.plan(af3) is None and cached.plan(af3) is None
    assert cached.hits == 1 and "boom" in cached.last_failure


def test_timestamps_of_the_public_step_accessor(toy):
    plan = parse_plan_text("0.1: (slow) [2.2]\n2.3: (use_p)", toy)
    got = [(x.time, str(x.happening), x.step) for x in plan.happenings(toy)]
    assert got == [(Fraction(1, 10), "start (slow)", 0), (Fraction(23, 10), "end (slow)", 0),
                   (Fraction(23, 10), "(use_p)", 1)]
    assert plan.order(toy) == tuple(x.happening for x in plan.happenings(toy))


# -- the default planner ---------------------------------------------------------------------------

HIERARCHY = DATA / "hierarchy"


@needs_lpg
def test_default_planner_is_lpg_where_tamer_cannot_read_a_type_hierarchy():
    problem = load_problem(HIERARCHY / "domain.pddl", HIERARCHY / "problem.pddl")
    name, because = default_planner(problem)
    assert name == "lpg"
    assert "tamer" in because and "type hierarchies (truck - vehicle)" in because
    plan = make_planner(name).plan(problem)
    assert plan is not None and [s.action for s in plan.steps] == ["(drive t1 home depot)"]
    # named, tamer plans the hierarchy through the problem's ground encoding: the same plan, validated
    tamer = make_planner("tamer").plan(problem)
    assert [s.action for s in tamer.steps] == ["(drive t1 home depot)"]


def test_default_planner_stays_tamer_on_flat_types_or_without_lpg(sf3, af3, monkeypatch):
    from olisipo_pgm import planning

    assert default_planner(sf3) == default_planner(af3) == ("tamer", None)
    toy = load_problem(DATA / "toy" / "domain.pddl", DATA / "toy" / "problem.pddl")
    assert default_planner(toy) == ("tamer", None)
    monkeypatch.setattr(planning.lpg, "lpg_binary", lambda: None)
    problem = load_problem(HIERARCHY / "domain.pddl", HIERARCHY / "problem.pddl")
    assert default_planner(problem) == ("tamer", None)   # tamer's own message then names the limit


def test_a_plan_metric_does_not_block_the_default_planner(tmp_path):
    # every IPC file says (:metric minimize (total-time)); Olisipo never needs an optimal plan (issue 19)
    from olisipo_pgm.planning.up_engine import _engine_limit

    toy = DATA / "toy"
    text = (toy / "problem.pddl").read_text().rstrip()
    assert text.endswith(")")
    p = tmp_path / "problem.pddl"
    p.write_text(text[:-1] + "\n  (:metric minimize (total-time)))\n")
    problem = load_problem(toy / "domain.pddl", p)
    assert "MAKESPAN" in problem.up_problem.kind.features
    assert default_planner(problem) == ("tamer", None)
    plan = make_planner("tamer").plan(problem)
    assert plan is not None
    # what does block an engine is named: a feature unified-planning says the engine lacks
    problem_h = load_problem(HIERARCHY / "domain.pddl", HIERARCHY / "problem.pddl")
    assert "type hierarchies (truck - vehicle)" in _engine_limit("tamer", problem_h.up_problem, problem_h)


# -- the registry ----------------------------------------------------------------------------------


def test_registry_lists_every_source_and_what_is_installed():
    assert {"tamer", "aries", "lpg", "file", "command"} <= set(PLANNERS)
    installed = installed_planners()
    assert "tamer" in installed and "file" not in installed and "command" not in installed
    assert ("aries" in installed) == ("aries" in available_engines())
    text = describe_planners()
    for name in ("tamer", "aries", "lpg"):
        assert name in text
    if "aries" not in installed:
        assert "aries (not installed: pip install up-aries)" in text


def test_a_registered_planner_that_is_not_installed(monkeypatch):
    from olisipo_pgm import planning

    monkeypatch.setitem(planning.PLANNERS._entries, "ghost", PlannerSpec(
        "ghost", "olisipo_pgm.planning:UPPlanner", "a planner nobody has", installed=lambda: False,
        install="pip install ghost"))
    with pytest.raises(PlannerError, match=r"planner ghost is not installed: pip install ghost;"
                                           r" installed: .*tamer"):
        make_planner("ghost")
    assert "ghost (not installed: pip install ghost)" in describe_planners()


def test_register_planner_refuses_a_taken_name(monkeypatch):
    from olisipo_pgm import planning

    monkeypatch.setattr(planning.PLANNERS, "_entries", dict(planning.PLANNERS._entries))
    register_planner("mine", "tests.test_planning:_Fixed", "mine")
    register_planner("mine", "tests.test_planning:_Fixed", "mine again")  # same target: fine
    with pytest.raises(PlannerError, match="taken"):
        register_planner("mine", "olisipo_pgm.planning:LPGPlanner", "another")
    with pytest.raises(PlannerError, match="unknown planner 'file'"):
        make_planner("file")


def test_planner_timeout_must_be_positive():
    with pytest.raises(PlannerError, match="positive number of seconds"):
        make_planner("tamer", timeout=0)


# -- failing planners (issue 8) --------------------------------------------------------------------


def _fake_lpg(tmp_path: Path, monkeypatch, body: str) -> None:
    """Put a fake LPG binary (a Python script) where LPGPlanner looks for it."""
    from olisipo_pgm import planning

    script = tmp_path / "lpg"
    script.write_text(f"#!{sys.executable}\n" + body)
    script.chmod(0o755)
    monkeypatch.setattr(planning.lpg, "lpg_binary", lambda: str(script))


def test_lpg_no_solution_plan_file_is_no_plan(af3, tmp_path, monkeypatch):
    # what LPG-td 1.4 writes when the goals cannot be reached
    _fake_lpg(tmp_path, monkeypatch,
              "import sys\nout = sys.argv[sys.argv.index('-out') + 1]\n"
              "open(out, 'w').write('\\n; Version LPG-td-1.4\\n; NrActions 0\\n\\n\\nno solution')\n"
              "print('Goals of the planning problem can not be reached.')\nsys.exit(1)\n")
    planner = LPGPlanner()
    assert planner.plan(af3) is None
    assert planner.last_failure == "planner lpg: no solution"


def test_lpg_segfault_is_no_plan_with_its_reason(af3, tmp_path, monkeypatch):
    _fake_lpg(tmp_path, monkeypatch,
              "import os, signal\nprint('Computing mutex...', flush=True)\nos.kill(os.getpid(), signal.SIGSEGV)\n")
    planner = LPGPlanner()
    assert planner.plan(af3) is None
    assert planner.last_failure.startswith("planner lpg died on SIGSEGV without a plan")
    assert "Computing mutex" in planner.last_failure


def test_lpg_gets_absolute_paths(af3, tmp_path, monkeypatch):
    _fake_lpg(tmp_path, monkeypatch,
              "import os, sys\nargs = sys.argv\n"
              "assert os.path.isabs(args[args.index('-o') + 1]) and os.path.isabs(args[args.index('-f') + 1])\n"
              "open(args[args.index('-out') + 1], 'w').write('0: (maintain_machine m1) [1]\\n"
              "1.01: (go_to_machine m1 m2) [1]\\n2.02: (maintain_machine m2) [1]\\n"
              "3.03: (go_to_machine m2 m3) [1]\\n4.04: (maintain_machine m3) [1]\\n')\n")
    assert len(LPGPlanner().plan(af3).steps) == 5


def test_command_planner_gets_absolute_paths(tmp_path, monkeypatch):
    import shutil

    for f in ("domain.pddl", "problem.pddl"):
        shutil.copy(DATA / "toy" / f, tmp_path / f)
    monkeypatch.chdir(tmp_path)
    problem = load_problem("domain.pddl", "problem.pddl")   # relative paths
    body = ("import os, sys\n"
            "assert all(os.path.isabs(a) and os.path.isfile(a) for a in sys.argv[1:3]), sys.argv\n"
            "print('0: (add_p) [1]')\nprint('1.01: (over_p) [1]')\nprint('1.02: (use_p)')\n")
    plan = make_planner(command=_fake_planner(tmp_path, body) + " {domain} {problem}").plan(problem)
    assert [s.action for s in plan.steps] == ["(add_p)", "(over_p)", "(use_p)"]


def test_command_planner_timeout_is_no_plan_with_its_reason(af3, tmp_path):
    slow = _fake_planner(tmp_path, "import time\ntime.sleep(30)\n") + " {domain} {problem}"
    planner = make_planner(command=slow, timeout=0.5)
    assert planner.plan(af3) is None
    assert "timed out after 0.5 s" in planner.last_failure


def test_command_planner_killed_by_a_signal_is_no_plan_with_its_reason(af3, tmp_path):
    body = "import os, signal\nos.kill(os.getpid(), signal.SIGSEGV)\n"
    # exec: the shell is replaced by the planner, so the signal reaches the return code
    planner = make_planner(command="exec " + _fake_planner(tmp_path, body) + " {domain} {problem}")
    assert planner.plan(af3) is None
    assert "died on SIGSEGV" in planner.last_failure


# -- simultaneous happenings (issue 8: Match Cellar) -----------------------------------------------

MATCH_DOMAIN = """(define (domain matchcellar)
(:requirements :typing :durative-actions)
(:types match fuse)
(:predicates (handfree) (unused ?m - match) (light ?m - match) (mended ?f - fuse))
(:durative-action light_match
 :parameters (?m - match)
 :duration (= ?duration 8)
 :condition (and (at start (unused ?m)))
 :effect (and (at start (not (unused ?m))) (at start (light ?m)) (at end (not (light ?m)))))
(:durative-action mend_fuse
 :parameters (?f - fuse ?m - match)
 :duration (= ?duration 5)
 :condition (and (at start (handfree)) (over all (light ?m)))
 :effect (and (at start (not (handfree))) (at end (mended ?f)) (at end (handfree))))
)"""

MATCH_PROBLEM = """(define (problem mc1) (:domain matchcellar)
(:objects match0 - match fuse0 - fuse)
(:init (handfree) (unused match0))
(:goal (mended fuse0)))"""


@pytest.fixture(scope="module")
def match_cellar(tmp_path_factory):
    d = tmp_path_factory.mktemp("mc")
    (d / "domain.pddl").write_text(MATCH_DOMAIN)
    (d / "p.pddl").write_text(MATCH_PROBLEM)
    return load_problem(d / "domain.pddl", d / "p.pddl")


def test_an_end_does_not_break_the_invariant_of_an_action_ending_with_it(match_cellar):
    # tamer's plan: the match burns out exactly when the fuse is mended; unified-planning's validator
    # accepts it, ours rejected it (ends at one time were run in name order)
    plan = parse_plan_text("0.000: (light_match match0) [8.000]\n3.000: (mend_fuse fuse0 match0) [5.000]",
                           match_cellar, "mc.plan")
    assert validate_plan(plan, match_cellar) is plan
    order = [str(h) for h in plan.order(match_cellar)]
    assert order.index("end (mend_fuse fuse0 match0)") < order.index("end (light_match match0)")
    # the order every stage reads is valid under the sequential semantics too
    assert match_cellar.run(plan.order(match_cellar)).valid
    assert up_verdict(plan, match_cellar) is None


def test_a_start_needs_its_invariant_after_its_point(match_cellar):
    # mend_fuse starting when the match burns out: its over-all (light match0) fails on (8, 13)
    plan = parse_plan_text("0: (light_match match0) [8]\n8: (mend_fuse fuse0 match0) [5]", match_cellar, "x")
    with pytest.raises(PlanError, match=r"breaks over-all condition \(light match0\)"):
        validate_plan(plan, match_cellar)
    assert up_verdict(plan, match_cellar) is not None


@pytest.mark.parametrize("text", [
    "0: (light_match match0) [8]\n3: (mend_fuse fuse0 match0) [5]",
    "0: (light_match match0) [8]\n2: (mend_fuse fuse0 match0) [5]",
    "0: (light_match match0) [8]\n0: (mend_fuse fuse0 match0) [5]",
    "0: (light_match match0) [8]\n8: (mend_fuse fuse0 match0) [5]",
    "0: (light_match match0) [8]\n4: (mend_fuse fuse0 match0) [5]",
    "0: (mend_fuse fuse0 match0) [5]",
    "0: (light_match match0) [8]\n0.5: (mend_fuse fuse0 match0) [5]\n1: (mend_fuse fuse0 match0) [5]",
])
def test_our_validator_agrees_with_unified_planning(match_cellar, text):
    plan = parse_plan_text(text, match_cellar, "x")
    ours = check_timed_happenings(plan.happenings(match_cellar), match_cellar)
    assert (ours is None) == (up_verdict(plan, match_cellar) is None), ours


def test_our_validator_agrees_with_unified_planning_on_af3(af3):
    base = AF3_PLAN
    for text in (base, base.replace("1.010", "1.000"), base.replace("1.010", "1.000").replace("2.020", "2.000"),
                 base.replace("1.010", "0.500")):
        plan = parse_plan_text(text, af3, "x")
        ours = check_timed_happenings(plan.happenings(af3), af3)
        assert (ours is None) == (up_verdict(plan, af3) is None), (text, ours)


def test_tamer_plans_a_type_hierarchy_through_the_ground_encoding_and_nothing_else():
    # issue 8: up-tamer declares flat types only (TypeCheckingError / RedefinitionError on DriverLog,
    # Depots, Elevators); it now gets the ground encoding there, and the problem as written elsewhere
    from olisipo_pgm.data import bundled
    from olisipo_pgm.planning.base import PlanRequest
    from olisipo_pgm.planning.validation import validate_plan

    problem = load_problem(*bundled("ipc/driverlog/p01").pddl_paths())
    tamer = make_planner("tamer")
    upp, names = tamer._engine_problem(PlanRequest(problem, None))
    assert names is not None and not upp.kind.has_hierarchical_typing()
    assert sorted(names.values()) == sorted(problem.actions)
    plan = tamer.plan(problem)
    validate_plan(plan, problem, up_check=True)     # ours and unified-planning's, on the problem as written
    flat = load_problem(*bundled("sf3").pddl_paths())
    assert tamer._engine_problem(PlanRequest(flat, None))[1] is None    # the reproduction's path is unchanged


def test_the_ground_encoding_asks_over_all_conditions_from_the_start_unless_the_action_makes_them():
    from olisipo_pgm.planning.ground_encoding import ground_encoding
    from olisipo_pgm.pddl.vocabulary import Action, GroundProblem, Literal

    def lit(f, pos=True):
        return Literal(f, pos)

    work = Action("(work)", "work", (), True, (2.0, 2.0), (lit("(ready)"),), (lit("(busy)"), lit("(ready)")), (),
                  (lit("(busy)"),), (lit("(done)"),))
    problem = GroundProblem("p", "d", ("(busy)", "(done)", "(ready)"), {"(work)": work}, frozenset({"(ready)"}),
                            (lit("(done)"),), {}, {}, {}, "d.pddl", "p.pddl", None)
    enc = ground_encoding(problem)
    act = enc.template.action("action0")
    fact = {f: str(x()) for f, x in enc.fluents.items()}
    opens = {str(c): i.is_left_open() for i, cs in act.conditions.items() for c in cs if i.lower != i.upper}
    assert opens == {fact["(busy)"]: True, fact["(ready)"]: False}     # busy: its own start effect makes it
    assert enc.names == {"action0": "(work)"} and float(act.duration.lower.constant_value()) == 2.0
    init = enc.problem(frozenset({"(ready)", "(unknown)"}))
    assert [str(k) for k, v in init.initial_values.items() if v.bool_constant_value()] == [fact["(ready)"]]


# -- resource limits (issue 13) ----------------------------------------------------------------------


def test_a_command_planner_out_of_memory_is_no_plan_with_the_limit(af3):
    hog = f"{shlex.quote(sys.executable)} -c 'x = bytearray(10 ** 9)' {{domain}} {{problem}}"
    planner = make_planner(command=hog, memory_mib=200)
    assert planner.memory_mib == 200
    assert planner.plan(af3) is None
    assert planner.last_failure == f"planner command {hog!r}: ran out of memory (limit 200 MiB)"
    # the same command under no limit gets its gigabyte and prints no plan: the limit made the difference
    free = make_planner(command=hog, memory_mib=None)
    assert free.plan(af3) is None and "ran out of memory" not in free.last_failure


def test_tamer_runs_in_a_child_process_with_the_same_plan(af3):
    from olisipo_pgm.planning import PlanRequest

    planner = make_planner("tamer")
    assert planner.memory_mib == 2048
    request = PlanRequest(af3, None)
    in_child, here = planner._plan(request), planner._solve(request)
    assert isinstance(in_child, TimedPlan)
    assert sort_simultaneous_steps(in_child) == sort_simultaneous_steps(here)


@pytest.mark.slow   # 4-10 s; the command planner's memory limit is tested in the fast tier
def test_tamer_out_of_memory_is_no_plan_with_the_limit(tmp_path):
    # g and (not g) in the goal: tamer's search grows without bound (20 GB in issue 13's probe); the
    # loader refuses such a goal, so tamer is handed unified-planning's reading of the file directly
    import dataclasses

    from unified_planning.io import PDDLReader

    from olisipo_pgm.data import bundled

    b = bundled("sf3")
    text = Path(b.problem).read_text().replace("(machine_is_maintained m3)",
                                               "(machine_is_maintained m3) (not (machine_is_maintained m3))")
    (tmp_path / "p.pddl").write_text(text)
    problem = dataclasses.replace(load_problem(*b.pddl_paths()),
                                  up_problem=PDDLReader().parse_problem(str(b.domain), str(tmp_path / "p.pddl")))
    planner = UPPlanner("tamer", timeout=120, memory_mib=200)
    assert planner.plan(problem) is None
    assert planner.last_failure == "planner tamer: ran out of memory (limit 200 MiB)"
    # the process that ran out ended itself; the next call gets a fresh one
    assert planner.process(problem).pid is None


def test_the_planner_process_serves_every_call_on_its_problem_and_is_replaced_when_gone(af3, sf3):
    import os
    import signal

    planner = make_planner("tamer")
    first = planner.plan(af3)
    proc = planner.process(af3)
    state = af3.successor(af3.init, first.order(af3)[0])
    assert planner.plan(af3, state) is not None and planner.plan(af3) == first
    assert proc.forks == 1 and proc.pid is not None
    os.kill(proc.pid, signal.SIGKILL)   # from outside, between calls
    while Path(f"/proc/{proc.pid}/stat").read_text().split(")")[-1].split()[0] != "Z":
        pass   # dead, not yet reaped: the next call reaps it
    assert planner.plan(af3) == first and proc.forks == 2
    assert planner.plan(sf3) is not None and planner.process(sf3) is not proc
    planner.close()
    assert proc.pid is None


def test_tamer_timeout_is_enforced_by_killing_its_process(af3):
    planner = UPPlanner("tamer", timeout=1e-3)
    assert planner.plan(af3) is None
    assert planner.last_failure == "planner tamer: timed out after 0.001 s"


def test_memory_limit_must_be_positive():
    for bad in (0, -1, float("nan"), float("inf")):
        with pytest.raises(PlannerError, match="memory limit"):
            UPPlanner("tamer", memory_mib=bad)
    assert UPPlanner("tamer", memory_mib=None).memory_mib is None


# -- our validator against unified-planning's, on many small plans (issue 13) ----------------------


def _mutants(plan: TimedPlan, problem, rng, k: int) -> list[TimedPlan]:
    """``plan`` and ``k`` mutants of it: a dropped step, two steps' times swapped, a start moved, a
    variable duration changed within its bounds (unified-planning is given a fixed duration's value)."""
    out = [plan]
    steps = plan.steps
    for n in range(k):
        s = list(steps)
        kind = n % 4
        a = rng.randrange(len(s))
        if kind == 0 and len(s) > 1:
            del s[a]
        elif kind == 1 and len(s) > 1:
            b = rng.choice([i for i in range(len(s)) if i != a])
            s[a], s[b] = (PlanStep(s[b].time, s[a].action, s[a].duration),
                          PlanStep(s[a].time, s[b].action, s[b].duration))
        elif kind == 3 and problem.actions[s[a].action].duration[0] < problem.actions[s[a].action].duration[1]:
            lo, hi = problem.actions[s[a].action].duration
            s[a] = PlanStep(s[a].time, s[a].action, round(rng.uniform(lo, hi), 3))
        else:
            s[a] = PlanStep(max(0.0, s[a].time + rng.choice([-1.0, -0.5, 0.5, 1.0])), s[a].action, s[a].duration)
        out.append(TimedPlan(tuple(s), "mutant"))
    return out


def _unchecked_by_up(reason: str | None) -> bool:
    """unified-planning's validator checks an over-all condition at the points inside the interval,
    not right after the start: a start whose own invariant is false just after it passes there.
    PDDL 2.1 (and VAL) refuse it; so do we (docs/MODEL.md section 9.2)."""
    m = reason is not None and re.match(r"start (\(.*?\)): breaks over-all condition .* of (\(.*\))$", reason)
    return bool(m) and m.group(1) == m.group(2)


@pytest.mark.parametrize("name", ["sf3", "af3", "skip_door/r1_w3", "ipc/depots/p01", "ipc/driverlog/p01",
                                  "ipc/rovers/p01", "ipc/satellite/p01", "delivery/w4_m3_g2"])
def test_our_validator_agrees_with_unified_planning_on_mutated_plans(load_bundled, name):
    import random

    from olisipo_pgm.data import bundled

    b = bundled(name)
    if b.planner == "lpg" and lpg_binary() is None:
        pytest.skip("up-lpg (the lpg extra) is not installed")
    problem = load_bundled(name)
    plan = make_planner(b.planner).plan(problem)
    verdicts = []
    for m in _mutants(plan, problem, random.Random(name), 11):
        try:
            planned = m.happenings(problem)
        except PlanError:
            continue
        ours = check_timed_happenings(planned, problem)
        if _unchecked_by_up(None if ours is None else ours[1]):
            continue
        theirs = up_verdict(m, problem)
        assert (ours is None) == (theirs is None), (m.steps, ours, theirs)
        verdicts.append(ours is None)
    assert verdicts[0] and not all(verdicts), verdicts   # the plan itself is valid, some mutants are not


def test_a_planner_process_answers_on_descriptors_above_1024():
    """Found by review: select.select refused descriptor numbers of 1024 and above (a crash, not a NoPlan)."""
    import os
    import resource

    from olisipo_pgm.planning import _PlannerProcess

    soft, hard = resource.getrlimit(resource.RLIMIT_NOFILE)
    if hard != resource.RLIM_INFINITY and hard < 1200:
        pytest.skip("cannot open 1100 descriptors here")
    resource.setrlimit(resource.RLIMIT_NOFILE, (max(soft, 1200) if hard == resource.RLIM_INFINITY
                                                else max(soft, min(4096, hard)), hard))
    keep = [os.open(os.devnull, os.O_RDONLY) for _ in range(1100)]
    p = _PlannerProcess(lambda state: "answer", "planner x", 256)
    try:
        assert p.call(None, 10.0) == "answer"
    finally:
        p.close(kill=True)
        for fd in keep:
            os.close(fd)
        resource.setrlimit(resource.RLIMIT_NOFILE, (soft, hard))


def test_a_planner_process_dies_with_the_process_that_forked_it():
    """Found by review: a parent killed mid-call left its child planning on (the timeout is the parent's)."""
    import os
    import signal
    import time

    from olisipo_pgm.planning import _PlannerProcess

    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:   # the parent of the planner process, killed while its call waits
        try:
            os.close(r)
            p = _PlannerProcess(lambda state: time.sleep(30), "planner x", 256)
            forked = p._fork

            def fork_and_tell():
                forked()
                os.write(w, str(p.pid).encode())

            p._fork = fork_and_tell
            p.call(None, 25.0)
        finally:
            os._exit(0)
    os.close(w)
    child = int(os.read(r, 64))
    os.close(r)
    os.kill(pid, signal.SIGKILL)
    os.waitpid(pid, 0)
    deadline = time.monotonic() + 10
    def alive():
        try:
            with open(f"/proc/{child}/stat") as fh:
                return fh.read().split()[2] != "Z"
        except FileNotFoundError:
            return False
    while alive() and time.monotonic() < deadline:
        time.sleep(0.05)
    if alive():
        os.kill(child, signal.SIGKILL)
        pytest.fail("the planner process outlived its parent")


def test_the_ground_encoding_from_a_perturbed_state_has_the_actions_that_state_reaches():
    # grounding keeps what :init reaches; a replan from a state the world perturbed may need more
    from olisipo_pgm.data import bundled
    from olisipo_pgm.planning.ground_encoding import ground_up_problem

    problem = load_problem(*bundled("ipc/depots/p01").pddl_paths())
    _, names = ground_up_problem(problem)
    assert sorted(names.values()) == sorted(problem.actions)
    extra = next(f for f in sorted(problem.facts) if f not in problem.reachable_facts and f.startswith("(at hoist0"))
    upp, wider = ground_up_problem(problem, problem.init | {extra})
    assert set(names.values()) < set(wider.values())
    assert all(problem.actions[n].name == n for n in wider.values())     # each one ground on demand
    true = {str(k) for k, v in upp.initial_values.items() if v.bool_constant_value()}
    assert len(true) == len(problem.init) + 1


def test_a_redeclared_object_type_is_named_as_what_makes_the_hierarchy(tmp_path):
    # turnandopen (IPC 2011) writes (:types room object robot): flat to a reader, a hierarchy to unified-planning
    from olisipo_pgm.planning.up_engine import _engine_limit

    (tmp_path / "d.pddl").write_text(
        "(define (domain d) (:requirements :typing :durative-actions) (:types room object robot)"
        " (:predicates (at ?r - robot ?x - room) (in ?o - object ?x - room))"
        " (:durative-action move :parameters (?r - robot ?a ?b - room) :duration (= ?duration 1)"
        " :condition (at start (at ?r ?a)) :effect (and (at start (not (at ?r ?a))) (at end (at ?r ?b)))))")
    (tmp_path / "p.pddl").write_text("(define (problem p) (:domain d) (:objects r1 r2 - room bot - robot"
                                     " ball - object) (:init (at bot r1) (in ball r1)) (:goal (at bot r2)))")
    problem = load_problem(tmp_path / "d.pddl", tmp_path / "p.pddl")
    assert "declares a type named object, so" in _engine_limit("tamer", problem.up_problem, problem)
    plan = make_planner("tamer").plan(problem)    # and tamer plans it through the ground encoding
    assert [s.action for s in plan.steps] == ["(move bot r1 r2)"]
