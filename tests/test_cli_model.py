"""``olisipo model``: random probability files for a problem, as the bundled IPC ones were drawn."""

from __future__ import annotations

import json

from olisipo_pgm.cli import main
from olisipo_pgm.data import bundled
from olisipo_pgm.generator import write_models
from olisipo_pgm.model import load_model
from olisipo_pgm.pddl import load_problem


def test_model_writes_files_that_fit_the_problem_and_depend_only_on_the_seed(tmp_path, capsys):
    b = bundled("af3/p1")
    problem = load_problem(b.domain, b.problem)
    assert main(["model", str(b.domain), str(b.problem), "--out", str(tmp_path / "a"), "--configs", "2",
                 "--seed", "4", "--json"]) == 0
    files = json.loads(capsys.readouterr().out)["files"]
    assert [p.rsplit("/", 1)[1] for p in files] == ["p1.yaml", "p2.yaml"]
    m = load_model(files[1], problem)   # fits the problem (load_model refuses what it lacks)
    assert m.successes and all(0.6 <= p <= 0.9 for p in m.successes.values())
    # the same draws as the library's, file by file; another seed, other draws
    same = write_models(tmp_path / "b", problem, configs=2, seed=4, change_static=False)
    assert [open(f).read() for f in files] == [p.read_text() for p in same]
    assert main(["model", str(b.domain), str(b.problem), "--out", str(tmp_path / "c"), "--seed", "5"]) == 0
    assert (tmp_path / "c" / "p1.yaml").read_text() != same[0].read_text()


def test_static_facts_drift_only_when_asked(tmp_path):
    b = bundled("ipc/driverlog/p01")
    problem = load_problem(b.domain, b.problem)
    static = {"link", "path"}   # driverlog's road map: no action changes it

    def drifting(folder, *extra):
        assert main(["model", str(b.domain), str(b.problem), "--out", str(folder), *extra]) == 0
        m = load_model(folder / "p1.yaml", problem)
        return {f[1:-1].split(" ", 1)[0] for f in (*m.appears, *m.disappears)}

    assert not drifting(tmp_path / "a") & static
    assert drifting(tmp_path / "b", "--perturb-static") & static


def test_an_output_folder_that_cannot_be_made_is_one_line_and_status_2(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("")
    assert main(["model", "sf3", "--out", str(blocker / "x")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and err.startswith(str(blocker / "x")) and "nothing was written" in err
