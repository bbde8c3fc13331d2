"""``olisipo evaluate`` through ``main([...])``."""

from __future__ import annotations

import json

import pytest

from olisipo_pgm.cli import main

M1 = ["start (go_maintain_machine m1)", "end (go_maintain_machine m1)"]


def _json(capsys):
    return json.loads(capsys.readouterr().out)


def test_order_json_both_methods(capsys):
    assert main(["evaluate", "sf3/p1", "--order", *M1, "--json"]) == 0
    out = _json(capsys)
    assert out["order"] == M1
    assert out["fast"]["p_actions"] == pytest.approx(0.75 * 0.98)
    assert out["exact"]["p_actions"] == pytest.approx(out["fast"]["p_actions"], abs=1e-12)
    assert out["exact"]["p_success"] == pytest.approx(out["fast"]["p_success"], abs=1e-12)
    assert out["exact"]["nodes"] > 0


def test_method_fast_only_and_order_file(tmp_path, capsys):
    f = tmp_path / "order.txt"
    f.write_text("; machine one\n" + "\n".join(M1) + "\n\n")
    assert main(["evaluate", "sf3/p1", "--order-file", str(f), "--method", "fast", "--json"]) == 0
    out = _json(capsys)
    assert set(out) == {"order", "fast"} and out["order"] == M1


def test_plan_order_by_default(capsys):
    """Without --order: the plan's happenings by time (tamer plans SF3 as three parallel actions)."""
    assert main(["evaluate", "sf3/p1", "--json"]) == 0
    out = _json(capsys)
    assert len(out["order"]) == 6
    assert {h.split(" ", 1)[0] for h in out["order"][:3]} == {"start"}
    assert 0.0 < out["fast"]["p_success"] <= out["fast"]["p_actions"] < 1.0


def test_state_file_sets_the_belief(tmp_path, capsys):
    state = tmp_path / "state.yaml"
    state.write_text("- (machine_is_working m2)\n- (machine_is_working m3)\n")
    assert main(["evaluate", "sf3/p1", "--order", *M1, "--state", str(state), "--json"]) == 0
    out = _json(capsys)
    assert out["fast"]["p_actions"] == 0.0 and out["exact"]["p_actions"] == 0.0


def test_text_output_and_draw(tmp_path, capsys):
    dot = tmp_path / "dbn.dot"
    assert main(["evaluate", "sf3/p1", "--order", *M1, "--draw", str(dot)]) == 0
    text = capsys.readouterr().out
    assert "P(A) = 0.735000" in text and "pruned DBN" in text
    assert dot.read_text().startswith("digraph")


def test_unknown_happening_is_one_line_exit_2(capsys):
    assert main(["evaluate", "sf3/p1", "--order", "start (fly m1)"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "fly m1" in err


def test_structurally_invalid_order_exit_2(capsys):
    assert main(["evaluate", "sf3/p1", "--order", "end (go_maintain_machine m1)"]) == 2
    assert "not open" in capsys.readouterr().err


def test_bad_order_file_names_the_line(tmp_path, capsys):
    f = tmp_path / "order.txt"
    f.write_text(M1[0] + "\nstart (nothing)\n")
    assert main(["evaluate", "sf3/p1", "--order-file", str(f)]) == 2
    assert f"{f}:2:1:" in capsys.readouterr().err


def test_search_and_evaluate_agree_with_an_initial_belief(tmp_path, capsys):
    # Issue: `olisipo search` without --state dropped the probability file's layer-0 belief, so
    # its p_success for Γ differed from `olisipo evaluate`'s for the same order.
    import json as _json

    from olisipo_pgm.cli import main as _main

    model = tmp_path / "m.yaml"
    model.write_text("actions:\n  go_maintain_machine: {success: 0.75, effects: {machine_is_maintained: 0.85}}\n"
                     "facts:\n  machine_is_working: {disappear: 0.02}\n"
                     "initial:\n  (machine_is_working m1): 0.9\n")
    assert _main(["search", "sf3", "--model", str(model), "--json"]) == 0
    found = _json.loads(capsys.readouterr().out)
    assert _main(["evaluate", "sf3", "--model", str(model), "--json", "--order", *found["order"]]) == 0
    ev = _json.loads(capsys.readouterr().out)
    assert found["p_success"] == ev["fast"]["p_success"]
    assert abs(found["p_success"] - ev["exact"]["p_success"]) < 1e-12
    # without the belief (every fact of :init certain) the value is another one
    plain = tmp_path / "plain.yaml"
    plain.write_text(model.read_text().split("initial:")[0])
    assert _main(["evaluate", "sf3", "--model", str(plain), "--json", "--order", *found["order"]]) == 0
    assert _json.loads(capsys.readouterr().out)["fast"]["p_success"] != found["p_success"]


@pytest.mark.parametrize("method", ["einsum", "agrum"])
def test_method_by_exact_name(method, capsys):
    pytest.importorskip("pyagrum" if method == "agrum" else "opt_einsum")
    order = ["start (go_maintain_machine m1)", "end (go_maintain_machine m1)"]
    assert main(["evaluate", "sf3/p1", "--order", *order, "--method", method, "--json"]) == 0
    out = _json(capsys)
    assert out["exact"]["method"] == method
    assert out["exact"]["p_success"] == pytest.approx(out["fast"]["p_success"], abs=1e-12)


def test_values_below_the_smallest_float_are_given_by_their_log10(tmp_path, capsys):
    """Success 1e-30 per action on a 12-machine chain: P(A) is about 10^-360; 0 is never printed for it."""
    import math
    from types import MappingProxyType

    from olisipo_pgm.generator import factory_domain, factory_problem, random_model
    from olisipo_pgm.model import dump_model_yaml
    from olisipo_pgm.pddl import load_problem

    (tmp_path / "d.pddl").write_text(factory_domain("sf"))
    (tmp_path / "p.pddl").write_text(factory_problem("sf", 12))
    problem = load_problem(tmp_path / "d.pddl", tmp_path / "p.pddl")
    model = random_model(problem, 5)
    tiny = tmp_path / "tiny.yaml"
    tiny.write_text(dump_model_yaml(type(model)(**{
        **{k: getattr(model, k) for k in ("effects", "appears", "disappears", "initial", "init", "source")},
        "successes": MappingProxyType({a: 1e-30 for a in problem.actions})})))
    order = tmp_path / "order.txt"
    order.write_text("".join(f"{k} (go_maintain_machine m{i})\n" for i in range(1, 13) for k in ("start", "end")))
    args = ["evaluate", str(tmp_path / "d.pddl"), str(tmp_path / "p.pddl"), "--model", str(tiny),
            "--order-file", str(order), "--method"]
    assert main([*args, "both", "--json"]) == 0
    out = _json(capsys)
    fast = out["fast"]
    assert fast["p_actions"] is None and fast["p_success"] is None
    assert -400 < fast["log10_p_success"] < fast["log10_p_actions"] < -308
    assert out["exact"]["p_success"] < 2.0 ** -1022     # pgmpy multiplies plain floats
    assert main([*args, "both"]) == 0
    text = capsys.readouterr().out
    line = next(x for x in text.splitlines() if x.startswith("fast"))
    assert f"P(A ∩ G) = 10^{fast['log10_p_success']:.3f}" in line and "0.000000" not in line
    assert "exact inference underflows" in text
    assert math.isfinite(fast["log10_p_actions"])


def test_exact_limit_skips_exact_inference_in_one_line_after_the_fast_line(capsys):
    assert main(["evaluate", "sf3/p1", "--order", *M1, "--exact-limit", "1"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[-2].startswith("fast   P(A) = ")
    assert lines[-1].startswith("exact  skipped: its largest factor would span at least ")
    assert lines[-1].endswith("above --exact-limit 1")
    assert main(["evaluate", "sf3/p1", "--order", *M1, "--exact-limit", "1", "--json"]) == 0
    out = _json(capsys)
    assert "exact" not in out and out["exact_skipped"]["exact_limit"] == 1
    bound = out["exact_skipped"]["largest_factor"]    # the first factor above the limit: a lower bound
    assert bound > 1 and out["exact_skipped"]["largest_factor_is_lower_bound"]
    assert main(["evaluate", "sf3/p1", "--order", *M1, "--json"]) == 0
    width = _json(capsys)["exact"]["largest_factor"]
    assert width >= bound
    for limit in (width - 1, width):   # skipped just below the largest factor, run at it
        assert main(["evaluate", "sf3/p1", "--order", *M1, "--exact-limit", str(limit), "--json"]) == 0
        assert ("exact" in _json(capsys)) == (limit == width)
