"""Write a plan DBN in the formats pgmpy writes (BIF, XMLBIF, UAI, NET), with its evidence beside it.

Another tool reproduces ``P(A)`` and ``P(A ∩ G)`` from the files alone:

``FILE`` (``.bif``, ``.xml`` / ``.xmlbif``, ``.uai`` or ``.net``)
    The network, written by :mod:`pgmpy.readwrite`.  Every node is binary
    with the states ``F`` (index 0) and ``T`` (index 1); UAI has no names or
    states, only indices.  Node names are sanitised to identifiers
    (``(machine_is_working m1)@1`` becomes ``machine_is_working_m1_at1``),
    because BIF and NET do not accept parentheses, spaces or ``@``.
``FILE.evidence.json``
    ``names``: our node name → the name in the file; ``evidence``:
    ``{"A": {name: "T", ...}, "A_and_G": {...}}`` (states by label, in the
    file's names); ``expected``: ``P(A)`` and ``P(A ∩ G)`` as computed here;
    for UAI also ``uai_index`` (file name → variable index) and ``evid``.
``FILE.evid`` (UAI only)
    The UAI evidence format with two samples: the first is ``A``, the second
    ``A ∩ G`` (``2`` then, per sample, ``n  i1 v1  i2 v2 …``).

Readers differ in what they keep: pgmpy's readers give back every digit in
every format.  pyAgrum's BIF, NET and UAI parsers read numbers as single
precision floats (about 1e-8 off); its XMLBIF reader keeps doubles.

UAI tables: the UAI format lists each function's entries with the *last*
variable of its scope (the child) varying fastest, as pyAgrum and the UAI
solvers read them.  pgmpy 1.x's UAIWriter and UAIReader both use the
transposed layout (the child varies slowest), so a file of either one is
misread by the other side.  UAI files are written here in the standard
layout, by this module (``uai_layout="standard"``, the default), so that any
UAI tool reads the network we computed with; ``uai_layout="pgmpy"`` writes
pgmpy's own file instead.  :func:`evaluate_files` reads a standard file with
pgmpy's UAIReader and transposes its tables back, which the sidecar's
``uai_layout`` tells it to do.

``P(A)`` is the joint probability of the ``A`` evidence (not a conditional):
in pyAgrum ``LazyPropagation`` with the evidence set, ``evidenceProbability()``;
in pgmpy, the sum of the unnormalised variable elimination of the network's
Markov form (:func:`evaluate_files` does both).

Examples
--------
>>> import tempfile, pathlib
>>> from olisipo_pgm.data import bundled
>>> from olisipo_pgm.pddl import load_problem, Happening
>>> from olisipo_pgm.model import load_model
>>> from olisipo_pgm.dbn import build_pruned_dbn
>>> b = bundled("sf3/p1")
>>> problem = load_problem(*b.pddl_paths())
>>> model = load_model(b.model, problem)
>>> order = [Happening.parse(t) for t in ("start (go_maintain_machine m1)", "end (go_maintain_machine m1)")]
>>> dbn = build_pruned_dbn(problem, model, order)
>>> path = pathlib.Path(tempfile.mkdtemp()) / "sf3p1.bif"
>>> written = write_dbn(dbn, path)
>>> sorted(p.name for p in written.paths)
['sf3p1.bif', 'sf3p1.bif.evidence.json']
>>> got = evaluate_files(path, engine="pgmpy")
>>> round(got[0], 12), round(got[1], 12)
(0.735, 0.00142532964)
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .dbn import import_pgmpy, to_pgmpy
from .errors import InputError
from .exact import evaluate_dbn, exact_method, import_pyagrum
from .files import atomic_path, check_regular, write_atomic

__all__ = ["FORMATS", "STATES", "UAI_LAYOUTS", "ExportedDBN", "export_format", "sanitise_names", "write_dbn",
           "read_evidence", "read_network", "evaluate_files", "import_pyagrum"]

#: File extension → format name.
FORMATS = {".bif": "bif", ".xml": "xmlbif", ".xmlbif": "xmlbif", ".bifxml": "xmlbif", ".uai": "uai",
           ".net": "net"}
#: State labels of every node, index 0 and 1.
STATES = ("F", "T")


@dataclass(frozen=True, slots=True)
class ExportedDBN:
    """What :func:`write_dbn` wrote."""

    path: Path
    format: str
    paths: tuple[Path, ...]
    names: Mapping[str, str]
    p_actions: float
    p_success: float


def export_format(path: str | Path) -> str:
    """Return the format of ``path`` from its extension.

    >>> export_format("plan.xmlbif"), export_format("PLAN.NET")
    ('xmlbif', 'net')

    Raises
    ------
    InputError
        If the extension is not one of :data:`FORMATS`.
    """
    suffix = Path(path).suffix.lower()
    if suffix not in FORMATS:
        raise InputError(f"cannot export to {suffix or 'a file without extension'!r}: expected one of"
                         f" {', '.join(sorted(FORMATS))}", str(path))
    return FORMATS[suffix]


def sanitise_names(nodes) -> dict[str, str]:
    """Map each node name to a distinct identifier (letters, digits, ``_``; a letter first).

    >>> sanitise_names(["(at r1 w-2)@3", "start (go r1)@1", "goal@4", "overall (go r1)@2"])
    {'(at r1 w-2)@3': 'at_r1_w_2_at3', 'start (go r1)@1': 'start_go_r1_at1', 'goal@4': 'goal_at4', \
'overall (go r1)@2': 'overall_go_r1_at2'}
    """
    out: dict[str, str] = {}
    used: set[str] = set()
    for n in nodes:
        s = n.replace("@", " at")
        s = re.sub(r"[^A-Za-z0-9_]+", "_", s).strip("_") or "node"
        if not s[0].isalpha():
            s = "n_" + s
        base, k = s, 2
        while s in used:
            s = f"{base}_{k}"
            k += 1
        used.add(s)
        out[n] = s
    return out


def _named_network(dbn, names: Mapping[str, str]):
    """A pgmpy network of ``dbn`` under ``names``, states ``F``/``T``."""
    import_pgmpy()
    from pgmpy.factors.discrete import TabularCPD
    from pgmpy.models import DiscreteBayesianNetwork

    net = DiscreteBayesianNetwork()
    net.add_nodes_from(names[n] for n in dbn.nodes)
    net.add_edges_from((names[p], names[c]) for p, c in dbn.edges)
    cpds = []
    for n in dbn.nodes:
        ps = [names[p] for p in dbn.parents[n]]
        states = {v: list(STATES) for v in (names[n], *ps)}
        cpds.append(TabularCPD(names[n], 2, np.asarray(dbn.tables[n], dtype=float).reshape(2, -1),
                               evidence=ps or None, evidence_card=[2] * len(ps) or None,
                               state_names=states))
    net.add_cpds(*cpds)
    return net


def _write_network(net, path: Path, fmt: str) -> None:
    from pgmpy.readwrite import BIFWriter, NETWriter, UAIWriter, XMLBIFWriter

    if fmt == "bif":
        # round_values=None: values are written with repr(), every digit of the double.
        BIFWriter(net).write(str(path))
    elif fmt == "xmlbif":
        XMLBIFWriter(net).write(str(path))
    elif fmt == "uai":
        UAIWriter(net).write(str(path))
    else:
        NETWriter(net).write(str(path))


def _uai_index(names: Mapping[str, str]) -> dict[str, int]:
    # pgmpy's UAIWriter numbers the variables sorted by (cardinality, name); all are binary here.  The
    # standard writer below numbers them the same way, so the evidence file is the same for both.
    return {s: i for i, s in enumerate(sorted(names.values()))}


#: The UAI table layouts :func:`write_dbn` can write.
UAI_LAYOUTS = ("standard", "pgmpy")


def _write_uai_standard(dbn, names: Mapping[str, str], index: Mapping[str, int], path: Path) -> None:
    """Write ``dbn`` as a UAI ``BAYES`` file in the format's own layout.

    Function ``i`` is the table of variable ``i``; its scope lists the parents
    (in the DBN's order) then the child, and its entries run over the parents'
    values, the first parent slowest, with the child fastest.  Values are
    written with ``repr`` (every digit of the double).
    """
    by_index = sorted(dbn.nodes, key=lambda n: index[names[n]])
    lines = ["BAYES", str(len(by_index)), " ".join("2" for _ in by_index), str(len(by_index))]
    for n in by_index:
        scope = [index[names[p]] for p in dbn.parents[n]] + [index[names[n]]]
        lines.append(" ".join(map(str, [len(scope), *scope])))
    lines.append("")
    for n in by_index:
        table = np.asarray(dbn.tables[n], dtype=float).reshape(2, -1)   # rows: the child; columns: parents
        lines.append(str(table.size))
        lines.extend(" " + " ".join(repr(float(v)) for v in row) for row in table.T)
        lines.append("")
    path.write_text("\n".join(lines))


def _transposed_uai_tables(model):
    """pgmpy's reading of a standard UAI file, with every table put back the standard way round.

    pgmpy's UAIReader reshapes a function's entries to (child states, parent
    combinations), as if the child varied slowest; in a standard file it varies
    fastest, so the entries are reshaped (parent combinations, child states) and
    transposed.
    """
    from pgmpy.factors.discrete import TabularCPD

    cpds = []
    for cpd in model.get_cpds():
        flat = np.asarray(cpd.get_values(), dtype=float).ravel()
        evidence = list(cpd.variables[1:])
        cards = [int(c) for c in cpd.cardinality[1:]]
        cpds.append(TabularCPD(cpd.variable, int(cpd.variable_card), flat.reshape(-1, cpd.variable_card).T,
                               evidence=evidence or None, evidence_card=cards or None,
                               state_names=cpd.state_names))
    model.remove_cpds(*model.get_cpds())
    model.add_cpds(*cpds)
    return model


def write_dbn(dbn, path: str | Path, p_actions: float | None = None,
              p_success: float | None = None, uai_layout: str = "standard") -> ExportedDBN:
    """Write ``dbn`` to ``path`` in the format its extension names, and its evidence beside it.

    Parameters
    ----------
    dbn : PlanDBN
    path : str or Path
        ``.bif``, ``.xml``/``.xmlbif``/``.bifxml``, ``.uai`` or ``.net``.
    p_actions, p_success : float, optional
        The expected ``P(A)``, ``P(A ∩ G)`` written to the JSON; by default
        computed here by an einsum contraction of ``dbn``
        (:func:`olisipo_pgm.exact.evaluate_dbn`).
    uai_layout : {"standard", "pgmpy"}
        For UAI only: the format's own table layout (the child varies fastest;
        what pyAgrum and UAI solvers read), or pgmpy's writer and its
        transposed layout (see the module's docstring).

    Returns
    -------
    ExportedDBN

    Raises
    ------
    InputError
        On an unknown extension or a file that cannot be written.
    """
    path = Path(path)
    fmt = export_format(path)
    if uai_layout not in UAI_LAYOUTS:
        raise InputError(f"unknown UAI layout {uai_layout!r}: expected one of {', '.join(UAI_LAYOUTS)}")
    if p_actions is None or p_success is None:
        r = evaluate_dbn(dbn, "einsum")
        p_actions, p_success = r.p_actions, r.p_success
    names = sanitise_names(dbn.nodes)
    ev_a = {names[n]: STATES[v] for n, v in dbn.evidence.items()}
    ev_g = {names[n]: STATES[v] for n, v in dbn.evidence_success().items()}
    meta: dict = {
        "format": fmt, "network": path.name, "states": list(STATES),
        "order": [str(h) for h in dbn.order], "goal": names[dbn.goal],
        "evidence": {"A": ev_a, "A_and_G": ev_g},
        "expected": {"p_actions": p_actions, "p_success": p_success},
        "names": names,
        "note": "P(A) and P(A and G) are joint probabilities of the evidence, not conditionals",
    }
    paths = [path, path.with_name(path.name + ".evidence.json")]
    evid_text = None
    if fmt == "uai":
        index = _uai_index(names)
        meta["uai_index"] = index
        meta["evid"] = path.name + ".evid"
        # pgmpy 1.1's UAIWriter lists each table child-slowest (for the scope "x y" of P(y | x) it writes
        # P(y=0|x=0) P(y=0|x=1) P(y=1|x=0) P(y=1|x=1)); the UAI format varies the last variable fastest.
        meta["uai_layout"] = uai_layout
        meta["uai_layout_note"] = (
            "standard: in each table the child (the last variable of its scope) varies fastest, as the UAI"
            " format says and pyAgrum and UAI solvers read it; pgmpy 1.x's UAIReader reads tables transposed"
            " (olisipo_pgm.export.evaluate_files transposes them back)" if uai_layout == "standard" else
            "pgmpy: in each table the child varies slowest, pgmpy 1.x's own layout; pgmpy's UAIReader reads it"
            " back, standard UAI readers (pyAgrum) read a different network")
        rows = []
        for ev in (ev_a, ev_g):
            pairs = sorted((index[s], STATES.index(v)) for s, v in ev.items())
            rows.append(" ".join([str(len(pairs))] + [f"{i} {v}" for i, v in pairs]))
        evid_text = "2\n" + "\n".join(rows) + "\n"
        paths.append(path.with_name(path.name + ".evid"))
    try:   # each file written whole or not at all (a full disk leaves the previous one)
        with atomic_path(path, "the exported network") as tmp:
            if fmt == "uai" and uai_layout == "standard":
                _write_uai_standard(dbn, names, _uai_index(names), tmp)
            else:
                _write_network(_named_network(dbn, names), tmp, fmt)
        write_atomic(paths[1], json.dumps(meta, indent=1) + "\n", "the exported network's metadata")
        if evid_text is not None:
            write_atomic(paths[2], evid_text, "the exported network's evidence")
    except OSError as exc:
        raise InputError(f"cannot write the exported network: {exc.strerror}", str(exc.filename or path)) from None
    return ExportedDBN(path, fmt, tuple(paths), names, p_actions, p_success)


# ------------------------------------------------------------------------------------------------
# Reading back: what another tool does with the files alone
# ------------------------------------------------------------------------------------------------


def read_evidence(path: str | Path) -> tuple[dict[str, str], dict[str, str]]:
    """Return the evidence of ``A`` and of ``A ∩ G`` written beside ``path`` (names as in the file).

    For UAI the evidence is read from ``FILE.evid`` and named ``var_<index>``
    as pgmpy's and pyAgrum's UAI readers name the variables; for the other
    formats from ``FILE.evidence.json``.
    """
    path = Path(path)
    if export_format(path) == "uai":
        evid = path.with_name(path.name + ".evid")
        check_regular(evid, "the UAI evidence")
        try:
            tokens = evid.read_text().split()
        except OSError as exc:
            raise InputError(f"cannot read the UAI evidence: {exc.strerror}", str(evid)) from None
        n, pos, out = int(tokens[0]), 1, []
        for _ in range(n):
            k = int(tokens[pos])
            pairs = tokens[pos + 1: pos + 1 + 2 * k]
            pos += 1 + 2 * k
            out.append({f"var_{pairs[2 * j]}": STATES[int(pairs[2 * j + 1])] for j in range(k)})
        if n != 2:
            raise InputError(f"expected 2 evidence samples (A, then A ∩ G), found {n}", str(evid), 1)
        return out[0], out[1]
    meta_path = path.with_name(path.name + ".evidence.json")
    check_regular(meta_path, "the evidence (JSON)")
    try:
        meta = json.loads(meta_path.read_text())
    except OSError as exc:
        raise InputError(f"cannot read the evidence: {exc.strerror}", str(meta_path)) from None
    return dict(meta["evidence"]["A"]), dict(meta["evidence"]["A_and_G"])


def _uai_layout(path: Path) -> str:
    """The table layout the sidecar records for a UAI export (``standard`` when there is none)."""
    meta_path = path.with_name(path.name + ".evidence.json")
    try:
        layout = json.loads(meta_path.read_text()).get("uai_layout", "standard")
    except (OSError, ValueError):
        return "standard"
    return layout if layout in UAI_LAYOUTS else "pgmpy"   # the first exports said so in a sentence


def read_network(path: str | Path, engine: str = "pgmpy"):
    """Read an exported network with pgmpy's reader (``engine="pgmpy"``) or ``pyagrum.loadBN``.

    A UAI file in the standard layout read by pgmpy has its tables transposed
    back (see the module's docstring); pyAgrum reads the standard layout as it is.
    """
    path = Path(path)
    fmt = export_format(path)
    if not path.is_file():
        raise InputError("no such file: expected an exported network", str(path))
    if engine == "agrum":
        pyagrum = import_pyagrum()
        if fmt == "xmlbif":   # loadBN knows only the .bifxml extension for this format
            bn = pyagrum.BayesNet()
            bn.loadBIFXML(str(path))
            return bn
        return pyagrum.loadBN(str(path))
    import_pgmpy()
    from pgmpy.readwrite import BIFReader, NETReader, UAIReader, XMLBIFReader

    reader = {"bif": BIFReader, "xmlbif": XMLBIFReader, "uai": UAIReader, "net": NETReader}[fmt]
    model = reader(str(path)).get_model()
    if fmt == "uai" and _uai_layout(path) == "standard":
        model = _transposed_uai_tables(model)
    return model


@dataclass(frozen=True, slots=True)
class _ReadNetwork:
    """A network read back from a file, in the form the methods of :data:`olisipo_pgm.exact.METHODS` evaluate.

    ``tables[n][v, p1, p2, …]`` as in :class:`~olisipo_pgm.dbn.PlanDBN`; states are indices 0 and 1.
    """

    nodes: tuple[str, ...]
    parents: Mapping[str, tuple[str, ...]]
    tables: Mapping[str, np.ndarray]

    @property
    def edges(self) -> tuple[tuple[str, str], ...]:
        return tuple((p, n) for n in self.nodes for p in self.parents[n])

    @property
    def network(self):
        return to_pgmpy(self)


def _from_pgmpy(model) -> tuple[_ReadNetwork, dict[str, tuple]]:
    """The tables of a pgmpy model (topological order), and each node's state names."""
    import networkx as nx

    nodes = tuple(nx.topological_sort(model))
    parents, tables, states = {}, {}, {}
    for n in nodes:
        cpd = model.get_cpds(n)
        parents[n] = tuple(cpd.variables[1:])
        tables[n] = np.asarray(cpd.values, dtype=float)
        states[n] = tuple(cpd.state_names[n])
    return _ReadNetwork(nodes, parents, tables), states


def _from_agrum(bn) -> tuple[_ReadNetwork, dict[str, tuple]]:
    """The tables of a pyAgrum ``BayesNet`` (topological order), and each node's state labels."""
    nodes = tuple(bn.variable(i).name() for i in bn.topologicalOrder())
    parents, tables, states = {}, {}, {}
    for n in nodes:
        pot = bn.cpt(n)
        axes = list(reversed(pot.names))   # toarray's axes: the last of pot.names first
        ps = tuple(v for v in pot.names if v != n)
        tables[n] = np.transpose(np.asarray(pot.toarray(), dtype=float), [axes.index(v) for v in (n, *ps)])
        parents[n] = ps
        var = bn.variable(n)
        states[n] = tuple(var.label(k) for k in range(var.domainSize()))
    return _ReadNetwork(nodes, parents, tables), states


def evaluate_files(path: str | Path, engine: str = "pgmpy") -> tuple[float, float]:
    """Return ``P(A)`` and ``P(A ∩ G)`` computed from the exported files alone.

    Parameters
    ----------
    path : str or Path
        The network file; the evidence is read from beside it (:func:`read_evidence`).
    engine : {"pgmpy", "agrum"}
        pgmpy's reader and variable elimination, or ``pyagrum.loadBN`` and
        pyAgrum's LazyPropagation.
    """
    if engine not in ("pgmpy", "agrum"):
        raise InputError(f"unknown engine {engine!r}; expected pgmpy or agrum")
    path = Path(path)
    fmt = export_format(path)
    net, states = (_from_agrum if engine == "agrum" else _from_pgmpy)(read_network(path, engine))
    method = exact_method("agrum" if engine == "agrum" else "ve")   # the one table of exact methods
    out = []
    for ev in read_evidence(path):
        if fmt == "uai":   # pgmpy names UAI variables var_<i> with states 0, 1; pyAgrum "<i>" and "0", "1"
            if engine == "agrum":
                ev = {v.removeprefix("var_"): s for v, s in ev.items()}
            index = {v: STATES.index(s) for v, s in ev.items()}
        else:
            index = {v: [str(x) for x in states[v]].index(s) for v, s in ev.items()}
        out.append(method.joint(net, index))
    return out[0], out[1]
