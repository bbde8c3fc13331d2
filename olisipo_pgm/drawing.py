"""Drawing a plan DBN in the paper's style: boxes for facts, ellipses for happenings.

:func:`to_dot` (Graphviz text), :func:`draw_matplotlib` (a layered drawing on
matplotlib axes) and :func:`draw_dbn` (a file: ``.dot``, or an image through
graphviz where it is installed, else matplotlib), with the legends of node
kinds and of what the pruning rules removed (:func:`pruning_colours`).
Moved out of :mod:`olisipo_pgm.dbn`, which builds and prunes the networks.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path

from .dbn import FACT, GOAL, HAPPENING, OVERALL, PlanDBN

__all__ = ["NODE_KIND_LEGEND", "to_dot", "pruning_colours", "layered_positions", "draw_matplotlib", "draw_dbn"]


def _quote(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


#: What each kind of node looks like, for the legends of both drawings.
NODE_KIND_LEGEND = ((FACT, "fact (one per layer)"), (HAPPENING, "happening (success of its attempt)"),
                    (OVERALL, "over-all requirement of an executing action"), (GOAL, "goal G"))


def to_dot(dbn: PlanDBN, colours: Mapping[str, str] | None = None,
           edge_colours: Mapping[tuple[str, str], str] | None = None,
           extra_edges: Iterable[tuple[str, str]] = (), legend: bool = False,
           colour_meanings: Mapping[str, str] | None = None) -> str:
    """Return DOT text for the network, one column per layer.

    Facts are boxes, happenings ellipses, over-all nodes dashed ellipses and
    the goal a double octagon; evidence nodes are drawn bold.  ``colours`` and
    ``edge_colours`` colour nodes and edges (e.g. what a pruning rule
    removed); ``extra_edges`` are drawn dashed (removed edges, for instance).

    Parameters
    ----------
    legend : bool
        Add a ``legend`` cluster (node kinds, evidence, and ``colour_meanings``);
        off by default so that the DOT text holds the network's nodes only.
    colour_meanings : mapping, optional
        ``{colour: meaning}`` for the legend, e.g. ``{"lightgrey": "removed by rule 1"}``
        (see :func:`pruning_colours`).
    """
    colours = colours or {}
    edge_colours = edge_colours or {}
    lines = ["digraph plan_dbn {", "  rankdir=LR;", "  node [fontname=Helvetica, fontsize=10];"]
    if legend:
        lines += _dot_legend(colour_meanings or {})
    by_layer: dict[int, list[str]] = {}
    for n in dbn.nodes:
        by_layer.setdefault(dbn.layers[n], []).append(n)
    for layer in sorted(by_layer):
        lines.append(f"  subgraph cluster_{layer} {{ label={_quote(f'S{layer}')}; color=lightgrey;")
        for n in by_layer[layer]:
            kind = dbn.kinds[n]
            shape = _DOT_SHAPES[kind]
            attrs = [f"shape={shape}", f"label={_quote(dbn.labels[n] if kind != GOAL else 'G')}"]
            style = []
            if kind == OVERALL:
                style.append("dashed")
            if n in dbn.evidence:
                style.append("bold")
                attrs.append(f"xlabel={_quote('=' + ('T' if dbn.evidence[n] else 'F'))}")
            if n in colours:
                style.append("filled")
                attrs.append(f"fillcolor={_quote(colours[n])}")
            if style:
                attrs.append(f"style={_quote(','.join(style))}")
            lines.append(f"    {_quote(n)} [{', '.join(attrs)}];")
        lines.append("  }")
    for p, c in dbn.edges:
        col = edge_colours.get((p, c))
        lines.append(f"  {_quote(p)} -> {_quote(c)}" + (f" [color={_quote(col)}]" if col else "") + ";")
    for p, c in extra_edges:
        col = edge_colours.get((p, c), "grey")
        lines.append(f"  {_quote(p)} -> {_quote(c)} [style=dashed, color={_quote(col)}];")
    lines.append("}")
    return "\n".join(lines) + "\n"


_DOT_SHAPES = {FACT: "box", HAPPENING: "ellipse", OVERALL: "ellipse", GOAL: "doubleoctagon"}


def _dot_legend(colour_meanings: Mapping[str, str]) -> list[str]:
    """The lines of a DOT cluster that explains shapes, evidence and colours (no edges)."""
    out = ['  subgraph cluster_legend { label="legend"; color=grey; fontsize=10;']
    for i, (kind, text) in enumerate(NODE_KIND_LEGEND):
        style = ', style="dashed"' if kind == OVERALL else ""
        out.append(f"    {_quote(f'legend {i}')} [shape={_DOT_SHAPES[kind]}, label={_quote(text)}{style}];")
    out.append(f"    {_quote('legend evidence')} [shape=box, style=\"bold\","
               f" label={_quote('observed (evidence, =T / =F)')}];")
    for i, (colour, text) in enumerate(colour_meanings.items()):
        out.append(f"    {_quote(f'legend colour {i}')} [shape=box, style=\"filled\","
                   f" fillcolor={_quote(colour)}, label={_quote(text)}];")
    out.append("  }")
    return out


def pruning_colours(records) -> tuple[dict[str, str], dict[tuple[str, str], str], dict[str, str]]:
    """Colours that show what the pruning rules removed, with their meanings for a legend.

    Parameters
    ----------
    records : iterable of Pruning
        As returned by :func:`prune`.

    Returns
    -------
    colours, edge_colours, colour_meanings : dict
        For :func:`draw_matplotlib`, :func:`to_dot` and :func:`draw_dbn`:
        removed nodes light grey, facts fixed by evidence pale green, each
        rule's removed edges in its own colour.
    """
    rule_colours = ("tab:blue", "tab:orange", "tab:purple", "tab:brown")
    colours: dict[str, str] = {}
    edge_colours: dict[tuple[str, str], str] = {}
    meanings: dict[str, str] = {}
    for r in records:
        if r.removed_nodes:
            meanings["lightgrey"] = "node removed by a pruning rule"
        for n in r.removed_nodes:
            colours[n] = "lightgrey"
        if r.fixed:
            meanings["palegreen"] = "fact fixed by evidence"
        for n in r.fixed:
            colours[n] = "palegreen"
        if r.removed_edges:
            col = rule_colours[(r.rule - 1) % len(rule_colours)]
            meanings[col] = f"edge cut by rule {r.rule} ({r.name})"
            for e in r.removed_edges:
                edge_colours[e] = col
    return colours, edge_colours, meanings


def layered_positions(dbn: PlanDBN) -> tuple[dict[str, tuple[float, float]], dict[str, float]]:
    """Positions for a drawing: x by layer, one row per fact and per over-all chain, happenings on top.

    Returns the node positions and the y of each row label (fact or ``overall (a)``).
    """
    facts = sorted({dbn.labels[n] for n in dbn.nodes if dbn.kinds[n] == FACT})
    chains = sorted({dbn.labels[n] for n in dbn.nodes if dbn.kinds[n] == OVERALL})
    rows = {f: -float(i) for i, f in enumerate(facts)}
    rows.update({f"overall {a}": -float(len(facts) + i) for i, a in enumerate(chains)})
    pos = {}
    for n in dbn.nodes:
        layer = dbn.layers[n]
        kind = dbn.kinds[n]
        if kind == FACT:
            pos[n] = (2.0 * layer, rows[dbn.labels[n]])
        elif kind == HAPPENING:
            pos[n] = (2.0 * layer - 1.0, 1.2)
        elif kind == OVERALL:
            pos[n] = (2.0 * layer, rows[f"overall {dbn.labels[n]}"])
        else:
            pos[n] = (2.0 * layer + 1.2, -(len(facts) - 1) / 2.0)
    return pos, rows


def draw_matplotlib(dbn: PlanDBN, ax=None, colours: Mapping[str, str] | None = None,
                    edge_colours: Mapping[tuple[str, str], str] | None = None,
                    extra_edges: Iterable[tuple[str, str]] = (), font_size: int = 7,
                    title: str | None = None, legend: bool = True,
                    colour_meanings: Mapping[str, str] | None = None):
    """Draw the network on a matplotlib axis with networkx, in the paper's layout.

    Squares are facts (one row each), circles happenings (top row, labelled)
    and over-all nodes (a row per action), the octagon the goal; evidence
    nodes have a thick black border.  ``extra_edges`` are drawn dashed.

    Parameters
    ----------
    legend : bool
        Draw a legend of the node kinds, evidence and ``colour_meanings`` to the right.
    colour_meanings : mapping, optional
        ``{colour: meaning}`` of the node and edge colours (see :func:`pruning_colours`).

    Returns
    -------
    matplotlib.axes.Axes
    """
    import matplotlib.pyplot as plt
    import networkx as nx

    pos, rows = layered_positions(dbn)
    n_layers = len(dbn.order) + 1
    if ax is None:
        _, ax = plt.subplots(figsize=(2.5 + 1.1 * n_layers, 1.5 + 0.45 * (len(rows) + 3)))
    colours = colours or {}
    edge_colours = edge_colours or {}
    g = nx.DiGraph()
    g.add_nodes_from(dbn.nodes)
    g.add_edges_from(dbn.edges)
    extra = [e for e in extra_edges if e[0] in pos and e[1] in pos]
    g.add_edges_from(extra)
    for kind, shape in ((FACT, "s"), (HAPPENING, "o"), (OVERALL, "o"), (GOAL, "8")):
        ns = [n for n in dbn.nodes if dbn.kinds[n] == kind]
        if not ns:
            continue
        nx.draw_networkx_nodes(g, pos, nodelist=ns, node_shape=shape, ax=ax,
                               node_size=160 if kind == OVERALL else 220,
                               node_color=[colours.get(n, "white") for n in ns],
                               edgecolors=["black" if n in dbn.evidence else "grey" for n in ns],
                               linewidths=[2.0 if n in dbn.evidence else 0.8 for n in ns])
    # Happening-to-happening edges (a start to its end) arc over the happening row.
    hh = [e for e in dbn.edges if dbn.kinds[e[0]] == HAPPENING and dbn.kinds[e[1]] == HAPPENING]
    rest = [e for e in dbn.edges if e not in set(hh)]
    for edges, style in ((rest, "arc3"), (hh, "arc3,rad=-0.35")):
        if edges:
            nx.draw_networkx_edges(g, pos, edgelist=edges, ax=ax, arrowsize=7, node_size=220,
                                   connectionstyle=style, arrows=True,
                                   width=[1.5 if e in edge_colours else 0.8 for e in edges],
                                   edge_color=[edge_colours.get(e, "black") for e in edges])
    if extra:
        nx.draw_networkx_edges(g, pos, edgelist=extra, ax=ax, arrowsize=7, style="dashed", node_size=220,
                               width=0.8, edge_color=[edge_colours.get(e, "grey") for e in extra])
    for n in dbn.nodes:
        x, y = pos[n]
        if dbn.kinds[n] == HAPPENING:
            ax.text(x, y + 0.3, dbn.labels[n], rotation=35, fontsize=font_size, ha="left", va="bottom")
        elif dbn.kinds[n] == GOAL:
            ax.text(x + 0.3, y, "G", fontsize=font_size + 1, va="center")
        if n in dbn.evidence and dbn.kinds[n] == FACT:
            ax.text(x, y - 0.38, "T" if dbn.evidence[n] else "F", fontsize=font_size - 1, ha="center")
    for label, y in rows.items():
        ax.text(-0.6, y, label, fontsize=font_size, ha="right", va="center")
    bottom = min(rows.values(), default=0.0) - 1.0
    for layer in range(n_layers):
        ax.text(2.0 * layer, bottom, f"S{layer}", fontsize=font_size, ha="center")
    ax.set_xlim(-0.6 - 0.09 * max((len(r) for r in rows), default=0) * font_size / 7 * 2.2,
                2.0 * n_layers + 0.5)
    ax.set_ylim(bottom - 0.5, 4.5)
    if title:
        ax.set_title(title, fontsize=font_size + 3, y=1.02)
    ax.set_axis_off()
    if legend:
        _legend_matplotlib(ax, dbn, colour_meanings or {}, font_size)
    return ax


def _legend_matplotlib(ax, dbn: PlanDBN, colour_meanings: Mapping[str, str], font_size: int) -> None:
    """A legend right of the drawing: the node kinds present, evidence, and the colours' meanings."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    markers = {FACT: ("s", 8), HAPPENING: ("o", 8), OVERALL: ("o", 6), GOAL: ("8", 8)}
    present = {dbn.kinds[n] for n in dbn.nodes}
    handles = [Line2D([], [], linestyle="none", marker=markers[k][0], markersize=markers[k][1],
                      markerfacecolor="white", markeredgecolor="grey", label=text)
               for k, text in NODE_KIND_LEGEND if k in present]
    if dbn.evidence:
        handles.append(Line2D([], [], linestyle="none", marker="s", markersize=8, markerfacecolor="white",
                              markeredgecolor="black", markeredgewidth=2.0,
                              label="observed (evidence; T / F below)"))
    handles += [Patch(facecolor=c, edgecolor="grey", label=text) for c, text in colour_meanings.items()]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=font_size + 1,
              frameon=False)


def draw_dbn(dbn: PlanDBN, path: str | Path, **kwargs) -> str:
    """Draw the network to ``path``: DOT text for ``.dot``; an image otherwise.

    Images use the graphviz Python package and its ``dot`` program when both
    are available, else matplotlib (networkx, layered layout); both carry a
    legend (node kinds, evidence, and ``colour_meanings`` if given).

    Parameters
    ----------
    dbn : PlanDBN
    path : str or Path
        ``.dot`` / ``.gv`` for DOT text; any other suffix is an image format
        (``.png``, ``.svg``, ``.pdf``).
    **kwargs
        Passed to :func:`to_dot` or :func:`draw_matplotlib` (``colours``,
        ``edge_colours``, ``extra_edges``, ``colour_meanings``, ``legend``).

    Returns
    -------
    str
        The method used: ``"dot"``, ``"graphviz"`` or ``"matplotlib"``.

    Raises
    ------
    InputError
        If the file cannot be written or its format is not one matplotlib writes.
    """
    from .errors import InputError

    path = Path(path)
    if path.suffix.lower() in (".dot", ".gv"):
        _write(path, to_dot(dbn, **kwargs))
        return "dot"
    fmt = path.suffix.lstrip(".").lower() or "png"
    try:
        import graphviz
    except ImportError:   # the graphviz package is optional: the matplotlib fallback below
        graphviz = None
    if graphviz is not None:
        try:
            data = graphviz.Source(to_dot(dbn, **{"legend": True, **kwargs})).pipe(format=fmt)
        except (graphviz.ExecutableNotFound, graphviz.CalledProcessError, ValueError):
            pass      # no dot program, or one that cannot write this format: matplotlib
        else:
            _write(path, data)
            return "graphviz"
    from matplotlib.figure import Figure

    # A Figure of its own (no pyplot): drawing to a file leaves the user's backend alone.
    fig = Figure()
    pos, rows = layered_positions(dbn)
    n_layers = len(dbn.order) + 1
    fig.set_size_inches(2.5 + 1.1 * n_layers, 1.5 + 0.45 * (len(rows) + 3))
    draw_matplotlib(dbn, ax=fig.add_subplot(), **kwargs)
    from .files import atomic_path

    try:
        with atomic_path(path, "the drawing") as tmp:
            fig.savefig(tmp, dpi=120, bbox_inches="tight", format=fmt)
    except ValueError as exc:   # matplotlib: "Format 'xyz' is not supported"
        raise InputError(f"cannot draw to {fmt!r}: {exc}; expected .dot, .png, .svg or .pdf", str(path)) from None
    except OSError as exc:
        raise InputError(f"cannot write the drawing: {exc.strerror}", str(path)) from None
    return "matplotlib"


def _write(path: Path, data: str | bytes) -> None:
    from .files import write_atomic

    write_atomic(path, data, "the drawing")
