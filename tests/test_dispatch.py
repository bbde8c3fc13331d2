"""The dispatcher registry: entries, roles and colours, options read from the factories, plug-ins in workers."""

from __future__ import annotations

import json
import sys
import textwrap

import pytest

from olisipo_pgm.cli import main
from olisipo_pgm.dispatch import (DEFAULT_PGEN_NODES, DISPATCHERS, ROLES, DispatcherOption, check_options,
                                  describe_dispatcher, dispatcher_colour, dispatcher_role, make_dispatcher, options_for,
                                  parse_dispatcher_option, register_dispatcher)
from olisipo_pgm.errors import InputError
from olisipo_pgm.experiment import bundled_config, run_experiment
from olisipo_pgm.model import ProbabilityModel
from olisipo_pgm.planning import CachedPlanner, make_planner
from olisipo_pgm.registry import Entry, Plugin, Registry, adopt, check_target

#: A user's own dispatcher, in a file of its own, registered with one line (as the README shows).
PLUGIN = '''
from olisipo_pgm.baselines import EsterelDispatcher
from olisipo_pgm.dispatch import register_dispatcher


class Patient(EsterelDispatcher):
    """Esterel with a replan budget of its own (an option, read from create's signature)."""

    name = "patient"

    @classmethod
    def create(cls, problem, model, planner, *, max_replans=10, max_happenings=200, patience: int = 3):
        return cls(problem, planner, max_replans=min(max_replans, patience), max_happenings=max_happenings)


register_dispatcher("patient", "{module}:Patient", "Esterel with a smaller replan budget", colour="#e7298a")
'''


@pytest.fixture
def plugin(tmp_path, monkeypatch):
    """Write the user's module into a folder of its own on ``sys.path``, import it; unregister it after."""
    module = f"user_dispatchers_{tmp_path.name.replace('-', '_')}"
    (tmp_path / f"{module}.py").write_text(textwrap.dedent(PLUGIN).replace("{module}", module))
    monkeypatch.syspath_prepend(str(tmp_path))
    __import__(module)
    yield module
    DISPATCHERS.unregister("patient")
    sys.modules.pop(module, None)


# -- the registry ------------------------------------------------------------------------------------


def test_the_project_s_dispatchers_with_their_roles_and_colours():
    assert list(DISPATCHERS) == ["olisipo", "esterel", "sequential", "olisipo-plus", "optimal", "olisipo-once",
                               "olisipo-learn"]
    assert {n: DISPATCHERS[n].role for n in DISPATCHERS} == {
        "olisipo": "paper", "esterel": "baseline", "sequential": "baseline", "olisipo-plus": "refined",
        "optimal": "ceiling", "olisipo-once": "refined",
        "olisipo-learn": "refined"}
    assert set(dispatcher_role(n) for n in DISPATCHERS) <= set(ROLES)
    # the figures' colours before the roles came in (report.py's _COLORS): the same figures
    assert [dispatcher_colour(n) for n in ("esterel", "olisipo", "sequential", "olisipo-plus", "x")] == [
        "#d95f02", "#1b9e77", "#7570b3", "0.5", "0.5"]
    assert dispatcher_role("not-registered") == "baseline"
    assert not any(DISPATCHERS[n].plugin for n in DISPATCHERS)
    assert "Esterel" in describe_dispatcher("esterel")


def test_registering_refuses_a_taken_name_a_bad_role_and_the_main_script():
    try:
        register_dispatcher("mine", "olisipo_pgm.baselines:SequentialDispatcher", "mine")
        register_dispatcher("mine", "olisipo_pgm.baselines:SequentialDispatcher", "mine, again")   # same target
        assert describe_dispatcher("mine") == "mine, again"
        with pytest.raises(ValueError, match="'mine' is taken by olisipo_pgm.baselines:SequentialDispatcher"):
            register_dispatcher("mine", "olisipo_pgm.baselines:EsterelDispatcher", "another")
    finally:
        DISPATCHERS.unregister("mine")
    with pytest.raises(ValueError, match="unknown role 'ours'"):
        register_dispatcher("mine", "olisipo_pgm.baselines:SequentialDispatcher", "mine", role="ours")
    with pytest.raises(ValueError, match="in the main script"):
        register_dispatcher("mine", "__main__:Mine", "mine")
    with pytest.raises(ValueError, match="expected 'package.module:attribute'"):
        register_dispatcher("mine", "olisipo_pgm.baselines.SequentialDispatcher", "mine")
    assert "mine" not in DISPATCHERS


def test_an_unknown_name_is_one_line_naming_the_choices():
    with pytest.raises(InputError, match=r"^unknown dispatcher 'rosplan': expected one of olisipo, esterel,"):
        make_dispatcher("rosplan", None, None, None)


def test_a_registry_lists_without_importing_and_sends_only_plug_ins():
    r = Registry("thing", "my_package.things:THINGS")
    r.register(Entry("own", "olisipo_pgm.optimal:OptimalDispatcher", "the package's own"))
    r.register(Entry("theirs", "not_a_module_anyone_has:Thing", "a plug-in, never imported here"))
    assert list(r) == ["own", "theirs"] and repr(r) == "THINGS(own, theirs)"
    assert r.plugins(["own", "theirs", "absent"]) == (Plugin("my_package.things:THINGS", r["theirs"], None),)
    with pytest.raises(ModuleNotFoundError):
        r["theirs"].resolve()
    assert check_target("a.b:C.d") == ("a.b", "C.d")


def test_adopt_registers_a_plug_in_in_its_home_registry():
    entry = DISPATCHERS["esterel"].__class__("adopted", "some_user_module:Thing", "from a task")
    try:
        adopt([Plugin(DISPATCHERS.home, entry)])
        adopt([Plugin(DISPATCHERS.home, entry)])          # a second task of the same worker
        assert DISPATCHERS["adopted"] == entry
        # a later run's plug-in of the same name (the pool's workers outlive runs) replaces it
        other = entry.__class__("adopted", "another_module:Thing", "a different one")
        adopt([Plugin(DISPATCHERS.home, other)])
        assert DISPATCHERS["adopted"] == other
        # a built-in name is never taken over
        with pytest.raises(ValueError, match="'esterel' is taken by olisipo_pgm.baselines:EsterelDispatcher"):
            adopt([Plugin(DISPATCHERS.home, entry.__class__("esterel", "another_module:Thing", "x"))])
    finally:
        DISPATCHERS.unregister("adopted")


@pytest.mark.slow   # 5 s: two pooled runs; a plug-in in two workers runs in the fast tier
def test_two_runs_with_different_plug_ins_of_one_name_in_a_reused_pool(plugin, tmp_path, monkeypatch):
    # the README's example after this module's: the same name, another module, the same loky workers
    configs = [bundled_config("sf3/p1")]
    first = run_experiment(configs, ["patient"], trials=2, seed=1, workers=2, out=tmp_path / "a", chunk_size=1)
    DISPATCHERS.unregister("patient")
    (tmp_path / "other_patient.py").write_text(textwrap.dedent(PLUGIN).replace("{module}", "other_patient")
                                               .replace("min(max_replans, patience)", "0"))
    __import__("other_patient")
    try:
        second = run_experiment(configs, ["patient"], trials=2, seed=1, workers=2, out=tmp_path / "b",
                                chunk_size=1)
    finally:
        sys.modules.pop("other_patient", None)
    assert all(o.replans == 0 for o in second.outcomes) and len(first.outcomes) == 2


# -- options: read from create's signature -----------------------------------------------------------


def test_options_are_the_factories_keyword_parameters():
    assert list(DISPATCHERS["olisipo"].options()) == ["budget", "max_nodes", "warm_start"]
    assert list(DISPATCHERS["olisipo-plus"].options()) == ["budget", "max_nodes", "max_orders", "rollouts",
                                                            "episode_budget", "leave_states"]
    assert dict(DISPATCHERS["esterel"].options()) == {} == dict(DISPATCHERS["optimal"].options())
    plus = DISPATCHERS["olisipo-plus"].options()
    assert plus["rollouts"] == DispatcherOption("rollouts", int, 512, False)
    assert plus["budget"] == DispatcherOption("budget", float, None, True)
    assert plus["max_nodes"] == DispatcherOption("max_nodes", int, DEFAULT_PGEN_NODES, True)
    assert DISPATCHERS["olisipo"].options()["warm_start"] == DispatcherOption("warm_start", bool, True, False)


def test_a_plug_in_s_options_come_from_its_signature_too(plugin, tmp_path):
    (sent,) = DISPATCHERS.plugins(["patient", "esterel"])
    assert sent.root == str(tmp_path.resolve())      # where a reused worker finds the module
    spec = DISPATCHERS["patient"]
    assert spec.plugin and spec.role == "baseline" and spec.colour == "#e7298a"
    assert dict(spec.options()) == {"patience": DispatcherOption("patience", int, 3, False)}


@pytest.mark.parametrize("text, key, value", [
    ("olisipo-plus.rollouts=64", "olisipo-plus.rollouts", 64),
    ("olisipo-plus.budget=none", "olisipo-plus.budget", None),
    ("olisipo.budget=0.25", "olisipo.budget", 0.25),
    ("olisipo.warm_start=false", "olisipo.warm_start", False),
    ("leave_states = 8", "leave_states", 8),
])
def test_parse_a_dispatcher_option(text, key, value):
    assert parse_dispatcher_option(text) == (key, value)


@pytest.mark.parametrize("text, message", [
    ("olisipo-plus.rollouts", r"expected \[DISPATCHER.\]OPTION=VALUE, found 'olisipo-plus.rollouts'"),
    ("olisipo-plus.rollouts=1.5", r"rollouts=1.5: expected an integer, found '1.5'"),
    ("olisipo.budget=nan", r"budget=nan: expected a finite number or none, found 'nan'"),
    ("olisipo-plus.leave_states=none", r"expected an integer, found 'none'"),
    ("olisipo.warm_start=maybe", r"expected true or false, found 'maybe'"),
    ("rosplan.budget=1", r"unknown dispatcher 'rosplan'"),
    ("esterel.budget=1", r"esterel takes no option 'budget': expected one of none"),
    ("olisipo.rollouts=64", r"olisipo takes no option 'rollouts': expected one of budget, max_nodes, warm_start"),
    ("speed=2", r"no dispatcher takes an option 'speed'"),
])
def test_a_bad_dispatcher_option_is_one_line(text, message):
    with pytest.raises(InputError, match=message) as e:
        parse_dispatcher_option(text)
    assert "\n" not in str(e.value)


def test_options_for_each_dispatcher_and_the_checks_of_a_run():
    opts = {"budget": 1.0, "olisipo-plus.rollouts": 64, "olisipo-plus.budget": 2.0}
    assert options_for("olisipo", opts) == {"budget": 1.0}
    assert options_for("olisipo-plus", opts) == {"budget": 2.0, "rollouts": 64}   # its own key wins
    assert options_for("esterel", opts) == {}
    check_options(["olisipo", "olisipo-plus", "esterel"], opts)
    check_options(["esterel"], {"budget": 1.0})        # taken by some dispatcher: dropped for Esterel
    with pytest.raises(InputError, match="olisipo-plus is not among the run's dispatchers"):
        check_options(["olisipo", "esterel"], opts)
    with pytest.raises(InputError, match="unknown dispatcher option speed"):
        check_options(["olisipo"], {"speed": 2})


def test_make_dispatcher_passes_the_options_a_factory_takes(af3):
    planner = CachedPlanner(make_planner("tamer"))
    model = ProbabilityModel.default(af3)
    d = make_dispatcher("olisipo-plus", af3, model, planner, rollouts=64, leave_states=4, budget=0.5)
    assert (d.rollouts, d.leave_states) == (64, 4)
    assert make_dispatcher("esterel", af3, model, planner, rollouts=64).name == "esterel"   # dropped
    with pytest.raises(InputError, match="unknown dispatcher option pgen_budget"):
        make_dispatcher("olisipo", af3, model, planner, pgen_budget=1.0)


# -- the command line ---------------------------------------------------------------------------------


def test_experiment_takes_dispatcher_options_and_records_them(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["experiment", "sf3/p1", "--dispatchers", "olisipo-plus,esterel", "--trials", "2",
                 "--workers", "1", "--no-plots", "--out", str(out), "--dispatcher-option",
                 "olisipo-plus.rollouts=32", "--dispatcher-option", "olisipo-plus.leave_states=2",
                 "--json"]) == 0
    capsys.readouterr()
    settings = json.loads((out / "settings.json").read_text())
    assert settings["dispatcher_options"] == {"olisipo-plus.leave_states": 2, "olisipo-plus.rollouts": 32}
    summary = json.loads((out / "summary.json").read_text())
    assert summary["settings"]["dispatcher_options"] == settings["dispatcher_options"]


@pytest.mark.parametrize("command", ["experiment", "simulate"])
def test_a_bad_dispatcher_option_on_the_command_line_is_one_line(command, tmp_path, capsys):
    args = {"experiment": ["experiment", "sf3/p1", "--dispatchers", "olisipo,esterel", "--out", str(tmp_path)],
            "simulate": ["simulate", "sf3/p1", "--dispatcher", "olisipo"]}[command]
    assert main([*args, "--trials", "1", "--dispatcher-option", "olisipo.rollouts=8"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["--dispatcher-option olisipo.rollouts=8: olisipo takes no option 'rollouts':"
                   " expected one of budget, max_nodes, warm_start"]


def test_simulate_runs_a_plug_in_with_its_option(plugin, capsys):
    assert main(["simulate", "sf3/p1", "--plugin", plugin, "--dispatcher", "patient", "--trials", "3",
                 "--dispatcher-option", "patient.patience=0", "--json"]) in (0, 1)
    out = json.loads(capsys.readouterr().out)
    assert out["dispatcher"] == "patient" and out["dispatcher_options"] == {"patient.patience": 0}
    assert all(o["replans"] == 0 for o in out["outcomes"])    # patience 0: no replan at all


def test_an_unknown_plug_in_module_is_one_line(capsys):
    assert main(["simulate", "sf3/p1", "--plugin", "no_such_module_here", "--dispatcher", "esterel"]) == 2
    assert capsys.readouterr().err.strip() == ("--plugin no_such_module_here: cannot import it"
                                               " (No module named 'no_such_module_here')")


# -- plug-ins reach the workers ------------------------------------------------------------------------


def test_a_plug_in_runs_in_two_workers_as_in_one(plugin, tmp_path):
    configs = [bundled_config("sf3/p1")]
    opts = {"patient.patience": 1}
    one = run_experiment(configs, ["patient", "esterel"], trials=6, seed=3, workers=1, out=tmp_path / "one",
                         dispatcher_options=opts)
    two = run_experiment(configs, ["patient", "esterel"], trials=6, seed=3, workers=2, out=tmp_path / "two",
                         dispatcher_options=opts, chunk_size=2)
    assert one.outcomes == two.outcomes
    assert {o.dispatcher for o in two.outcomes} == {"patient", "esterel"}
    assert all(o.replans <= 1 for o in two.outcomes if o.dispatcher == "patient")


@pytest.mark.slow
def test_a_plug_in_runs_on_a_dask_cluster_of_worker_processes(plugin, tmp_path):
    distributed = pytest.importorskip("distributed")
    configs = [bundled_config("sf3/p1")]
    local = run_experiment(configs, ["patient"], trials=4, seed=2, out=tmp_path / "local")
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster:
        r = run_experiment(configs, ["patient"], trials=4, seed=2, backend="dask",
                           scheduler=cluster.scheduler_address, out=tmp_path / "dask", chunk_size=2)
    assert r.outcomes == local.outcomes
