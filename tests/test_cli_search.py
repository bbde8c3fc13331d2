"""Budgets from the command line: ``olisipo search --budget`` and ``olisipo simulate --pgen-budget`` (issue 12)."""

from __future__ import annotations

import json

import pytest

from olisipo_pgm.cli import build_parser, main
from olisipo_pgm.cli.search import DEFAULT_BUDGET


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_search_has_a_default_budget_documented_in_its_help():
    args = build_parser().parse_args(["search", "sf3/p1"])
    assert args.budget == DEFAULT_BUDGET
    help_text = build_parser()._subparsers._group_actions[0].choices["search"].format_help()
    assert f"default {DEFAULT_BUDGET:g} s" in help_text and "'none'" in help_text


def test_search_budget_none_is_an_unbounded_proof(capsys):
    code, out, _ = run(capsys, "search", "sf3/p1", "--budget", "none", "--json")
    data = json.loads(out)
    assert code == 0 and data["optimal"] and data["budget"] is None and data["budget_bound"] is False


def test_search_says_when_the_budget_bound(capsys):
    code, out, _ = run(capsys, "search", "sf3/p1", "--budget", "0", "--json")
    data = json.loads(out)
    assert code == 0 and data["budget"] == 0.0 and data["budget_bound"] is True and not data["optimal"]
    assert data["p_bound"] >= data["p_success"]
    code, out, _ = run(capsys, "search", "sf3/p1", "--budget", "0")
    assert "the budget of 0 s (--budget) ended the search before its proof" in out
    code, out, _ = run(capsys, "search", "sf3/p1", "--max-nodes", "2")
    assert "the budget of 2 nodes ended the search" in out
    code, out, _ = run(capsys, "search", "sf3/p1")
    assert "proven optimal" in out and "budget:" not in out


@pytest.mark.parametrize("argv, flag", [
    (["search", "sf3/p1", "--budget", "never"], "--budget"),
    (["simulate", "sf3/p1", "--dispatcher", "olisipo", "--pgen-budget", "0"], "--pgen-budget"),
    (["simulate", "sf3/p1", "--dispatcher", "olisipo", "--pgen-budget", "inf"], "--pgen-budget"),
    (["simulate", "sf3/p1", "--dispatcher", "olisipo", "--pgen-budget", "0nodes"], "--pgen-budget"),
    (["simulate", "sf3/p1", "--dispatcher", "olisipo", "--pgen-budget", "2.5nodes"], "--pgen-budget"),
    (["experiment", "sf3/p1", "--pgen-budget", "lots"], "--pgen-budget"),
])
def test_bad_budgets_are_refused_in_one_line(capsys, argv, flag):
    with pytest.raises(SystemExit) as e:
        main(argv)
    err = capsys.readouterr().err.strip()
    assert e.value.code == 2 and len(err.splitlines()) == 1 and flag in err


@pytest.mark.parametrize("argv, text", [
    (["simulate", "sf3/p1", "--trials", "2", "--pgen-budget", "1"], "open loop runs no PGen"),
    (["simulate", "sf3/p1", "--dispatcher", "esterel", "--trials", "2", "--pgen-budget", "1"],
     "dispatcher esterel runs no PGen"),
])
def test_simulate_refuses_a_budget_nothing_would_use(capsys, argv, text):
    code, _, err = run(capsys, *argv)
    assert code == 2 and len(err.strip().splitlines()) == 1 and text in err


def test_simulate_records_its_pgen_budget(capsys):
    code, out, _ = run(capsys, "simulate", "sf3/p1", "--dispatcher", "olisipo", "--trials", "2",
                       "--pgen-budget", "5", "--json")
    data = json.loads(out)
    assert data["pgen_budget"] == {"nodes": None, "seconds": 5.0} and data["trials"] == 2
    # a generous budget binds no search on SF3, so the trials are those of the default budget (in nodes)
    # and of none
    code2, out2, _ = run(capsys, "simulate", "sf3/p1", "--dispatcher", "olisipo", "--trials", "2", "--json")
    assert json.loads(out2)["outcomes"] == data["outcomes"]
    assert json.loads(out2)["pgen_budget"] == {"nodes": 10000, "seconds": None}
    code3, out3, _ = run(capsys, "simulate", "sf3/p1", "--dispatcher", "olisipo", "--trials", "2",
                         "--pgen-budget", "none", "--json")
    assert json.loads(out3)["outcomes"] == data["outcomes"]
    assert json.loads(out3)["pgen_budget"] == {"nodes": None, "seconds": None}
