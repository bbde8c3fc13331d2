"""``olisipo graph``: print the partially-ordered plan Π (or Π^f with ``--relaxed``)."""

from __future__ import annotations

import argparse
import sys

from .common import (add_json_arg, add_plan_args, add_problem_args, emit_json, load_problem_from_args,
                     no_plan_message, plan_from_args)

ORDER = 20


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "graph", help="print the partially-ordered plan (causal, interference, duration edges)",
        description="Plan the problem (as 'olisipo plan' does) and print the plan graph Π of the"
                    " offline phase, or Π^f (no causal edges) with --relaxed.  Edge bounds mean"
                    " lower <= t(target) - t(source) <= upper; '(0' is the strict bound epsilon.")
    add_problem_args(p)
    add_plan_args(p)
    p.add_argument("--relaxed", action="store_true", help="print Π^f, Π without its causal edges")
    p.add_argument("--dot", metavar="FILE", help="also write the graph as Graphviz DOT to FILE ('-': stdout)")
    add_json_arg(p)
    p.set_defaults(func=run)


def _bound(x: float) -> str:
    return "inf" if x == float("inf") else f"{x:g}"


def format_graph(graph) -> str:
    """Return the nodes and edges as readable tables."""
    from ..partial_order import EDGE_KINDS

    g = graph.graph
    lines = []
    counts = ", ".join(f"{graph.count(k)} {k}" for k in EDGE_KINDS)
    title = "relaxed plan graph (Π^f)" if graph.relaxed else "plan graph (Π)"
    lines.append(f"{title}: {g.number_of_nodes()} nodes, {g.number_of_edges()} edges ({counts})")
    lines.append("")
    wid = max(len(str(n)) for n in g.nodes)
    lines.append(f"{'node':>{max(wid, 4)}}  {'time':>8}  happening")
    for n in sorted(g.nodes):
        h = g.nodes[n]["happening"]
        lines.append(f"{n:>{max(wid, 4)}}  {g.nodes[n]['time']:>8g}  {'(plan start)' if h is None else h}")
    lines.append("")
    lines.append(f"{'source':>6}  {'target':>6}  {'kind':<12}  {'bounds':<12}  facts")
    for u, v, d in graph.edges():
        lo = ("(" if d["strict"] else "[") + _bound(d["lower"])
        hi = _bound(d["upper"]) + (")" if d["upper"] == float("inf") else "]")
        facts = " ".join(d["facts"])
        lines.append(f"{u:>6}  {v:>6}  {d['kind']:<12}  {lo + ', ' + hi:<12}  {facts}".rstrip())
    return "\n".join(lines)


def run(args: argparse.Namespace) -> int:
    from ..partial_order import build_plan_graph, graph_to_json, relax, to_dot

    spec, problem = load_problem_from_args(args)
    plan, planner = plan_from_args(args, spec, problem)
    if plan is None:
        print(no_plan_message(spec, planner), file=sys.stderr)
        return 1
    graph = build_plan_graph(problem, plan)
    if args.relaxed:
        graph = relax(graph)
    if args.dot:
        text = to_dot(graph)
        if args.dot == "-":
            print(text, end="")
            return 0
        from ..files import write_atomic

        write_atomic(args.dot, text, "the DOT file")
    if args.json:
        js = graph_to_json(graph)
        emit_json({"nodes": js["nodes"], "edges": js["edges"], "relaxed": js["relaxed"]})
        return 0
    print(f"{spec.name}, plan from {plan.source}")
    print(format_graph(graph))
    if args.dot:
        print(f"\nDOT written to {args.dot}")
    return 0
