"""Build the package's import graph, function-local imports included, and fail on any cycle.

Every ``import`` and ``from ... import`` of a module of ``olisipo_pgm`` is an
edge, wherever it stands: at the top of a module, inside a function (a lazy
import), under ``if TYPE_CHECKING``.  ``from PACKAGE import NAME`` is an edge
to the submodule ``PACKAGE.NAME`` when there is one, else to the package.
Registry targets (``"module:attribute"`` strings) are data, not imports, and
are not edges: a registry names what it imports lazily, below or above it.

Usage::

    python verification/import_graph.py            # the modules in import order, or the cycles
    python verification/import_graph.py --edges    # every edge, with its line

The exit status is 1 if the graph has a cycle.
"""

from __future__ import annotations

import argparse
import ast
import sys
from pathlib import Path

import networkx as nx

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = "olisipo_pgm"


def module_names(root: Path = ROOT) -> dict[str, Path]:
    """Every module of the package by dotted name (``olisipo_pgm.pddl`` for ``pddl/__init__.py``)."""
    out = {}
    for path in sorted((root / PACKAGE).rglob("*.py")):
        parts = list(path.relative_to(root).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def _resolve(module: str, is_package: bool, level: int, target: str | None) -> str:
    """The absolute name of a relative import ``from {'.' * level}{target} import ...`` in ``module``."""
    if level == 0:
        return target or ""
    base = module.split(".")
    if not is_package:
        base = base[:-1]
    base = base[:len(base) - (level - 1)]
    return ".".join(base + ([target] if target else []))


def import_edges(root: Path = ROOT) -> list[tuple[str, str, int]]:
    """``(importer, imported, line)`` for every import of a package module by a package module."""
    modules = module_names(root)
    edges = []
    for name, path in modules.items():
        is_package = path.name == "__init__.py"
        tree = ast.parse(path.read_text(), str(path))
        for node in ast.walk(tree):
            targets: list[str] = []
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = _resolve(name, is_package, node.level, node.module)
                for a in node.names:
                    sub = f"{base}.{a.name}"
                    targets.append(sub if sub in modules else base)
            for t in targets:
                while t and t not in modules and "." in t:   # import a.b.c of a non-module: its module
                    t = t.rsplit(".", 1)[0]
                if t in modules and t != name:
                    edges.append((name, t, node.lineno))
    return edges


def import_graph(root: Path = ROOT) -> nx.DiGraph:
    """The import graph: an edge ``a -> b`` when ``a`` imports ``b`` (``lines``: where)."""
    g = nx.DiGraph()
    g.add_nodes_from(module_names(root))
    for a, b, line in import_edges(root):
        if g.has_edge(a, b):
            g[a][b]["lines"].append(line)
        else:
            g.add_edge(a, b, lines=[line])
    return g


def cycles(g: nx.DiGraph) -> list[list[str]]:
    """The import cycles, shortest first (at most one per strongly connected component, and a few more)."""
    out = []
    for comp in nx.strongly_connected_components(g):
        if len(comp) > 1:
            sub = g.subgraph(comp)
            out.extend(c for c, _ in zip(nx.simple_cycles(sub), range(5)))
    return sorted(out, key=len)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--edges", action="store_true", help="print every edge with its lines")
    args = ap.parse_args(argv)
    g = import_graph()
    found = cycles(g)
    if args.edges:
        for a, b, d in sorted(g.edges(data=True)):
            print(f"{a} -> {b} (line {', '.join(map(str, d['lines']))})")
    if found:
        print(f"{len(found)} import cycle(s), function-local imports counted:")
        for c in found:
            print("  " + " -> ".join(c + c[:1]) + "  [" + "; ".join(
                f"{a}:{g[a][b]['lines'][0]}" for a, b in zip(c, c[1:] + c[:1])) + "]")
        return 1
    order = list(reversed(list(nx.lexicographical_topological_sort(g))))
    print(f"{g.number_of_nodes()} modules, {g.number_of_edges()} import edges, no cycle; in import order"
          " (each imports only modules before it):")
    print("  " + " ".join(order))
    return 0


if __name__ == "__main__":
    sys.exit(main())
