"""The package's imports: no cycle (function-local imports counted), and every one goes up the module list."""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path

import olisipo_pgm

ROOT = Path(__file__).resolve().parents[1]


def _script():
    spec = importlib.util.spec_from_file_location("import_graph", ROOT / "verification" / "import_graph.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _layout(text: str) -> list[str]:
    """The module list's block (the lines from ``olisipo_pgm/`` on, indented, in order)."""
    lines = text.splitlines()
    start = next(i for i, ln in enumerate(lines) if ln.strip() == "olisipo_pgm/")
    indent = len(lines[start]) - len(lines[start].lstrip())
    out = []
    for ln in lines[start:]:
        if not ln.strip() or ln.startswith("```") or (out and len(ln) - len(ln.lstrip()) <= indent):
            break
        out.append(ln[indent:].rstrip())
    return out


def test_the_import_graph_has_no_cycle(capsys):
    assert _script().main([]) == 0, capsys.readouterr().out
    assert "no cycle" in capsys.readouterr().out


def test_the_script_finds_a_cycle_through_a_function_local_import(tmp_path):
    pkg = tmp_path / "olisipo_pgm"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "a.py").write_text("from . import b\n")
    (pkg / "b.py").write_text("def f():\n    from .sub import c\n")
    (pkg / "sub" / "__init__.py").write_text("")
    (pkg / "sub" / "c.py").write_text("import olisipo_pgm.a\n")
    script = _script()
    found = script.cycles(script.import_graph(tmp_path))
    assert found and sorted(found[0]) == ["olisipo_pgm.a", "olisipo_pgm.b", "olisipo_pgm.sub.c"]


def test_one_module_list_in_the_readme_interfaces_and_the_package_docstring():
    readme = _layout((ROOT / "README.md").read_text().split("## Layout", 1)[1])
    interfaces = _layout((ROOT / "docs" / "INTERFACES.md").read_text())
    package = _layout(olisipo_pgm.__doc__)
    assert readme == interfaces == package
    assert "[DONE]" not in (ROOT / "docs" / "INTERFACES.md").read_text()


def test_every_module_is_listed_and_imports_only_modules_above_it():
    script = _script()
    listed, parent = [], None
    for ln in _layout(olisipo_pgm.__doc__)[1:]:
        name = re.match(r"\s*(\w+)(\.py|/)", ln)
        assert name, ln
        if ln.startswith("    "):
            listed.append(f"olisipo_pgm.{parent}.{name.group(1)}")
        else:
            parent = name.group(1)
            listed.append(f"olisipo_pgm.{parent}")
    modules = set(script.module_names())
    top = {m for m in modules if m.count(".") == 1 or m.startswith("olisipo_pgm.pddl.")
           or m.startswith("olisipo_pgm.planning.")}
    assert top - {"olisipo_pgm.__main__"} == set(listed)
    rank = {m: i for i, m in enumerate(listed)}

    def place(m: str) -> int:   # every cli module stands at cli/
        return rank["olisipo_pgm.cli"] if m.startswith("olisipo_pgm.cli") else rank[m]

    for a, b, line in script.import_edges():
        if "olisipo_pgm" in (a, b) or a == "olisipo_pgm.__main__":
            continue   # the package's root holds only __version__; __main__ runs the CLI
        own_module = b.startswith(a + ".")          # a package's __init__ re-exporting its modules
        within_cli = a.startswith("olisipo_pgm.cli") and b.startswith("olisipo_pgm.cli")
        assert place(b) < place(a) or own_module or within_cli, \
            f"{a} (line {line}) imports {b}, which is not above it in the module list"
