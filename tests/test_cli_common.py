"""Rules every command shares (cli/common.py): the state format, --model, usage and help texts, planners."""

from __future__ import annotations

import io
import json
import re
import shlex
import sys
from pathlib import Path

import pytest

from olisipo_pgm.cli import build_parser, main
from olisipo_pgm.cli.common import parse_state_text, plain_text, read_state
from olisipo_pgm.data import bundled
from olisipo_pgm.errors import InputError
from olisipo_pgm.planning import DEFAULT_PLANNER_TIMEOUT, installed_planners

ROOT = Path(__file__).resolve().parents[1]
STATE = frozenset({"(robot_at m2)", "(machine_is_working m2)", "(machine_is_working m3)",
                   "(machine_is_maintained m1)"})
COMMANDS = ("plan", "graph", "check", "evaluate", "search", "simulate", "experiment", "demo")


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def _help(command: str) -> str:
    """The command's --help, with argparse's line wrapping undone."""
    sub = build_parser()._subparsers._group_actions[0].choices[command]
    return " ".join(sub.format_help().split())


# -- one state format ------------------------------------------------------------------------------


@pytest.mark.parametrize("text", [
    "(robot_at m2) (machine_is_working m2)\n; comment\n(machine_is_working m3) (machine_is_maintained m1)\n",
    '["(robot_at m2)", "(machine_is_working m2)", "(machine_is_working m3)", "(machine_is_maintained m1)"]',
    "# YAML\n- (robot_at m2)\n- (machine_is_working m2)\n- machine_is_working#m3\n- (machine_is_maintained m1)\n",
])
def test_every_state_format_from_a_file_inline_or_stdin(af3, tmp_path, monkeypatch, text):
    f = tmp_path / "state"
    f.write_text(text)
    assert read_state(str(f), af3) == STATE
    assert read_state(text, af3) == STATE      # inline
    monkeypatch.setattr(sys, "stdin", io.StringIO(text))
    assert read_state("-", af3) == STATE


def test_a_state_that_is_neither_a_file_nor_facts(af3, tmp_path):
    with pytest.raises(InputError, match="no such file: expected a state file, '-' or the facts inline") as e:
        read_state("state.yaml", af3)
    assert e.value.path == "state.yaml"
    with pytest.raises(InputError, match="unknown fact") as e:
        read_state("(robot_at m2) (robot_at m9)", af3, "--state")
    assert (e.value.path, e.value.line, e.value.col) == ("--state", 1, 15)
    with pytest.raises(InputError, match="is a directory"):
        read_state(str(tmp_path), af3)
    assert parse_state_text("; nothing\n", af3, "s") == frozenset()


@pytest.mark.parametrize("command", ["plan", "search", "evaluate"])
def test_every_state_option_takes_the_same_formats(capsys, tmp_path, command):
    pddl_like = "(robot_at m2) (machine_is_working m2) (machine_is_working m3) (machine_is_maintained m1)"
    yaml_file = tmp_path / "s.yaml"
    yaml_file.write_text("\n".join(f"- {f}" for f in sorted(STATE)) + "\n")
    extra = {"plan": [], "search": ["--model", "deterministic"], "evaluate": ["--model", "deterministic"]}
    outs = []
    for state in (pddl_like, str(yaml_file)):
        code, out, err = run(capsys, command, "af3", "--state", state, *extra[command], "--json")
        assert code == 0, err
        outs.append(json.loads(out))
    assert _without_times(outs[0]) == _without_times(outs[1])
    assert "(robot_at m2)" in _help(command) and "YAML/JSON list" in _help(command)


def _without_times(js):
    if isinstance(js, dict):
        return {k: _without_times(v) for k, v in js.items() if k not in ("seconds", "solve_seconds", "stats")}
    return js


# -- --model -----------------------------------------------------------------------------------------


@pytest.mark.parametrize("command", ["evaluate", "search", "simulate"])
def test_commands_that_compute_probabilities_need_a_model(capsys, command):
    code, _, err = run(capsys, command, "sf3")
    assert code == 2 and "expected --model FILE" in err and "--model deterministic" in err
    assert len(err.strip().splitlines()) == 1
    # a bundled configuration supplies its own; 'deterministic' is the model where nothing fails
    assert "required unless the problem is a bundled configuration" in _help(command)


def test_deterministic_model_gives_probability_one(capsys):
    code, out, _ = run(capsys, "evaluate", "sf3", "--model", "deterministic", "--method", "fast", "--json")
    assert code == 0 and json.loads(out)["fast"]["p_success"] == 1.0


def test_experiment_on_files_needs_a_model_too(capsys, tmp_path):
    b = bundled("sf3")
    code, _, err = run(capsys, "experiment", "--domain", str(b.domain), "--problem", str(b.problem),
                       "--out", str(tmp_path))
    assert code == 2 and "expected --model FILE with --domain and --problem" in err
    code, out, _ = run(capsys, "experiment", "--domain", str(b.domain), "--problem", str(b.problem),
                       "--model", "deterministic", "--trials", "2", "--workers", "1", "--dispatchers",
                       "esterel", "--out", str(tmp_path), "--no-plots", "--json")
    assert code == 0 and json.loads(out)["problems"][0]["dispatchers"]["esterel"]["successes"] == 2
    assert "required with them" in _help("experiment")


def test_check_takes_a_model_optionally(capsys):
    assert run(capsys, "check", "sf3")[0] == 0
    assert "optional" in _help("check")


# -- usage and help texts ----------------------------------------------------------------------------


#: every registered subcommand, so that a new one's help is checked too (optimum's was raw reST, issue 19)
ALL_COMMANDS = tuple(build_parser()._subparsers._group_actions[0].choices)


@pytest.mark.parametrize("command", ALL_COMMANDS)
def test_usage_and_help_texts_are_plain(command):
    text = _help(command)
    assert "[DOMAIN PROBLEM ...]" not in text          # one pair, not several
    assert "``" not in text and not re.search(r":(func|class|mod|meth|ref|data|attr):", text), text
    if command not in ("experiment", "demo", "fit"):
        assert "DOMAIN|NAME [PROBLEM]" in text


def test_every_command_s_help_is_checked():
    assert set(COMMANDS) | {"optimum", "fit"} <= set(ALL_COMMANDS)


def test_plain_text_drops_rst():
    assert plain_text("See ``a`` and :class:`~x.y.Z`.\n\nExamples::\n") == "See a and Z.\n\nExamples:"


def test_two_pairs_are_refused(capsys):
    b = bundled("sf3")
    with pytest.raises(SystemExit):
        main(["plan", str(b.domain), str(b.problem), str(b.domain)])
    assert "unrecognized arguments" in capsys.readouterr().err


# -- planners ----------------------------------------------------------------------------------------


def test_planner_help_and_errors_say_what_is_installed(capsys):
    text = " ".join(_help("plan").split())
    for name in installed_planners():
        assert f"{name}," in text or f"{name} (default" in text or f"{name} " in text
    if "aries" not in installed_planners():
        assert "aries (not installed: pip install up-aries)" in text
        code, _, err = run(capsys, "plan", "sf3", "--planner", "aries")
        assert code == 2 and "planner aries is not installed: pip install up-aries; installed:" in err
    code, _, err = run(capsys, "plan", "sf3", "--planner", "nope")
    assert code == 2 and "expected one of tamer" in err


def test_planner_timeout_reaches_the_planner_and_its_replans(af3, tmp_path):
    from olisipo_pgm.cli.common import planner_from_args, problem_spec

    args = build_parser().parse_args(["plan", "af3"])
    assert args.planner_timeout == DEFAULT_PLANNER_TIMEOUT
    assert f"default {DEFAULT_PLANNER_TIMEOUT:g}" in " ".join(_help("simulate").split())
    script = tmp_path / "slow.py"
    script.write_text("import time\ntime.sleep(30)\n")
    cmd = f"{shlex.quote(sys.executable)} {shlex.quote(str(script))} {{domain}} {{problem}}"
    args = build_parser().parse_args(["plan", "af3", "--planner-cmd", cmd, "--planner-timeout", "0.3"])
    planner = planner_from_args(args, problem_spec(args))
    assert planner.timeout == 0.3
    assert planner.plan(af3, STATE) is None and "timed out after 0.3 s" in planner.last_failure


def test_plan_prints_why_there_is_no_plan(capsys, tmp_path):
    script = tmp_path / "slow.py"
    script.write_text("import time\ntime.sleep(30)\n")
    cmd = f"{shlex.quote(sys.executable)} {shlex.quote(str(script))} {{domain}} {{problem}}"
    code, out, err = run(capsys, "plan", "af3", "--planner-cmd", cmd, "--planner-timeout", "0.3")
    assert code == 1 and out == "" and err.startswith("no plan found for af3: planner command") and "timed out" in err


# -- the clone stays clean ---------------------------------------------------------------------------


def test_default_output_folders_are_ignored_by_git():
    ignored = (ROOT / ".gitignore").read_text().splitlines()
    for cmd, folder in (("demo", "olisipo-demo"), ("experiment", "olisipo-results")):
        assert build_parser().parse_args([cmd] + (["sf3/p1"] if cmd == "experiment" else [])).out == folder
        assert f"/{folder}/" in ignored


@pytest.mark.parametrize("text, message", [
    ("a: 1\n", "expected a list of facts such as"),
    ("robot_at m2\n", "expected a list of facts such as"),
    ("(robot_at m2) robot_at m3\n", "expected facts such as (pred a1 a2), found 'robot_at m3'"),
])
def test_the_first_line_says_which_format(af3, text, message):
    with pytest.raises(InputError, match=re.escape(message)):
        parse_state_text(text, af3, "s")


# -- progress on long work (issue 19) ----------------------------------------------------------------


class _Terminal(io.StringIO):
    def isatty(self):
        return True


def test_progress_bar_counts_trials_and_successes_on_a_terminal_only(monkeypatch):
    from types import SimpleNamespace

    from olisipo_pgm.cli.common import TrialProgress

    term = _Terminal()
    monkeypatch.setattr(sys, "stderr", term)
    bar = TrialProgress(4, "sf3/p1", quiet=False)
    bar.update(3)
    bar.outcomes([SimpleNamespace(success=True), SimpleNamespace(success=False), SimpleNamespace(success=True)])
    bar.update(1)
    bar.close()
    text = term.getvalue()
    assert (bar.done, bar.successes) == (4, 2)
    assert "sf3/p1" in text and "2 successes" in text and "trial/s" in text
    for quiet, stream in ((True, _Terminal()), (False, io.StringIO())):   # --quiet, or not a terminal
        monkeypatch.setattr(sys, "stderr", stream)
        bar = TrialProgress(4, "x", quiet=quiet)
        bar.update(4)
        bar.close()
        assert stream.getvalue() == "" and bar.done == 4


def test_the_progress_bar_changes_no_result(monkeypatch, capsys, tmp_path):
    argv = ["simulate", "sf3/p1", "--dispatcher", "esterel", "--trials", "12", "--json"]
    monkeypatch.setattr(sys, "stderr", _Terminal())
    assert main(argv) == 0
    shown = capsys.readouterr().out
    assert main([*argv, "--quiet"]) == 0
    assert capsys.readouterr().out == shown
    outs = []
    for k, quiet in enumerate((False, True)):
        term = _Terminal()
        monkeypatch.setattr(sys, "stderr", term)
        out = tmp_path / str(k)
        assert main(["experiment", "sf3/p1", "--dispatchers", "esterel", "--trials", "6", "--workers", "1",
                     "--out", str(out), "--no-plots", "--json"] + (["--quiet"] if quiet else [])) == 0
        capsys.readouterr()
        assert ("trial" in term.getvalue()) != quiet
        outs.append((out / "trials.jsonl").read_text())
    assert outs[0] == outs[1]


@pytest.fixture(scope="module")
def sf3p1_graph(sf3):
    """SF3 p1's problem, model and relaxed plan graph (the plan written out: no planner runs)."""
    from olisipo_pgm.model import load_model
    from olisipo_pgm.partial_order import build_plan_graph, relax
    from olisipo_pgm.planning import parse_plan_text, validate_plan

    text = "".join(f"0.000: (go_maintain_machine m{i}) [1.000]\n" for i in (1, 2, 3))
    plan = validate_plan(parse_plan_text(text, sf3, "hand"), sf3, up_check=False)
    return sf3, load_model(bundled("sf3/p1").model, sf3), relax(build_plan_graph(sf3, plan))


def test_work_progress_shows_its_status_on_a_terminal_only(monkeypatch):
    from olisipo_pgm.cli.common import WorkProgress

    term = _Terminal()
    monkeypatch.setattr(sys, "stderr", term)
    with WorkProgress("PGen sf3/p1", lambda: (1234, None, "incumbent P(A ∩ G) 0.5"), unit="node",
                      delay=0.0, interval=0.01) as bar:
        bar.refresh()   # the thread refreshes too; one refresh is enough to see it
    assert bar.shown >= 1 and "PGen sf3/p1" in term.getvalue() and "incumbent P(A ∩ G) 0.5" in term.getvalue()
    assert "1234" in term.getvalue() and "node/s" in term.getvalue()
    for quiet, stream in ((True, _Terminal()), (False, io.StringIO())):   # --quiet, or not a terminal
        monkeypatch.setattr(sys, "stderr", stream)
        bar = WorkProgress("x", lambda: pytest.fail("status read"), quiet=quiet, delay=0.0, interval=0.001)
        bar.close()
        assert stream.getvalue() == "" and bar._thread is None and bar.shown == 0


def test_the_search_status_reads_the_search_under_way(sf3p1_graph):
    from dataclasses import replace

    from olisipo_pgm.cli.search import search_status
    from olisipo_pgm.search import PGen, _Search

    problem, model, graph = sf3p1_graph
    pgen = PGen(problem, model, graph)
    assert pgen.progress() is None and search_status(pgen) is None
    seen = []
    solution = _Search.solution

    def spy(self, pa):   # what a progress bar would read in the middle of the search
        seen.append(search_status(pgen))
        solution(self, pa)

    quiet = pgen.search(budget=5.0)
    _Search.solution = spy
    try:
        looked = pgen.search(budget=5.0)
    finally:
        _Search.solution = solution
    untimed = {"seconds": 0.0, "first_solution": None}
    assert replace(looked, stats=replace(looked.stats, **untimed)) == \
        replace(quiet, stats=replace(quiet.stats, **untimed))
    assert pgen.progress() is None and seen
    n, total, text = seen[-1]
    assert n >= 0 and total is None and "of 5 s left" in text and "solution" in text


def test_the_optimum_progress_changes_no_value(sf3p1_graph, monkeypatch, capsys):
    from olisipo_pgm.cli.optimum import IterationStatus
    from olisipo_pgm.optimal import solve_optimum

    problem, model, _ = sf3p1_graph
    status = IterationStatus(every=0.0)
    assert status()[2].startswith("building")
    watched = solve_optimum(problem, model, horizon=30, progress=status.step)
    plain = solve_optimum(problem, model, horizon=30)
    assert watched.by_horizon == plain.by_horizon and watched.p_optimal == plain.p_optimal
    n, total, text = status()
    assert n == status.k <= total == 30 and "p_optimal_give_up >= " in text
    assert status.values[0] <= plain.p_optimal_give_up and status.values[1] <= plain.p_optimal
    shown = []
    for quiet in (False, True):
        term = _Terminal()
        monkeypatch.setattr(sys, "stderr", term)
        assert main(["optimum", "sf3/p1", "--json"] + (["--quiet"] if quiet else [])) == 0
        shown.append(json.loads(capsys.readouterr().out))
        if quiet:
            assert term.getvalue() == ""
    for out in shown:
        out.pop("seconds")
    assert shown[0] == shown[1]


def test_search_takes_quiet_and_prints_the_same(monkeypatch, capsys):
    outs = []
    for quiet in (False, True):
        term = _Terminal()
        monkeypatch.setattr(sys, "stderr", term)
        assert main(["search", "sf3/p1", "--max-nodes", "500", "--json"] + (["--quiet"] if quiet else [])) == 0
        out = json.loads(capsys.readouterr().out)
        out["stats"].pop("seconds", None)
        out["stats"].pop("first_solution", None)
        outs.append(out)
        if quiet:
            assert term.getvalue() == ""
    assert outs[0] == outs[1]


def test_a_planner_s_invalid_plan_is_no_plan_and_a_plan_file_s_is_bad_input(capsys, tmp_path):
    # a planner that returns a plan missing the goal: its fault (exit 1); the same plan as the user's file: exit 2
    plan = tmp_path / "plan.txt"
    plan.write_text("0.000: (go_maintain_machine m1) [2.000]\n")
    cmd = f"cat {shlex.quote(str(plan))} {{domain}} {{problem}}"
    code, out, err = run(capsys, "plan", "af3", "--planner-cmd", cmd)
    assert code == 1 and out == "" and "gave an invalid plan" in err and len(err.strip().splitlines()) == 1
    code, out, err = run(capsys, "simulate", "af3", "--model", "deterministic", "--planner-cmd", cmd, "--open-loop",
                         "--trials", "10")
    assert code == 1 and "gave an invalid plan" in err and "give --order or --plan" in err
    code, out, err = run(capsys, "plan", "af3", "--plan", str(plan))
    assert code == 2 and err.startswith(f"{plan}:1:")


def test_the_open_loop_shows_its_trials_on_a_terminal_and_prints_the_same(monkeypatch, capsys):
    argv = ["simulate", "sf3/p1", "--open-loop", "--trials", "120", "--json"]
    term = _Terminal()
    monkeypatch.setattr(sys, "stderr", term)
    assert main(argv) == 0
    shown = json.loads(capsys.readouterr().out)
    assert "open loop" in term.getvalue() and f"{shown['successes']} successes" in term.getvalue()
    quiet = _Terminal()
    monkeypatch.setattr(sys, "stderr", quiet)
    assert main([*argv, "--quiet"]) == 0
    assert json.loads(capsys.readouterr().out) == shown and quiet.getvalue() == ""
