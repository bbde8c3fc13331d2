"""A world that differs from the belief: --world-model, oracle runs, the world's ceiling (docs/MODEL.md §10)."""

from __future__ import annotations

import dataclasses
import json

from olisipo_pgm.cli import main
from olisipo_pgm.data import bundled
from olisipo_pgm.dispatch import dispatcher_colour, dispatcher_role, oracle_base
from olisipo_pgm.experiment import bundled_config, compute_ceiling, run_experiment


def _lines(path):
    return sorted(json.dumps(json.loads(x), sort_keys=True) for x in path.read_text().splitlines() if x.strip())


def test_a_world_on_the_believed_model_changes_no_trial(tmp_path):
    c = bundled_config("sf3/p1")
    plain = run_experiment([c], ["olisipo", "esterel"], trials=6, out=tmp_path / "a")
    same = run_experiment([dataclasses.replace(c, world_model=c.model)], ["olisipo", "esterel"], trials=6,
                          out=tmp_path / "b")
    a, b = plain.outcomes, same.outcomes
    assert [o for o in b if oracle_base(o.dispatcher) is None] == list(a)
    # the oracles believe the same model on the same streams: the same trials, under their own label
    oracles = [dataclasses.replace(o, dispatcher=oracle_base(o.dispatcher)) for o in b
               if oracle_base(o.dispatcher) is not None]
    assert sorted(oracles, key=lambda o: (o.dispatcher, o.trial)) == sorted(a, key=lambda o: (o.dispatcher, o.trial))
    settings = json.loads((tmp_path / "b" / "settings.json").read_text())
    assert settings["models"] == {"sf3/p1": c.model} and settings["world_models"] == {"sf3/p1": c.model}
    assert "world_models" not in json.loads((tmp_path / "a" / "settings.json").read_text())


def test_the_world_follows_its_model_and_the_dispatchers_their_belief(tmp_path):
    c = bundled_config("sf3/p1")
    # a deterministic world: every dispatcher succeeds whatever it believes
    r = run_experiment([dataclasses.replace(c, world_model="deterministic")], ["olisipo", "esterel"], trials=10,
                       out=tmp_path / "det")
    assert all(o.success and o.replans == 0 for o in r.outcomes)
    assert {o.dispatcher for o in r.outcomes} == {"olisipo", "esterel", "olisipo@oracle", "esterel@oracle"}
    # a perturbed world under a deterministic belief fails some trials; the world's draws are those of
    # sf3/p1 itself, so the oracle's trials are the plain run's
    det = dataclasses.replace(c, model=None, world_model=c.model)
    r = run_experiment([det], ["olisipo"], trials=20, out=tmp_path / "wrong")
    plain = run_experiment([c], ["olisipo"], trials=20, out=tmp_path / "plain")
    believed = [o for o in r.outcomes if o.dispatcher == "olisipo"]
    oracle = [dataclasses.replace(o, dispatcher="olisipo") for o in r.outcomes if o.dispatcher == "olisipo@oracle"]
    assert not all(o.success for o in believed)
    assert oracle == list(plain.outcomes)
    s = r.summaries[0]
    assert set(s.dispatchers) == {"olisipo", "olisipo@oracle"}


def test_the_ceiling_is_the_world_s_optimum(tmp_path):
    c = bundled_config("sf3/p1")
    assert compute_ceiling(dataclasses.replace(c, world_model="deterministic"), 200).p_optimal_give_up == 1.0
    world = dataclasses.replace(bundled_config("sf3/p5"), name="sf3/p1")
    wrong = dataclasses.replace(c, world_model=world.model)
    assert compute_ceiling(wrong, 200).p_optimal_give_up == compute_ceiling(world, 200).p_optimal_give_up
    assert compute_ceiling(wrong, 200).p_optimal_give_up != compute_ceiling(c, 200).p_optimal_give_up


def test_oracle_labels_in_the_report():
    assert dispatcher_role("olisipo@oracle") == "paper" and dispatcher_colour("esterel@oracle") == "#d95f02"
    from olisipo_pgm.experiment import TrialOutcome, summarise
    from olisipo_pgm.report import table_markdown, table_rows

    outs = [TrialOutcome("p", d, k, k < s, 0, 6) for d, s in (("esterel", 1), ("olisipo", 2), ("olisipo@oracle", 3))
            for k in range(4)]
    rows = table_rows(summarise(outs))
    assert rows[0]["olisipo_loss"] == 0.25 and "esterel_loss" not in rows[0]
    assert not any("vs_olisipo@oracle" in k for k in rows[0])      # an oracle is no baseline
    text = table_markdown(summarise(outs))
    assert "loss of olisipo (oracle − believed)" in text and "improvement olisipo@oracle" not in text


def test_cli_world_model(tmp_path, capsys):
    out = tmp_path / "r"
    assert main(["experiment", "sf3/p1", "--world-model", "sf3/p5", "--trials", "6", "--workers", "1",
                 "--dispatchers", "olisipo", "--out", str(out), "--no-plots", "--json"]) == 0
    got = json.loads(capsys.readouterr().out)
    assert set(got["problems"][0]["dispatchers"]) == {"olisipo", "olisipo@oracle"}
    summary = json.loads((out / "summary.json").read_text())
    assert summary["settings"]["world_models"]["sf3/p1"] == str(bundled("sf3/p5").model)
    assert main(["simulate", "sf3/p1", "--world-model", "deterministic", "--dispatcher", "olisipo", "--trials", "5",
                 "--json"]) == 0
    sim = json.loads(capsys.readouterr().out)
    assert sim["successes"] == 5 and sim["world_model"] == "deterministic"
    assert main(["simulate", "sf3/p1", "--world-model", "deterministic", "--open-loop", "--trials", "50",
                 "--json"]) == 0
    sim = json.loads(capsys.readouterr().out)
    assert sim["p_success"] == sim["p_world_model"] == 1.0 and sim["p_model"] < 1.0
    assert main(["experiment", "sf3/p1", "--world-model", str(tmp_path / "none.yaml"), "--out", str(out)]) == 2
    assert "--world-model: no such file" in capsys.readouterr().err
