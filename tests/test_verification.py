"""The quick three-way cross-check of verification/ runs as part of the suite."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

VERIFICATION = Path(__file__).resolve().parents[1] / "verification"


def _load(name: str):
    spec = importlib.util.spec_from_file_location(name, VERIFICATION / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.slow
def test_cross_check_quick_finds_no_disagreement(capsys):
    status = _load("cross_check").main(["--quick"])
    out = capsys.readouterr().out
    assert "no disagreement above 1e-9" in out
    assert status == 0
    # Every bundled configuration took part.
    for name in [f"sf3/p{k}" for k in range(1, 11)] + [f"af3/p{k}" for k in range(1, 9)]:
        assert f"\n{name} " in out


@pytest.mark.skipif(__import__("olisipo_pgm.planning").planning.lpg_binary() is None,
                    reason="up-lpg (the lpg extra) is not installed")
@pytest.mark.slow   # 3 s: a row of verification/domains.py, LPG included
def test_domains_quick_row_works_and_a_slow_row_is_stopped(capsys, tmp_path):
    domains = _load("domains")
    out = tmp_path / "table.txt"
    status = domains.main(["--only", "satellite", "--planners", "lpg", "--quick", "--trials", "3",
                           "--workers", "1", "--out", str(out)])
    text = out.read_text()
    assert status == 0 and text == capsys.readouterr().out
    (row,) = [ln for ln in text.splitlines() if ln.startswith("| ipc/satellite/p01 | lpg |")]
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[2] == "worked"
    assert cells[4].endswith(")") and float(cells[4].split()[0]) <= 1e-9   # fast - exact
    assert cells[7].startswith("olisipo ") and "/3 [" in cells[7] and " vs esterel " in cells[7]
    rows = []
    domains.run_rows([("ipc/satellite/p01", "lpg")], 1, 0.5, 30.0,
                     lambda n, p: {"timeout": 5.0, "search_budget": 0.1, "pgen_budget": 0.1, "sim_trials": 10,
                                   "exp_trials": 1000, "exact_limit": 400},
                     lambda i, job, outcome, seconds: rows.append((job, outcome, seconds)))
    ((job, (status, detail, _), seconds),) = rows
    # stopped from outside while still running, or by its own check before the experiment (PGen is
    # fast enough now that the row can reach the experiment within its 0.5 s)
    assert status == "timed out" and seconds < 10
    assert "still running after 0.5 s" in detail or "no time left for a trial within the row's limit" in detail


def test_the_startup_benchmark_builds_command_lines_the_parser_accepts(tmp_path):
    from olisipo_pgm.cli import build_parser

    bench = _load("benchmark_startup")
    parser = build_parser()
    (tmp_path / "traces-sf3_p1.jsonl").write_text("")
    bench.PEGSOL = (str(tmp_path / "domain.pddl"), str(tmp_path / "p01.pddl"))   # as --pegsol DIR sets it
    for problem in [*bench.PROBLEMS, "pegsol/p01"]:
        for command in bench.COMMANDS:
            line = bench.command_line(command, problem, tmp_path)
            if line is None:
                assert command == "fit" and problem != "sf3/p1"
                continue
            args = parser.parse_args(line)
            assert args.command == command
            needs = command in ("evaluate", "search", "optimum", "simulate", "experiment")
            if needs and not problem.startswith(("sf3/", "af3/", "ipc/")):
                assert args.model == "deterministic"


def test_the_startup_benchmark_times_a_first_byte(tmp_path):
    bench = _load("benchmark_startup")
    import os

    env = {**os.environ, "OLISIPO_CACHE_DIR": "off"}
    seconds = bench.first_output(["--version"], env, tmp_path, 60)
    assert seconds is not None and seconds > 0


def test_the_learning_speed_benchmark_measures_every_mode(capsys):
    bench = _load("benchmark_learning_speed")
    assert bench.main(["--names", "sf3/p1", "--chains", "1", "--trials", "2"]) == 0
    out = capsys.readouterr().out
    row = next(line for line in out.splitlines() if line.startswith("sf3/p1"))
    numbers = [float(x) for x in row[len("sf3/p1"):].replace("/", " ").replace(",", " ").split()]
    assert len(numbers) == 10 and all(x > 0 for x in numbers)     # 3 medians, 2 ratios, 3 means, 2 ratios
    assert "within 2x of both:" in out
