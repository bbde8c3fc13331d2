"""Tests of the generated factory problems and random probability files."""

from __future__ import annotations

import numpy as np
import pytest

from olisipo_pgm.errors import InputError
from olisipo_pgm.data import bundled
from olisipo_pgm.generator import (ModelRanges, dump_model_text, factory_domain, factory_problem,
                                   random_model, write_factory, write_models)
from olisipo_pgm.model import load_model, parse_model_text, parse_model_yaml, dump_model_yaml
from olisipo_pgm.pddl import Happening, load_problem


@pytest.mark.parametrize("kind", ["sf", "af"])
def test_three_machines_match_the_bundled_problem(tmp_path, kind, load_bundled):
    g = write_factory(tmp_path, kind, 3)
    ours = load_problem(g.domain, g.problem)
    theirs = load_bundled(f"{kind}3")
    assert ours.facts == theirs.facts
    assert ours.init == theirs.init
    assert set(ours.goal) == set(theirs.goal)
    assert dict(ours.actions) == dict(theirs.actions)


@pytest.mark.parametrize("kind,m", [("sf", 1), ("sf", 7), ("af", 2), ("af", 10)])
def test_factory_sizes(tmp_path, kind, m):
    g = write_factory(tmp_path, kind, m, configs=3, seed=1)
    p = load_problem(g.domain, g.problem)
    n_actions = m if kind == "sf" else m + m * m
    assert len(p.actions) == n_actions
    assert len(p.goal) == m
    assert [x.name for x in g.models] == ["p1.yaml", "p2.yaml", "p3.yaml"]
    for path in g.models:
        load_model(path, p)  # every file names only facts and actions of the problem


def test_sequential_plan_of_the_generated_af_problem_is_valid(tmp_path):
    g = write_factory(tmp_path, "af", 4)
    p = load_problem(g.domain, g.problem)
    order = []
    here = "m1"
    for i in range(1, 5):
        m = f"m{i}"
        if m != here:
            order += [Happening.parse(f"start (go_to_machine {here} {m})"),
                      Happening.parse(f"end (go_to_machine {here} {m})")]
            here = m
        order += [Happening.parse(f"start (maintain_machine {m})"),
                  Happening.parse(f"end (maintain_machine {m})")]
    assert p.run(order).valid


def test_bad_arguments():
    with pytest.raises(InputError, match="factory kind"):
        factory_domain("xf")
    with pytest.raises(InputError, match="positive number"):
        factory_problem("sf", 0)
    with pytest.raises(InputError, match="ModelRanges.success"):
        ModelRanges(success=(0.9, 0.1))


def test_random_model_is_seeded_and_within_ranges(load_bundled):
    p = load_bundled("af3")
    r = ModelRanges(success=(0.5, 0.6), effect=(0.8, 0.9), appear=(0.0, 0.01), disappear=(0.02, 0.05))
    m1 = random_model(p, 11, r)
    assert m1 == random_model(p, np.random.default_rng(11), r)
    assert m1 != random_model(p, 12, r)
    for a in p.actions:
        assert 0.5 <= m1.success(a) <= 0.6
        for lit in (*p.actions[a].start_effects, *p.actions[a].end_effects):
            assert 0.8 <= m1.effect(a, lit.fact) <= 0.9
    for f in p.facts:
        assert 0.0 <= m1.appear(f) <= 0.01
        assert 0.02 <= m1.disappear(f) <= 0.05  # every af3 fact is mentioned by some action
    assert m1.initial == {}
    assert m1.belief("(robot_at m1)") == 1.0 and m1.belief("(robot_at m2)") == 0.0


def test_change_static_leaves_unchanged_facts_alone(load_bundled):
    p = load_bundled("skip_door/r1_w3")
    m = random_model(p, 5, ModelRanges(disappear=(0.1, 0.2)), change_static=False)
    assert m.disappear("(connected wp1 wp2)") == 0.0
    assert m.disappear("(door_at door1 wp1)") == 0.0
    assert m.disappear("(robot_at mbot wp2)") > 0.0
    m2 = random_model(p, 5, ModelRanges(disappear=(0.1, 0.2)), change_static=True)
    assert m2.disappear("(connected wp1 wp2)") > 0.0


@pytest.mark.parametrize("name", ["af3", "sf3", "delivery/w4_m3_g2"])
def test_text_and_yaml_round_trip(load_bundled, name):
    p = load_bundled(name)
    m = random_model(p, 2)
    from_text = parse_model_text(dump_model_text(m, p), p)
    from_yaml = parse_model_yaml(dump_model_yaml(m), p)
    for other in (from_text, from_yaml):
        assert dict(other.successes) == dict(m.successes)
        assert dict(other.effects) == dict(m.effects)
        assert dict(other.appears) == dict(m.appears)
        assert dict(other.disappears) == dict(m.disappears)


def test_text_format_refuses_what_it_cannot_hold(load_bundled):
    p = load_bundled("af3")
    m = load_model(bundled("af3/p1").model, p)
    from dataclasses import replace
    with pytest.raises(InputError, match="initial belief"):
        dump_model_text(replace(m, initial={"(robot_at m1)": 0.5}), p)
    effects = dict(m.effects)
    effects[("(go_to_machine m1 m2)", "(robot_at m1)")] = 0.5  # differs from (robot_at m2)
    with pytest.raises(InputError, match="keys effects by predicate"):
        dump_model_text(replace(m, effects=effects), p)


def test_write_models_is_prefix_stable(tmp_path, load_bundled):
    p = load_bundled("sf3")
    a = write_models(tmp_path / "a", p, configs=2, seed=4, fmt="text")
    b = write_models(tmp_path / "b", p, configs=4, seed=4, fmt="text")
    assert [x.name for x in a] == ["p1.txt", "p2.txt"]
    assert a[0].read_text() == b[0].read_text() and a[1].read_text() == b[1].read_text()
    assert b[2].read_text() != b[3].read_text()
    with pytest.raises(InputError, match="fmt"):
        write_models(tmp_path, p, fmt="json")
