"""Believed models drawn around the world's (--misspecify, docs/MODEL.md §10)."""

from __future__ import annotations

import json
import math

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from olisipo_pgm.cli import main
from olisipo_pgm.data import bundled
from olisipo_pgm.experiment import bundled_config
from olisipo_pgm.misspecify import ground_parameters, misspecified_configs, misspecify_model, perturb
from olisipo_pgm.model import load_model


@given(st.floats(0.001, 0.999), st.floats(-5, 5))
def test_perturb_adds_to_the_log_odds(p, eps):
    q = perturb(p, eps)
    assert 0.0 < q < 1.0
    assert math.isclose(math.log(q / (1 - q)), math.log(p / (1 - p)) + eps, abs_tol=1e-6)


def test_a_draw_moves_every_uncertain_parameter_and_keeps_the_certain_ones(sf3):
    truth = load_model(bundled("sf3/p1").model, sf3)
    m = misspecify_model(truth, sf3, 1.0, np.random.default_rng(3))
    again = misspecify_model(truth, sf3, 1.0, np.random.default_rng(3))
    assert m == again                                            # seeded
    moved = kept = 0
    for kind, key, fact in ground_parameters(sf3):
        get = {"success": lambda: (truth.success(key), m.success(key)),
               "effect": lambda: (truth.effect(key, fact), m.effect(key, fact)),
               "appear": lambda: (truth.appear(key), m.appear(key)),
               "disappear": lambda: (truth.disappear(key), m.disappear(key))}[kind]
        t, b = get()
        if t in (0.0, 1.0):
            assert b == t
            kept += 1
        else:
            assert b != t and 0 < b < 1
            moved += 1
    assert moved > 10 and kept > 0


def test_configs_record_their_draws_and_share_the_world_s_streams(tmp_path):
    c = bundled_config("sf3/p1")
    drawn = misspecified_configs([c], [0.0, 2.0], 2, 7, tmp_path)
    assert [(x.name, s, j) for x, s, j in drawn] == [("sf3/p1~σ=0#0", 0.0, 0), ("sf3/p1~σ=0#1", 0.0, 1),
                                                     ("sf3/p1~σ=2#0", 2.0, 0), ("sf3/p1~σ=2#1", 2.0, 1)]
    assert all(x.world_model == c.model and x.stream == f"sf3/p1#{j}" for x, _, j in drawn)
    assert misspecified_configs([c], [1.0], 1, 7, tmp_path / "one")[0][0].stream == "sf3/p1"
    from olisipo_pgm.pddl import load_problem

    p = load_problem(c.domain, c.problem)
    truth = load_model(c.model, p)
    zero = [load_model(x.model, p) for x, s, _ in drawn if s == 0]
    two = [load_model(x.model, p) for x, s, _ in drawn if s == 2]
    a = "(go_maintain_machine m1)"
    assert all(z.success(a) == truth.success(a) for z in zero)   # σ = 0: the world's own model
    assert two[0].success(a) != two[1].success(a)                 # two draws differ
    assert misspecified_configs([c], [2.0], 2, 7, tmp_path / "again")[1][0].model != drawn[3][0].model
    assert (tmp_path / "again" / "sf3_p1_2_1.yaml").read_text() == (tmp_path / "sf3_p1_2_1.yaml").read_text()


def test_cli_misspecify(tmp_path, capsys):
    out = tmp_path / "r"
    assert main(["experiment", "sf3/p1", "--misspecify", "0,1", "--trials", "5", "--workers", "1",
                 "--dispatchers", "olisipo,esterel", "--out", str(out), "--no-plots", "--json"]) == 0
    got = json.loads(capsys.readouterr().out)
    rows = {p["name"]: p["dispatchers"] for p in got["problems"]}
    assert set(rows) == {"sf3/p1~σ=0", "sf3/p1~σ=1"}
    assert set(rows["sf3/p1~σ=1"]) == {"olisipo", "esterel"}       # σ = 0 is the oracle: no oracle runs
    # Esterel ignores the probabilities: on the shared streams its trials are the same at every σ
    assert rows["sf3/p1~σ=0"]["esterel"] == rows["sf3/p1~σ=1"]["esterel"]
    settings = json.loads((out / "summary.json").read_text())["settings"]
    assert settings["misspecify"]["sigmas"] == [0.0, 1.0]
    assert settings["misspecify"]["configurations"]["sf3/p1~σ=1"]["believed"].endswith("sf3_p1_1.yaml")
    assert main(["experiment", "sf3/p1", "--misspecify", "-1", "--out", str(out)]) == 2
    assert "--misspecify" in capsys.readouterr().err
