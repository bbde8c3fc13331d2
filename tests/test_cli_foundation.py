"""The foundation's commands: ``olisipo plan``, ``olisipo graph``, ``olisipo check``, and bad input.

Bad-input cases live in ``tests/data/bad/<case>/``: the input files (each says
in a comment what error it expects) and ``expect.yaml`` with the command line
(paths relative to the case folder), the error class, a piece of the message,
the file and the line.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from olisipo_pgm import errors
from olisipo_pgm.cli import build_parser, main
from olisipo_pgm.planning import lpg_binary

BAD = Path(__file__).parent / "data" / "bad"
CASES = sorted(p.name for p in BAD.iterdir() if (p / "expect.yaml").is_file())


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


# -- olisipo plan ----------------------------------------------------------------------------------


def test_plan_sf3_table(capsys):
    code, out, err = run(capsys, "plan", "sf3")
    assert code == 0 and err == ""
    lines = out.splitlines()
    assert lines[0].startswith("plan for sf3 from tamer: 3 actions, makespan 1")
    assert lines[1].split() == ["time", "action", "duration"]
    assert sorted(line.split()[1] + " " + line.split()[2] for line in lines[2:]) == [
        "(go_maintain_machine m1)", "(go_maintain_machine m2)", "(go_maintain_machine m3)"]


def test_plan_json(capsys):
    code, out, _ = run(capsys, "plan", "af3", "--json")
    assert code == 0
    js = json.loads(out)
    assert set(js) == {"problem", "planner", "source", "steps", "makespan", "solve_seconds", "validated"}
    assert js["problem"] == "af3" and js["planner"] == "tamer" and js["validated"] is True
    assert js["solve_seconds"] > 0 and js["makespan"] == pytest.approx(5.04, abs=0.5)
    steps = js["steps"]
    assert [set(s) for s in steps] == [{"time", "action", "duration"}] * len(steps)
    assert [s["time"] for s in steps] == sorted(s["time"] for s in steps)   # in time order
    assert {s["action"] for s in steps} >= {"(maintain_machine m1)", "(maintain_machine m2)",
                                             "(maintain_machine m3)"}


def test_plan_paths_and_plan_file(capsys, tmp_path):
    from olisipo_pgm.data import bundled

    b = bundled("af3")
    plan = tmp_path / "af3.plan"
    plan.write_text("0: (maintain_machine m1) [1]\n1.01: (go_to_machine m1 m3) [1]\n"
                    "2.02: (maintain_machine m3) [1]\n3.03: (go_to_machine m3 m2) [1]\n"
                    "4.04: (maintain_machine m2) [1]\n")
    code, out, _ = run(capsys, "plan", str(b.domain), str(b.problem), "--plan", str(plan), "--json")
    assert code == 0
    js = json.loads(out)
    assert [s["action"] for s in js["steps"]][:2] == ["(maintain_machine m1)", "(go_to_machine m1 m3)"]
    assert js["planner"] == js["source"] == str(plan)


@pytest.mark.skipif(lpg_binary() is None, reason="up-lpg (the lpg extra) is not installed")
def test_plan_delivery_uses_lpg_by_default(capsys):
    code, out, _ = run(capsys, "plan", "delivery/w4_m3_g2")
    assert code == 0 and " from lpg: " in out.splitlines()[0]


HIERARCHY = Path(__file__).parent / "data" / "hierarchy"


@pytest.mark.skipif(lpg_binary() is None, reason="up-lpg (the lpg extra) is not installed")
def test_plan_files_with_a_type_hierarchy_default_to_lpg_and_say_why(capsys):
    files = (str(HIERARCHY / "domain.pddl"), str(HIERARCHY / "problem.pddl"))
    code, out, err = run(capsys, "plan", *files)
    assert code == 0 and " from lpg: " in out.splitlines()[0]
    assert len(err.strip().splitlines()) == 1
    assert err.startswith("olisipo: planner lpg: tamer, the default planner, does not read this problem as written:")
    assert "type hierarchies (truck - vehicle)" in err and "--planner" in err
    code, out, err = run(capsys, "plan", *files, "--json")
    js = json.loads(out)
    assert code == 0 and js["planner"] == "lpg" and "type hierarchies" in js["planner_choice"]
    code, out, err = run(capsys, "plan", *files, "--planner", "tamer")   # named: kept (its ground encoding)
    assert code == 0 and " from tamer: " in out.splitlines()[0] and err == ""
    code, out, err = run(capsys, "plan", *files, "--planner", "lpg", "--json")
    assert code == 0 and err == "" and "planner_choice" not in json.loads(out)


def test_plan_bundled_flat_types_stay_on_tamer(capsys):
    from olisipo_pgm.data import bundled

    b = bundled("af3")
    code, out, err = run(capsys, "plan", str(b.domain), str(b.problem), "--json")
    js = json.loads(out)
    assert code == 0 and err == "" and js["planner"] == "tamer" and "planner_choice" not in js


def test_plan_unknown_planner(capsys):
    code, out, err = run(capsys, "plan", "sf3", "--planner", "nope")
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and "unknown planner 'nope'" in err


def test_plan_sources_are_exclusive(capsys):
    with pytest.raises(SystemExit) as e:
        main(["plan", "sf3", "--planner", "tamer", "--plan", "x.plan"])
    assert e.value.code == 2
    assert "not allowed with argument" in capsys.readouterr().err


# -- olisipo graph ---------------------------------------------------------------------------------


def test_graph_sf3(capsys):
    code, out, _ = run(capsys, "graph", "sf3", "--json")
    assert code == 0
    g = json.loads(out)
    assert len(g["nodes"]) == 7
    assert g["nodes"][0] == {"id": 0, "happening": None, "time": 0.0}
    kinds = [e["kind"] for e in g["edges"]]
    assert kinds.count("duration") == 3
    for e in g["edges"]:
        assert {"source", "target", "kind", "lower", "upper", "strict"} <= set(e)


def test_graph_af3_kinds_and_relaxed(capsys):
    code, out, _ = run(capsys, "graph", "af3", "--json")
    assert code == 0
    kinds = {e["kind"] for e in json.loads(out)["edges"]}
    assert {"causal", "interference", "duration"} <= kinds
    code, out, _ = run(capsys, "graph", "af3", "--relaxed", "--json")
    relaxed = json.loads(out)
    assert code == 0 and relaxed["relaxed"] is True
    assert "causal" not in {e["kind"] for e in relaxed["edges"]}
    assert any(e["upper"] is None for e in relaxed["edges"])  # inf -> null


def test_graph_table_and_dot(capsys, tmp_path):
    dot = tmp_path / "af3.dot"
    code, out, _ = run(capsys, "graph", "af3", "--dot", str(dot))
    assert code == 0
    assert "plan graph (Π): 11 nodes" in out
    assert any(line.split()[2:4] == ["causal", "(0,"] for line in out.splitlines() if len(line.split()) > 3)
    text = dot.read_text()
    assert text.startswith("digraph plan {") and "causal" in text
    code, out, _ = run(capsys, "graph", "af3", "--relaxed", "--dot", "-")
    assert code == 0 and out.startswith("digraph relaxed_plan {") and "causal" not in out


def test_graph_dot_unwritable(capsys, tmp_path):
    code, _, err = run(capsys, "graph", "sf3", "--dot", str(tmp_path / "no" / "dir" / "g.dot"))
    assert code == 2 and "cannot write the DOT file" in err


# -- olisipo check ---------------------------------------------------------------------------------


def test_check_bundled_with_model_and_plan(capsys):
    code, out, _ = run(capsys, "check", "af3/p5", "--planner", "tamer", "--json")
    assert code == 0
    info = json.loads(out)
    assert info["facts"] == 9 and info["actions"] == 12
    assert info["model"]["success"] == 9 and info["model"]["file"].endswith("p5.txt")
    assert info["plan"]["valid"] is True and info["plan"]["source"] == "tamer"


def test_check_text(capsys):
    code, out, _ = run(capsys, "check", "sf3", "--model", "sf3/p2")
    assert code == 0
    assert out.startswith("sf3: 6 facts, 3 ground actions (3 durative)")
    assert "model " in out and "p2.txt" in out


def test_not_a_bundled_name(capsys):
    code, _, err = run(capsys, "check", "sf4")
    assert code == 2 and "expected DOMAIN PROBLEM or a bundled name" in err


# -- bad input: one clear line on stderr and exit status 2 ------------------------------------------


def _resolve(case: Path, argv: list[str]) -> list[str]:
    """Make every path of a case's command relative to its folder (not the subcommand, flags, bundled names)."""
    from olisipo_pgm.data import is_bundled

    command, *rest = (str(t) for t in argv)
    return [command] + [t if t.startswith("-") or is_bundled(t) else str(case / t) for t in rest]


@pytest.mark.parametrize("name", CASES)
def test_bad_input_one_line_exit_2(capsys, name):
    case = BAD / name
    spec = yaml.safe_load((case / "expect.yaml").read_text())
    argv = _resolve(case, spec["command"])
    code, out, err = run(capsys, *argv)
    assert code == 2, (out, err)
    lines = err.strip("\n").splitlines()
    assert len(lines) == 1, err
    line = lines[0]
    assert spec["message"] in line
    want = str(case / spec["file"])
    assert line.startswith(want + (f":{spec['line']}:" if "line" in spec else ": ")), line
    assert "Traceback" not in err


@pytest.mark.parametrize("name", CASES)
def test_bad_input_error_class(name):
    case = BAD / name
    spec = yaml.safe_load((case / "expect.yaml").read_text())
    args = build_parser().parse_args(_resolve(case, spec["command"]))
    cls = getattr(errors, spec["error"])
    with pytest.raises(cls) as e:
        args.func(args)
    assert isinstance(e.value, errors.InputError)
    assert e.value.path == str(case / spec["file"])
    assert e.value.line == spec.get("line")


def test_every_input_type_has_a_bad_case():
    kinds = {name.split("_", 1)[0] for name in CASES}
    assert kinds == {"pddl", "plan", "model"}


def test_original_delivery_domain_fails_clearly(capsys):
    from olisipo_pgm.data import DATA_DIR

    orig = DATA_DIR / "delivery" / "original" / "domain_robot_delivery.pddl"
    prob = DATA_DIR / "delivery" / "free" / "w4_m3_g2.pddl"
    code, _, err = run(capsys, "check", str(orig), str(prob))
    assert code == 2
    assert err.startswith(f"{orig}:14:1: PDDL syntax error in the domain")
    assert "(:predicates ...) before (:functions ...)" in err


# -- olisipo plan --from-state: replanning from an observed state ----------------------------------------


def test_plan_from_state(capsys, tmp_path):
    state = tmp_path / "state.txt"
    state.write_text("; the robot moved to m2 after maintaining m1\n(robot_at m2) (machine_is_working m2)\n"
                     "(machine_is_working m3) (machine_is_maintained m1)\n")
    code, out, _ = run(capsys, "plan", "af3", "--from-state", str(state), "--json")
    assert code == 0
    actions = [s["action"] for s in json.loads(out)["steps"]]
    assert "(maintain_machine m1)" not in actions and "(maintain_machine m2)" in actions


def test_plan_from_a_hopeless_state(capsys, tmp_path):
    state = tmp_path / "state.txt"
    state.write_text("(robot_at m1)\n")
    code, out, err = run(capsys, "plan", "af3", "--from-state", str(state))
    # the planner's reason is kept, on stderr (a failed run: stdout stays empty)
    assert code == 1 and out == "" and err.strip() == "no plan found for af3: planner tamer: unsolvable incompletely"
    code, out, _ = run(capsys, "plan", "af3", "--state", str(state), "--json")
    js = json.loads(out)
    assert code == 1 and js["steps"] is None and js["reason"] == "planner tamer: unsolvable incompletely"


@pytest.mark.parametrize("text, message, line, col", [
    ("(robot_at m2)\n(robot_at m9)\n", "unknown fact (robot_at m9)", 2, 1),
    ("(robot_at m2) robot_at m3\n", "expected facts such as (pred a1 a2), found 'robot_at m3'", 1, 15),
    ("- (robot_at m2)\n- (robot_at m9)\n", "unknown fact (robot_at m9)", None, None),
    ("[(robot_at m2)\n", "YAML syntax error", 2, 1),
])
def test_plan_from_a_bad_state_file(capsys, tmp_path, text, message, line, col):
    state = tmp_path / "state.txt"
    state.write_text(text)
    code, _, err = run(capsys, "plan", "af3", "--from-state", str(state))
    where = str(state) if line is None else f"{state}:{line}:{col}"
    assert code == 2 and err.strip() == f"{where}: " + err.strip().split(": ", 1)[1]
    assert message in err


def test_plan_file_cannot_replan(capsys, tmp_path):
    state = tmp_path / "state.txt"
    state.write_text("(robot_at m2)\n")
    code, _, err = run(capsys, "plan", "af3", "--from-state", str(state), "--plan", str(tmp_path / "x.plan"))
    assert code == 2 and "cannot replan from an observed state" in err
