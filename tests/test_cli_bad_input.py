"""Bad input refused in one line with exit status 2, never a traceback (issue 13, item 2).

Flags out of range go through argparse (``SystemExit(2)``, one line and a
hint); everything else through :class:`~olisipo_pgm.errors.OlisipoError`
(``main`` returns 2).
"""

from __future__ import annotations

import socket
import subprocess
import sys
from pathlib import Path

import pytest

from olisipo_pgm.cli import main
from olisipo_pgm.data import bundled
from olisipo_pgm.errors import ModelError, PDDLError
from olisipo_pgm.model import load_model
from olisipo_pgm.pddl import load_problem

ROOT = Path(__file__).resolve().parents[1]


def _argparse_error(capsys, argv) -> str:
    with pytest.raises(SystemExit) as e:
        main(argv)
    err = capsys.readouterr().err
    assert e.value.code == 2
    assert len(err.strip().splitlines()) == 1, err
    return err.strip()


def _error(capsys, argv) -> str:
    assert main(argv) == 2
    captured = capsys.readouterr()
    err = captured.err
    assert len(err.strip().splitlines()) == 1, err
    assert "Traceback" not in err
    return err.strip()


@pytest.mark.parametrize("argv,flag", [
    (["experiment", "sf3/p1", "--seed", "-1"], "--seed"),
    (["simulate", "sf3/p1", "--seed", "-1"], "--seed"),
    (["search", "sf3/p1", "--budget", "-1"], "--budget"),
    (["search", "sf3/p1", "--budget", "nan"], "--budget"),
    (["search", "sf3/p1", "--budget", "inf"], "--budget"),
    (["search", "sf3/p1", "--max-nodes", "-3"], "--max-nodes"),
    (["search", "sf3/p1", "--max-nodes", "0"], "--max-nodes"),
    (["experiment", "sf3/p1", "--max-replans", "-1"], "--max-replans"),
    (["simulate", "sf3/p1", "--max-replans", "-1"], "--max-replans"),
    (["experiment", "sf3/p1", "--max-happenings", "0"], "--max-happenings"),
    (["simulate", "sf3/p1", "--max-happenings", "0"], "--max-happenings"),
    (["experiment", "sf3/p1", "--trials", "0"], "--trials"),
    (["simulate", "sf3/p1", "--trials", "0"], "--trials"),
    (["demo", "--trials", "0"], "--trials"),
    (["experiment", "sf3/p1", "--workers", "0"], "--workers"),
    (["experiment", "sf3/p1", "--pgen-budget", "nan"], "--pgen-budget"),
    (["experiment", "sf3/p1", "--trials", "2.5"], "--trials"),
    (["plan", "sf3", "--planner-timeout", "-5"], "--planner-timeout"),
    (["plan", "sf3", "--planner-memory", "0"], "--planner-memory"),
    (["experiment", "sf3/p1", "--planner-memory", "nan"], "--planner-memory"),
    (["experiment", "sf3/p1", "--dask-timeout", "-1"], "--dask-timeout"),
    (["optimum", "sf3/p1", "--horizon", "-1"], "--horizon"),
])
def test_numeric_flags_are_finite_and_in_range(capsys, argv, flag):
    err = _argparse_error(capsys, argv)
    assert err.startswith(f"olisipo: error: argument {flag}: expected ")
    assert err.endswith(f"(see olisipo {argv[0]} --help)")


def test_argparse_errors_are_one_line_with_a_hint(capsys):
    err = _argparse_error(capsys, ["nosuch"])
    assert err.startswith("olisipo: error: argument COMMAND: invalid choice: 'nosuch'")
    assert err.endswith("(see olisipo --help)")
    err = _argparse_error(capsys, ["plan"])
    assert "required: DOMAIN|NAME" in err and err.endswith("(see olisipo plan --help)")
    assert "usage:" not in err


def test_an_unreachable_dask_scheduler_is_refused_quickly(tmp_path, capsys):
    pytest.importorskip("distributed")
    with socket.socket() as s:    # a port nothing listens on: bind, read it, close
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    err = _error(capsys, ["experiment", "sf3/p1", "--trials", "2", "--backend", "dask", "--scheduler",
                          f"tcp://127.0.0.1:{port}", "--out", str(tmp_path)])
    assert "cannot reach a Dask scheduler" in err


def test_a_dask_scheduler_that_never_answers_is_refused_after_dask_timeout(tmp_path, capsys):
    # the port accepts connections (the TCP probe passes) but nothing speaks Dask on it: distributed's
    # own timeout does not bound its handshake, --dask-timeout does
    pytest.importorskip("distributed")
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen(5)
        port = s.getsockname()[1]
        err = _error(capsys, ["experiment", "sf3/p1", "--trials", "2", "--backend", "dask", "--scheduler",
                              f"tcp://127.0.0.1:{port}", "--dask-timeout", "1", "--out", str(tmp_path)])
    assert err == f"--scheduler: cannot connect to a Dask scheduler at tcp://127.0.0.1:{port} within 1 s: no answer"


def test_planner_out_of_memory_is_one_line_and_exit_1(capsys):
    hog = f"{sys.executable} -c 'x = bytearray(10 ** 9)' {{domain}} {{problem}}"
    assert main(["plan", "sf3", "--planner-cmd", hog, "--planner-memory", "200"]) == 1
    cap = capsys.readouterr()
    assert cap.out == ""
    assert cap.err == f"no plan found for sf3: planner command {hog!r}: ran out of memory (limit 200 MiB)\n"


def test_a_goal_no_plan_can_reach_is_one_line_and_exit_2(tmp_path, capsys):
    b = bundled("sf3")
    p = tmp_path / "p.pddl"
    p.write_text(Path(b.problem).read_text().replace("(machine_is_maintained m3)",
                                                     "(machine_is_maintained m3) (not (machine_is_maintained m3))"))
    err = _error(capsys, ["plan", str(b.domain), str(p)])
    assert err == (f"{p}:14:1: the goal requires both (machine_is_maintained m3) and"
                   " (not (machine_is_maintained m3)): no plan can reach it")


def test_simulate_open_loop_refuses_an_end_before_its_start_as_evaluate_does(capsys):
    order = ["end (go_maintain_machine m1)", "start (go_maintain_machine m1)"]
    sim = _error(capsys, ["simulate", "sf3/p1", "--open-loop", "--trials", "5", "--order", *order])
    ev = _error(capsys, ["evaluate", "sf3/p1", "--order", *order])
    assert sim == ev and sim.startswith("invalid order: end (go_maintain_machine m1)")


def test_evaluate_draw_into_a_missing_folder_or_unknown_format(tmp_path, capsys):
    err = _error(capsys, ["evaluate", "sf3/p1", "--draw", str(tmp_path / "nosuch" / "dbn.png")])
    assert "no such folder" in err
    err = _error(capsys, ["evaluate", "sf3/p1", "--draw", str(tmp_path / "dbn.xyz")])
    assert "found .xyz" in err
    assert list(tmp_path.iterdir()) == []


# ------------------------------------------------------------------------------------------------
# Files
# ------------------------------------------------------------------------------------------------


def _sf3_domain() -> str:
    return bundled("sf3").domain.read_text()


def test_a_domain_nested_20000_deep_is_one_line_naming_the_file(tmp_path):
    d = tmp_path / "deep.pddl"
    lit = "(at start (machine_is_working ?m))"
    d.write_text(_sf3_domain().replace(lit, "(and " * 20000 + lit + ")" * 20000, 1))
    with pytest.raises(PDDLError, match=r"deep.pddl:\d+:\d+: expressions nested 2000\d deep") as e:
        load_problem(d, bundled("sf3").problem)
    assert e.value.path == str(d)


def test_a_latin1_byte_is_blamed_on_its_own_file(tmp_path):
    d = tmp_path / "domain.pddl"
    d.write_bytes(_sf3_domain().encode().replace(b"(define", b"; caf\xe9\n(define", 1))
    with pytest.raises(PDDLError, match=r"domain.pddl:1:6: cannot read the PDDL file: expected UTF-8") as e:
        load_problem(d, bundled("sf3").problem)
    assert e.value.path == str(d)


@pytest.mark.parametrize("where,old,new,line", [
    ("domain", "?m - machine", "?m - machin", 10),
    ("domain", "(at start (machine_is_working ?m))", "(at start (machine_is_working ?m ?m))", 18),
    ("problem", "(machine_is_working m1)", "(machine_is_working m1 m2)", 9),
])
def test_an_undefined_type_or_a_wrong_arity_names_the_right_file_and_line(tmp_path, where, old, new, line):
    b = bundled("sf3")
    files = {"domain": b.domain.read_text(), "problem": b.problem.read_text()}
    files[where] = files[where].replace(old, new, 1)
    for k, text in files.items():
        (tmp_path / f"{k}.pddl").write_text(text)
    with pytest.raises(PDDLError) as e:
        load_problem(tmp_path / "domain.pddl", tmp_path / "problem.pddl")
    assert e.value.path == str(tmp_path / f"{where}.pddl") and e.value.line == line
    assert "\n" not in str(e.value) and not str(e.value).endswith("Error")


def test_a_binary_yaml_is_one_line(tmp_path, sf3):
    f = tmp_path / "m.yaml"
    f.write_bytes(b"facts:\n  machine_is_working: {appear: 0.1}\n\x01\x02")
    with pytest.raises(ModelError, match=r"m.yaml:3:1: YAML syntax error: unacceptable character #x0001") as e:
        load_model(f, sf3)
    assert "\n" not in str(e.value)


def test_duplicate_yaml_keys_are_refused_naming_both_lines(tmp_path, sf3):
    f = tmp_path / "m.yaml"
    f.write_text("actions:\n  go_maintain_machine:\n    success: 0.75\n  go_maintain_machine:\n    success: 0.10\n")
    with pytest.raises(ModelError, match=r"m.yaml:4:3: duplicate key 'go_maintain_machine', first on line 2"):
        load_model(f, sf3)
    # The same ground action spelt two ways is the same key.
    f.write_text("actions:\n  (go_maintain_machine m1):\n    success: 0.75\n"
                 "  go_maintain_machine#m1:\n    success: 0.10\n")
    with pytest.raises(ModelError, match=r"m.yaml:4:3: .*given twice, first on line 2 column 3"):
        load_model(f, sf3)
    f.write_text("actions:\n  go_maintain_machine:\n    effects:\n      machine_is_maintained: 0.5\n"
                 "      (machine_is_maintained m1): 0.6\n      machine_is_maintained: 0.7\n")
    with pytest.raises(ModelError, match=r"m.yaml:6:7: duplicate key 'machine_is_maintained', first on line 4"):
        load_model(f, sf3)


def test_duplicate_lines_of_the_text_format_are_refused_naming_both_lines(tmp_path, sf3):
    text = bundled("sf3/p1").model.read_text()
    f = tmp_path / "m.txt"
    f.write_text(text + "\ngo_maintain_machine#m1 0.10 machine_is_maintained%0.85\n")
    with pytest.raises(ModelError, match=r"m.txt:\d+:1: action line: .*given twice, first on line 8 column 1"):
        load_model(f, sf3)
    f.write_text("machine_is_working#m1 0.00 0.10\n" + text)
    with pytest.raises(ModelError, match=r"m.txt:5:1: fact line: .*given twice, first on line 1 column 1"):
        load_model(f, sf3)
    f.write_text(text.replace("machine_is_maintained%0.85", "machine_is_maintained%0.85 machine_is_maintained%0.2",
                              1))
    with pytest.raises(ModelError, match=r"given twice, first on line 8 column 29"):
        load_model(f, sf3)


def test_the_bundled_models_have_no_duplicates(sf3, af3):
    for name, problem in [(f"sf3/p{k}", sf3) for k in range(1, 11)] + [(f"af3/p{k}", af3) for k in range(1, 9)]:
        load_model(bundled(name).model, problem)


def test_a_plan_time_of_1e400_is_one_line(tmp_path):
    plan = tmp_path / "p.plan"
    plan.write_text("1e400: (go_maintain_machine m1) [1.0]\n")
    r = subprocess.run([sys.executable, "-m", "olisipo_pgm", "check", "sf3", "--plan", str(plan)],
                       capture_output=True, text=True, env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"})
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and "p.plan:1" in r.stderr


# -- issue 21.5: the messages made right ---------------------------------------------------------------


@pytest.mark.parametrize("prior", ["-1,nan", "-1,1", "1,nan", "1,inf", "-inf,1"])
def test_a_prior_that_starts_with_a_minus_gets_the_prior_s_own_message(capsys, tmp_path, prior):
    err = _error(capsys, ["fit", str(tmp_path / "t.jsonl"), "--domain", "sf3", "--out", str(tmp_path / "f.yaml"),
                          "--prior", prior])
    assert err == f"--prior: expected two positive numbers A,B such as 1,1, found {prior!r}"


def test_an_option_after_a_one_value_option_is_still_an_option(capsys):
    err = _argparse_error(capsys, ["fit", "t.jsonl", "--domain", "sf3", "--prior", "--json"])
    assert "argument --prior: expected one argument" in err


@pytest.mark.parametrize("char,name,bidi", [("\u202e", "RIGHT-TO-LEFT OVERRIDE", True),
                                            ("\u2067", "RIGHT-TO-LEFT ISOLATE", True),
                                            ("á", "LATIN SMALL LETTER A WITH ACUTE", False)])
def test_a_non_ascii_name_is_named_with_its_column(capsys, tmp_path, char, name, bidi):
    sf3 = ROOT / "olisipo_pgm" / "data" / "sf3"
    problem = tmp_path / "p.pddl"
    problem.write_text("; comments may say café\n" + (sf3 / "problem.pddl").read_text().replace(
        "m1 m2 m3 - machine", f"m1 m{char}2 m3 - machine"))
    err = _error(capsys, ["check", str(sf3 / "domain.pddl"), str(problem)])
    assert err == (f"{problem}:6:9: expected ASCII (unified-planning's PDDL reader takes ASCII names only), found"
                   f" U+{ord(char):04X} {name}" + (", a bidirectional control character" if bidi else ""))


@pytest.mark.parametrize("kind", ["loop", "dangling"])
def test_a_symlink_that_leads_nowhere_as_the_results_folder(capsys, tmp_path, kind):
    out = tmp_path / "out"
    out.symlink_to(out if kind == "loop" else tmp_path / "absent" / "x")
    err = _error(capsys, ["experiment", "sf3/p1", "--trials", "1", "--out", str(out)])
    what = "a symlink loop" if kind == "loop" else "a dangling symlink"
    assert err == f"{out}: is {what}: expected a results folder (--out DIR)"


@pytest.mark.parametrize("argv", [["--trials", str(10 ** 30)], ["--workers", "100000"],
                                  ["--max-happenings", str(10 ** 9)], ["--max-replans", str(10 ** 7)],
                                  ["--planner-timeout", "1e30"],
                                  ["--pgen-budget", f"{10 ** 12}nodes"]])
def test_every_number_a_flag_takes_has_an_upper_bound(capsys, argv):
    err = _argparse_error(capsys, ["experiment", "sf3/p1", *argv])
    assert argv[0] in err and "expected" in err
