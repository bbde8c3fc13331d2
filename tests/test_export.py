"""Export: every bundled configuration's plan order, in every format, read back gives the same P(A), P(A ∩ G)."""

from __future__ import annotations

import json

import pytest

from olisipo_pgm.data import bundled, expand_names
from olisipo_pgm.dbn import build_pruned_dbn, release_open_actions
from olisipo_pgm.errors import InputError
from olisipo_pgm.evaluator import evaluate_order
from olisipo_pgm.exact import evaluate_dbn
from olisipo_pgm.export import evaluate_files, export_format, read_evidence, sanitise_names, write_dbn
from olisipo_pgm.model import load_model
from olisipo_pgm.planning import parse_plan_text

CONFIGS = expand_names(["sf3/p*", "af3/p*"], with_model=True)
EXTENSIONS = (".bif", ".xmlbif", ".uai", ".net")
PLANS = {
    "sf3": "0.0: (go_maintain_machine m1) [1.0]\n0.0: (go_maintain_machine m2) [1.0]\n"
           "0.0: (go_maintain_machine m3) [1.0]\n",
    "af3": "0.0: (maintain_machine m1) [1.0]\n1.01: (go_to_machine m1 m2) [1.0]\n"
           "2.02: (maintain_machine m2) [1.0]\n3.03: (go_to_machine m2 m3) [1.0]\n"
           "4.04: (maintain_machine m3) [1.0]\n",
}
TOL = 1e-12
# pyAgrum's BIF, NET and UAI parsers read numbers as single-precision floats (~6e-8 relative).
AGRUM_FLOAT32_TOL = 1e-6


def _case(name, load_bundled):
    problem = load_bundled(name)
    model = load_model(bundled(name).model, problem)
    order = parse_plan_text(PLANS[name.split("/")[0]], problem).order(problem)
    fast = evaluate_order(problem, model, order)
    rp, rm, ro, rx = release_open_actions(problem, model, order)
    return build_pruned_dbn(rp, rm, ro, executing=rx), fast


def _round_trip(name, load_bundled, tmp_path, engines=("pgmpy", "agrum"), extensions=EXTENSIONS):
    dbn, fast = _case(name, load_bundled)
    ve = evaluate_dbn(dbn, "ve")
    assert abs(ve.p_actions - fast.p_actions) <= TOL and abs(ve.p_success - fast.p_success) <= TOL
    worst = {}
    for ext in extensions:
        path = tmp_path / (name.replace("/", "_") + ext)
        written = write_dbn(dbn, path, p_actions=fast.p_actions, p_success=fast.p_success)
        assert all(p.is_file() for p in written.paths)
        meta = json.loads(path.with_name(path.name + ".evidence.json").read_text())
        assert meta["expected"] == {"p_actions": fast.p_actions, "p_success": fast.p_success}
        for engine in engines:
            p_a, p_g = evaluate_files(path, engine)
            err = max(abs(p_a - fast.p_actions), abs(p_g - fast.p_success))
            tol = AGRUM_FLOAT32_TOL if engine == "agrum" and ext != ".xmlbif" else TOL
            assert err <= tol, f"{name} {ext} {engine}: error {err:.3g}"
            worst[(ext, engine)] = err
    return worst


# sf3/p1 in the fast tier; af3/p1 (a network three times larger: pgmpy's readers take 10 s) in the slow one.
@pytest.mark.parametrize("name", ["sf3/p1", pytest.param("af3/p1", marks=pytest.mark.slow)])
def test_round_trip_every_format(name, load_bundled, tmp_path):
    pytest.importorskip("pyagrum")
    worst = _round_trip(name, load_bundled, tmp_path)
    print(name, {f"{e}/{g}": f"{v:.1e}" for (e, g), v in worst.items()})


@pytest.mark.slow
@pytest.mark.parametrize("i, name", list(enumerate(CONFIGS)))
def test_round_trip_every_configuration(i, name, load_bundled, tmp_path):
    # every configuration in one of the four formats, in turn, so that each format meets four or
    # five configurations (sf3/p1 and af3/p1 in every format above): pgmpy's readers parse slowly,
    # and the whole product (18 x 4 x 2 engines, ~4 minutes) is what the figure measured
    engines = ("pgmpy", "agrum")
    try:
        import pyagrum  # noqa: F401
    except ImportError:
        engines = ("pgmpy",)
    _round_trip(name, load_bundled, tmp_path, engines, (EXTENSIONS[i % 4],))


def test_uai_evidence_file_names_the_written_indices(load_bundled, tmp_path):
    dbn, _ = _case("sf3/p1", load_bundled)
    written = write_dbn(dbn, tmp_path / "n.uai")
    meta = json.loads((tmp_path / "n.uai.evidence.json").read_text())
    ev_a, ev_g = read_evidence(tmp_path / "n.uai")
    index = meta["uai_index"]
    assert ev_a == {f"var_{index[written.names[n]]}": "FT"[v] for n, v in dbn.evidence.items()}
    assert len(ev_g) == len(ev_a) + 1 and ev_g[f"var_{index[written.names[dbn.goal]]}"] == "T"


def test_names_are_identifiers_and_distinct():
    names = sanitise_names(["(a b)@1", "(a_b)@1", "a b@1", "1x@0"])
    assert len(set(names.values())) == 4
    assert all(v.isidentifier() for v in names.values())


def test_bad_extension_and_path(load_bundled, tmp_path):
    dbn, _ = _case("sf3/p1", load_bundled)
    with pytest.raises(InputError, match=r"x\.png: cannot export to '\.png'"):
        write_dbn(dbn, tmp_path / "x.png")
    with pytest.raises(InputError, match="cannot write the exported network"):
        write_dbn(dbn, tmp_path / "missing" / "x.bif")
    assert export_format("A.BIF") == "bif"
    with pytest.raises(InputError, match="no such file"):
        evaluate_files(tmp_path / "absent.bif")


def test_cli_export_reproduces_the_printed_values(tmp_path, capsys):
    from olisipo_pgm.cli import main

    path = tmp_path / "m1.net"
    order = ["start (go_maintain_machine m1)", "end (go_maintain_machine m1)"]
    assert main(["evaluate", "sf3/p1", "--order", *order, "--export", str(path), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["export"]["format"] == "net" and path.is_file()
    p_a, p_g = evaluate_files(path, "pgmpy")
    assert abs(p_a - out["fast"]["p_actions"]) <= TOL and abs(p_g - out["fast"]["p_success"]) <= TOL


def test_cli_export_bad_extension_is_one_line(tmp_path, capsys):
    from olisipo_pgm.cli import main

    order = ["start (go_maintain_machine m1)", "end (go_maintain_machine m1)"]
    assert main(["evaluate", "sf3/p1", "--order", *order, "--export", str(tmp_path / "x.txt")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "cannot export to '.txt'" in err


def _uai_function_tables(path):
    """The function tables of a UAI file, as lists of floats, in the file's order."""
    tokens = path.read_text().split()
    n = int(tokens[1])
    pos = 2 + n
    n_fun = int(tokens[pos])
    pos += 1
    for _ in range(n_fun):
        pos += 1 + int(tokens[pos])
    tables = []
    for _ in range(n_fun):
        k = int(tokens[pos])
        tables.append([float(x) for x in tokens[pos + 1: pos + 1 + k]])
        pos += 1 + k
    return tables


@pytest.mark.parametrize("layout", ["standard", "pgmpy"])
def test_uai_layouts_write_the_tables_their_way_and_say_so(layout, load_bundled, tmp_path):
    """Standard: the child varies fastest (the UAI format); pgmpy: slowest (pgmpy 1.x's writer)."""
    dbn, fast = _case("sf3/p1", load_bundled)
    path = tmp_path / "n.uai"
    write_dbn(dbn, path, uai_layout=layout)
    meta = json.loads((tmp_path / "n.uai.evidence.json").read_text())
    assert meta["uai_layout"] == layout
    index = meta["uai_index"]
    tables = _uai_function_tables(path)
    n = next(n for n in dbn.nodes if len(dbn.parents[n]) == 1 and dbn.tables[n][1, 0] != dbn.tables[n][0, 1])
    table = dbn.tables[n].reshape(2, -1)   # rows: the child's F, T; columns: the parent's F, T
    written = tables[index[meta["names"][n]]]
    # P(child | parent=F) first in the standard layout; P(child=F | parent) first in pgmpy's
    assert written == (table.T.ravel().tolist() if layout == "standard" else table.ravel().tolist())
    # pgmpy reads both back (the standard one transposed back from the sidecar's word)
    p_a, p_g = evaluate_files(path, "pgmpy")
    assert abs(p_a - fast.p_actions) <= TOL and abs(p_g - fast.p_success) <= TOL


def test_uai_standard_layout_is_what_pyagrum_reads(load_bundled, tmp_path):
    """pyAgrum's UAI reader follows the format: it gets the numbers from our file, not from pgmpy's."""
    pytest.importorskip("pyagrum")
    dbn, fast = _case("af3/p1", load_bundled)
    errs = {}
    for layout in ("standard", "pgmpy"):
        path = tmp_path / f"{layout}.uai"
        write_dbn(dbn, path, uai_layout=layout)
        p_a, p_g = evaluate_files(path, "agrum")
        errs[layout] = max(abs(p_a - fast.p_actions), abs(p_g - fast.p_success))
    assert errs["standard"] <= AGRUM_FLOAT32_TOL
    assert errs["pgmpy"] > 1e-3, errs   # pgmpy's own layout is a different network to a standard reader


def test_unknown_uai_layout_is_refused(load_bundled, tmp_path):
    dbn, _ = _case("sf3/p1", load_bundled)
    with pytest.raises(InputError, match="unknown UAI layout"):
        write_dbn(dbn, tmp_path / "n.uai", uai_layout="columns")
