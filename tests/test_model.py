"""Probability models (docs/MODEL.md sections 2 and 6): YAML, the original text format, overrides, errors."""

from __future__ import annotations

import pytest

from olisipo_pgm.data import bundled, expand_names
from olisipo_pgm.errors import ModelError
from olisipo_pgm.model import (ProbabilityModel, belief_from_state, dump_model_yaml, load_model,
                               parse_model_text, parse_model_yaml)

MODEL_NAMES = expand_names(["sf3/*", "af3/*"], with_model=True)


@pytest.mark.parametrize("name", MODEL_NAMES)
def test_every_bundled_probability_file_loads(load_bundled, name):
    b = bundled(name)
    problem = load_bundled(name)
    m = load_model(b.model, problem)
    assert m.source == str(b.model)
    text = b.model.read_text().split("-\n", 1)
    # every ground line of the file is reflected in the model
    for line in text[0].split("\n"):
        if line.strip():
            key, up, down = line.split()
            fact = problem.fact(key)
            assert m.appear(fact) == float(up) and m.disappear(fact) == float(down)
    for line in text[1].split("\n"):
        if line.strip():
            key, success, *effects = line.split()
            action = problem.action(key).name
            assert m.success(action) == float(success)
            for eff in effects:
                pred, p = eff.split("%")
                act = problem.actions[action]
                for lit in act.start_effects + act.end_effects:
                    if lit.fact.startswith(f"({pred} ") or lit.fact == f"({pred})":
                        assert m.effect(action, lit.fact) == float(p)
    assert len(MODEL_NAMES) == 18


def test_defaults(sf3):
    m = ProbabilityModel.default(sf3)
    a = "(go_maintain_machine m1)"
    assert m.success(a) == 1.0 and m.effect(a, "(machine_is_maintained m1)") == 1.0
    assert m.appear("(machine_is_working m1)") == 0.0 and m.disappear("(machine_is_working m1)") == 0.0
    assert m.belief("(machine_is_working m1)") == 1.0 and m.belief("(machine_is_maintained m1)") == 0.0
    assert m.is_deterministic()
    assert m.initial_belief(sf3.facts) == {f: (1.0 if f in sf3.init else 0.0) for f in sf3.facts}


def test_belief_from_state():
    assert belief_from_state({"(a)"}, ["(a)", "(b)"]) == {"(a)": 1.0, "(b)": 0.0}


# -- YAML ------------------------------------------------------------------------------------------


YAML = """\
facts:                 # spontaneous change per layer
  machine_is_working: {appear: 0.1, disappear: 0.02}
  (machine_is_working m3): {disappear: 0.08}
actions:
  go_maintain_machine: {success: 0.75, effects: {machine_is_maintained: 0.85}}
  (go_maintain_machine m2): {success: 0.6}
  (go_maintain_machine m3): {effects: {(machine_is_maintained m3): 0.5}}
initial:
  (machine_is_working m1): 0.9
"""


def test_yaml_schema_and_field_by_field_overrides(sf3):
    m = parse_model_yaml(YAML, sf3, "probs.yaml")
    # the fact entry overrides the predicate's disappear and keeps its appear
    assert m.appear("(machine_is_working m3)") == 0.1 and m.disappear("(machine_is_working m3)") == 0.08
    assert m.appear("(machine_is_working m1)") == 0.1 and m.disappear("(machine_is_working m1)") == 0.02
    assert m.appear("(machine_is_maintained m1)") == 0.0
    # the ground action overrides the schema's success and keeps its effects
    assert m.success("(go_maintain_machine m1)") == 0.75
    assert m.success("(go_maintain_machine m2)") == 0.6
    assert m.effect("(go_maintain_machine m2)", "(machine_is_maintained m2)") == 0.85
    # and the other way round: its own effect, the schema's success
    assert m.success("(go_maintain_machine m3)") == 0.75
    assert m.effect("(go_maintain_machine m3)", "(machine_is_maintained m3)") == 0.5
    # initial belief overrides :init
    assert m.belief("(machine_is_working m1)") == 0.9 and m.belief("(machine_is_working m2)") == 1.0
    assert not m.is_deterministic() and m.source == "probs.yaml"


def test_yaml_effect_fact_key_over_predicate_key(af3):
    text = """
actions:
  go_to_machine:
    effects: {robot_at: 0.7, (robot_at m2): 0.9}
"""
    m = parse_model_yaml(text, af3)
    # go_to_machine m1 m2: deletes (robot_at m1) at start, adds (robot_at m2) at end
    assert m.effect("(go_to_machine m1 m2)", "(robot_at m2)") == 0.9
    assert m.effect("(go_to_machine m1 m2)", "(robot_at m1)") == 0.7
    assert m.effect("(go_to_machine m1 m3)", "(robot_at m3)") == 0.7
    assert m.success("(go_to_machine m1 m2)") == 1.0


def test_yaml_empty_and_round_trip(sf3, tmp_path):
    assert parse_model_yaml("", sf3).is_deterministic()
    assert parse_model_yaml("facts:\nactions:\n", sf3).successes == {}
    m = parse_model_yaml(YAML, sf3)
    f = tmp_path / "dumped.yaml"
    f.write_text(dump_model_yaml(m))
    back = load_model(f, sf3)
    for field in ("successes", "effects", "appears", "disappears", "initial"):
        assert dict(getattr(back, field)) == dict(getattr(m, field)), field


def test_yaml_file_by_suffix_even_if_it_looks_like_text(sf3, tmp_path):
    f = tmp_path / "m.yml"
    f.write_text("facts:\n  (machine_is_working m1): {disappear: 0.5}\n")
    assert load_model(f, sf3).disappear("(machine_is_working m1)") == 0.5


@pytest.mark.parametrize("text, line, message", [
    ("facts:\n  robot_at: {disappear: 0.1}\n", 2, "unknown predicate 'robot_at'"),
    ("facts:\n  (machine_is_working m9): {disappear: 0.1}\n", 2, "unknown fact (machine_is_working m9)"),
    ("facts:\n  machine_is_working: {vanish: 0.1}\n", 2, "unknown field 'vanish', expected appear or disappear"),
    ("facts:\n  machine_is_working: {disappear: 1.3}\n", 2, "expected a probability in [0, 1], found 1.3"),
    ("facts:\n  machine_is_working: {disappear: -0.1}\n", 2, "found -0.1"),
    ("facts:\n  machine_is_working: {disappear: often}\n", 2, "found 'often'"),
    ("facts:\n  machine_is_working: {disappear: .nan}\n", 2, "expected a probability in [0, 1]"),
    ("facts:\n  machine_is_working: {disappear: true}\n", 2, "expected a probability in [0, 1]"),
    ("facts:\n  machine_is_working: {disappear: [0.1]}\n", 2, "expected a number, found a sequence"),
    ("facts: [1, 2]\n", 1, "facts: expected a mapping"),
    ("actions:\n  fly: {success: 0.5}\n", 2, "unknown action 'fly'"),
    ("actions:\n  (go_maintain_machine m7): {success: 0.5}\n", 2, "unknown action (go_maintain_machine m7)"),
    ("actions:\n  go_maintain_machine: {succes: 0.5}\n", 2, "unknown field 'succes'"),
    ("actions:\n  go_maintain_machine: {success: 2}\n", 2, "found 2"),
    ("actions:\n  go_maintain_machine:\n    effects: {machine_is_working: 0.5}\n", 3,
     "action go_maintain_machine has no effect on 'machine_is_working'"),
    ("actions:\n  (go_maintain_machine m1):\n    effects: {(machine_is_maintained m2): 0.5}\n", 3,
     "has no effect on '(machine_is_maintained m2)'"),
    ("initial:\n  machine_is_working: 0.5\n", 2, "initial: expected a fact"),
    ("initial:\n  (machine_is_working m1): 1.5\n", 2, "found 1.5"),
    ("weather:\n  sunny: 1\n", 1, "unknown section 'weather'"),
    ("facts:\n  machine_is_working: {disappear: 0.1\n", 3, "YAML syntax error"),
])
def test_yaml_errors(sf3, text, line, message):
    with pytest.raises(ModelError) as e:
        parse_model_yaml(text, sf3, "probs.yaml")
    assert message in str(e.value)
    assert e.value.path == "probs.yaml" and e.value.line == line
    assert str(e.value).startswith(f"probs.yaml:{line}:")


# -- the original text format --------------------------------------------------------------------------


def test_text_format_with_predicate_entries_and_overrides(sf3):
    text = """\
machine_is_working 0.05 0.01
machine_is_working#m2 0.00 0.30
-
go_maintain_machine 0.7 machine_is_maintained%0.8
go_maintain_machine#m1 0.9
"""
    m = parse_model_text(text, sf3, "p.txt")
    assert m.appear("(machine_is_working m1)") == 0.05 and m.disappear("(machine_is_working m1)") == 0.01
    assert m.appear("(machine_is_working m2)") == 0.0 and m.disappear("(machine_is_working m2)") == 0.3
    assert m.success("(go_maintain_machine m1)") == 0.9 and m.success("(go_maintain_machine m2)") == 0.7
    assert m.effect("(go_maintain_machine m1)", "(machine_is_maintained m1)") == 0.8


def test_text_format_comments_and_blank_lines(sf3, tmp_path):
    f = tmp_path / "p.txt"
    f.write_text("; a comment\n\nmachine_is_working#m1 0.0 0.1 ; trailing\n-\n")
    assert load_model(f, sf3).disappear("(machine_is_working m1)") == 0.1


@pytest.mark.parametrize("text, line, message", [
    ("machine_is_working#m1 0.0\n", 1, "expected 'pred#arg1#arg2 P(F->T) P(T->F)'"),
    ("machine_is_working#m1 0.0 0.1\nrobot_at#m1 0 0\n", 2, "unknown fact (robot_at m1)"),
    ("robot_at 0 0\n", 1, "unknown predicate 'robot_at'"),
    ("machine_is_working#m1 0.0 1.3\n", 1, "expected a probability in [0, 1], found 1.3"),
    ("-\nfly#m1 0.5\n", 2, "unknown action (fly m1)"),
    ("-\ngo_maintain_machine#m1\n", 2, "expected 'action#arg1 P(success) pred%P(effect) ...'"),
    ("-\ngo_maintain_machine#m1 0.5 machine_is_maintained:0.5\n", 2, "expected 'pred%P(effect)'"),
    ("-\ngo_maintain_machine#m1 0.5 machine_is_working%0.5\n", 2, "has no effect on 'machine_is_working'"),
    ("-\ngo_maintain_machine#m1 0.5 machine_is_maintained%x\n", 2, "found 'x'"),
    ("-\n-\n", 2, "a second '-' separator"),
])
def test_text_errors(sf3, text, line, message):
    with pytest.raises(ModelError) as e:
        parse_model_text(text, sf3, "p.txt")
    assert message in str(e.value)
    assert (e.value.path, e.value.line) == ("p.txt", line)


def test_error_columns(sf3):
    with pytest.raises(ModelError) as e:
        parse_model_text("machine_is_working#m1 0.0 1.3\n", sf3, "p.txt")
    assert e.value.col == 27
    with pytest.raises(ModelError) as e:
        parse_model_yaml("facts:\n  machine_is_working: {disappear: 1.3}\n", sf3, "y.yaml")
    assert e.value.col == 35


def test_missing_and_unreadable_files(sf3, tmp_path):
    with pytest.raises(ModelError, match="no such file") as e:
        load_model(tmp_path / "none.yaml", sf3)
    assert e.value.path == str(tmp_path / "none.yaml")
    with pytest.raises(ModelError, match="cannot read the probability file"):
        load_model(tmp_path, sf3)
    binary = tmp_path / "b.yaml"
    binary.write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(ModelError, match="cannot read the probability file"):
        load_model(binary, sf3)


@pytest.mark.parametrize("text", [
    "a: 1\nb: {x: 1, y: 2, x: 3}\na: 2\n",          # the inner mapping is completed, and refused, first
    "a: [{k: 1}, {k: 2, k: 3}]\nb: 1\n",
    "a: &m {p: 1}\nb: *m\nc: {q: 1, q: 2}\n",        # an alias shares its node
    "a: 1\nb: 2\n",
    "a: {b: [1, 2, {c: 3}]}\n",
])
def test_libyaml_composition_refuses_the_duplicate_the_python_loader_refuses(text):
    import yaml

    from olisipo_pgm.model import DuplicateKeyError, UniqueKeyLoader, _compose

    def outcome(compose):
        try:
            return yaml.serialize(compose(text))
        except DuplicateKeyError as exc:
            return (exc.key, exc.first.line, exc.first.column, exc.second.line, exc.second.column)

    assert outcome(_compose) == outcome(lambda t: yaml.compose(t, Loader=UniqueKeyLoader))


def test_ipc_probability_files_read_the_same_with_libyaml(monkeypatch):
    import yaml

    from olisipo_pgm import model as M
    from olisipo_pgm.pddl import load_problem

    b = bundled("ipc/driverlog/p01")
    problem = load_problem(*b.pddl_paths())
    fast = load_model(b.model, problem)
    monkeypatch.setattr(M, "_compose", lambda t: yaml.compose(t, Loader=M.UniqueKeyLoader))
    M._scalar_value.cache_clear()
    assert load_model(b.model, problem) == fast
