"""olisipo experiment, olisipo demo and olisipo simulate, through main([...])."""

from __future__ import annotations

import json

import pytest

from olisipo_pgm.cli import main
from olisipo_pgm.data import bundled


def run_json(capsys, argv):
    code = main(argv + ["--json"])
    out = capsys.readouterr().out
    return code, json.loads(out)


def test_experiment_json_summary(tmp_path, capsys):
    code, js = run_json(capsys, ["experiment", "sf3/p1", "af3/p[12]", "--trials", "4", "--workers", "1",
                                 "--dispatchers", "esterel,sequential", "--out", str(tmp_path), "--no-plots"])
    assert code == 0
    assert [p["name"] for p in js["problems"]] == ["sf3/p1", "af3/p1", "af3/p2"]
    d = js["problems"][0]["dispatchers"]["esterel"]
    assert d["trials"] == 4 and len(d["wilson"]) == 2
    for key in ("successes", "mean_replans_success", "mean_happenings_success", "mean_happenings_failure"):
        assert key in d
    assert (tmp_path / "trials.jsonl").exists() and (tmp_path / "table.md").exists()
    assert js["figures"] == []


def test_experiment_from_files_and_text_output(tmp_path, capsys):
    b = bundled("sf3/p3")
    code = main(["experiment", "--domain", str(b.domain), "--problem", str(b.problem), "--model", str(b.model),
                 "--trials", "3", "--workers", "1", "--dispatchers", "olisipo,esterel", "--out", str(tmp_path)])
    out = capsys.readouterr().out
    assert code == 0
    assert "figures (3)" in out and "trials.jsonl" in out
    # a narrow table on the terminal; the wide Markdown one in table.md (issue 19)
    assert any(line.startswith("problem/p3  ") for line in out.splitlines())
    assert "| problem/p3 |" not in out and "| problem/p3 |" in (tmp_path / "table.md").read_text()
    assert max(len(line) for line in out.splitlines() if "problem/p3" in line) <= 100


@pytest.mark.skipif(__import__("olisipo_pgm.planning").planning.lpg_binary() is None,
                    reason="up-lpg (the lpg extra) is not installed")
def test_experiment_from_files_with_a_type_hierarchy_defaults_to_lpg(tmp_path, capsys):
    from pathlib import Path

    h = Path(__file__).parent / "data" / "hierarchy"
    code = main(["experiment", "--domain", str(h / "domain.pddl"), "--problem", str(h / "problem.pddl"),
                 "--model", "deterministic", "--trials", "2", "--workers", "1", "--dispatchers", "esterel",
                 "--out", str(tmp_path), "--no-plots", "--json"])
    out, err = capsys.readouterr()
    assert code == 0 and json.loads(out)["problems"][0]["dispatchers"]["esterel"]["successes"] == 2
    assert "olisipo: planner lpg: tamer, the default planner, does not read this problem as written" in err
    settings = json.loads((tmp_path / "summary.json").read_text())["settings"]
    assert settings["planners"] == {"problem": "lpg"}
    assert settings["planner_choice"]["planner"] == "lpg"
    assert "type hierarchies" in settings["planner_choice"]["because"]


def test_experiment_refuses_to_overwrite_then_resumes(tmp_path, capsys):
    argv = ["experiment", "sf3/p2", "--trials", "3", "--workers", "1", "--dispatchers", "esterel",
            "--out", str(tmp_path), "--no-plots"]
    assert main(argv) == 0
    capsys.readouterr()
    assert main(argv) == 2
    assert "--resume" in capsys.readouterr().err
    argv[argv.index("--trials") + 1] = "6"
    code, js = run_json(capsys, argv + ["--resume"])
    assert code == 0 and js["problems"][0]["dispatchers"]["esterel"]["trials"] == 6


@pytest.mark.parametrize("argv,msg", [
    (["experiment"], "expected bundled names"),
    (["experiment", "nosuch/*"], "no bundled problem"),
    (["experiment", "sf3/p1", "--dispatchers", "rosplan"], "--dispatchers"),
    (["experiment", "sf3/p1", "--resume", "--overwrite"], "exclude"),
    (["experiment", "sf3/p1", "--scheduler", "tcp://x:1"], "--backend dask"),
    (["experiment", "--domain", "nosuch.pddl", "--problem", "p.pddl"], "no such file"),
    (["experiment", "sf3/p1", "--model", "x.yaml"], "--model goes with"),
])
def test_experiment_bad_input_exits_2(argv, msg, tmp_path, capsys):
    assert main(argv + ["--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert msg in err and len(err.strip().splitlines()) == 1


def test_experiment_flag_out_of_range_is_one_argparse_line(tmp_path, capsys):
    with pytest.raises(SystemExit) as e:
        main(["experiment", "sf3/p1", "--trials", "0", "--out", str(tmp_path)])
    err = capsys.readouterr().err
    assert e.value.code == 2 and "--trials" in err and len(err.strip().splitlines()) == 1


def test_demo_runs_and_says_where_the_figures_are(tmp_path, capsys):
    code = main(["demo", "--trials", "3", "--workers", "1", "--out", str(tmp_path)])
    out = capsys.readouterr().out
    assert code == 0
    for name in ("sf3/p1", "sf3/p6", "af3/p1", "af3/p5"):
        assert f"| {name} |" in out
    assert "Side by side with the paper" in out and "rand()" in out
    assert "fig4_replans_success_sf3.png" in out and (tmp_path / "fig6_happenings_failure_af3.png").exists()
    # The demo starts afresh every time.
    assert main(["demo", "--trials", "2", "--workers", "1", "--out", str(tmp_path), "--no-plots"]) == 0
    assert len((tmp_path / "trials.jsonl").read_text().splitlines()) == 4 * 2 * 2


def test_simulate_open_loop_reports_the_dbn(capsys, sf3):
    from olisipo_pgm.evaluator import evaluate_order
    from olisipo_pgm.model import load_model
    from olisipo_pgm.pddl import Happening

    order = ["start (go_maintain_machine m2)", "end (go_maintain_machine m2)"]
    code, js = run_json(capsys, ["simulate", "sf3/p1", "--open-loop", "--order", *order, "--trials", "300",
                                 "--seed", "4"])
    assert code == 0 and js["order"] == order and js["trials"] == 300
    assert js["p_success"] == js["successes"] / 300
    p = evaluate_order(sf3, load_model(bundled("sf3/p1").model, sf3), [Happening.parse(h) for h in order])
    assert js["p_model"] == pytest.approx(p.p_success)
    # One machine maintained: the goal holds only if the other two appear on their own.
    assert 0 < js["p_model"] < 0.002 and js["successes"] <= 3


def test_simulate_plan_order_by_default(capsys):
    code, js = run_json(capsys, ["simulate", "sf3/p1", "--trials", "2000", "--seed", "1"])
    assert code == 0 and len(js["order"]) == 6
    from scipy.stats import binomtest

    assert binomtest(js["successes"], 2000, js["p_model"]).pvalue > 0.001


def test_simulate_closed_loop(capsys):
    code, js = run_json(capsys, ["simulate", "af3/p1", "--dispatcher", "esterel", "--trials", "5"])
    assert js["dispatcher"] == "esterel" and js["trials"] == 5 and len(js["outcomes"]) == 5
    assert code == (0 if js["successes"] else 1)
    assert main(["simulate", "sf3/p1", "--dispatcher", "olisipo", "--trials", "3"]) in (0, 1)
    assert "sf3/p1, olisipo" in capsys.readouterr().out


def test_simulate_bad_order_exits_2(capsys):
    assert main(["simulate", "sf3/p1", "--order", "start (go_maintain_machine m9)"]) == 2
    assert "unknown action" in capsys.readouterr().err
    assert main(["simulate", "sf3/p1", "--dispatcher", "esterel", "--order", "(x)"]) == 2


def test_ctrl_c_keeps_the_trials_and_resume_finishes(tmp_path, capsys, monkeypatch):
    from olisipo_pgm import experiment as E

    real = E._run_chunk
    calls = []

    def interrupted(*args):
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return real(*args)

    monkeypatch.setattr(E, "_run_chunk", interrupted)
    argv = ["experiment", "sf3/p4", "--trials", "8", "--workers", "1", "--dispatchers", "esterel",
            "--out", str(tmp_path), "--no-plots"]
    assert main(argv) == 130
    err = capsys.readouterr().err
    assert "--resume" in err and "2 trial outcomes kept" in err
    monkeypatch.setattr(E, "_run_chunk", real)
    code, js = run_json(capsys, argv + ["--resume"])
    assert code == 0 and js["problems"][0]["dispatchers"]["esterel"]["trials"] == 8


def test_an_experiment_with_no_plan_from_init_is_refused_before_its_trials(capsys, tmp_path):
    # a world that starts in :init and a planner that finds no plan there: every trial would fail at once
    cmd = "true {domain} {problem}"   # prints no plan
    b = bundled("sf3/p1")
    code = main(["experiment", "--domain", str(b.domain), "--problem", str(b.problem), "--model", str(b.model),
                 "--planner-cmd", cmd, "--trials", "3", "--out", str(tmp_path / "r")])
    err = capsys.readouterr().err
    assert code == 2 and err.startswith("no plan found for ") and "from :init (planner command" in err
    assert len(err.strip().splitlines()) == 1
    assert not (tmp_path / "r" / "trials.jsonl").exists()
