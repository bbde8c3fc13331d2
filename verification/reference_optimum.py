"""Optima of generated factory problems computed without PGen: the benchmark's independent references.

PGen's proofs are checked here against methods that share none of its code
(no bit masks, no evaluator, no bound, no STN class): the model's numbers are
read from the :class:`~olisipo_pgm.model.ProbabilityModel` and the chain
arithmetic of docs/MODEL.md section 3 is written out again in a few lines.

Simple Factory (SF-n: ``go_maintain_machine m`` reads ``machine_is_working m``
at its start and end and over all, and makes ``machine_is_maintained m`` at
its end; every order uses every node, so its last layer is ``N = 2 n``).  The
value of an order is a product over machines::

    success_m · P(working_m at layer s_m - 1) · stay_m^(e_m - s_m) · P(maintained_m at N | effect at e_m)

with ``s_m`` and ``e_m`` the layers of the start and the end, ``stay_m = 1 -
disappear(working_m)``.  Two references:

- :func:`sf_relaxed_optimum`: dynamic programming over which machines are done
  and which are open (``3^n`` states), *without* Π^f's temporal constraints:
  an upper bound on the optimum, and the optimum whenever an order attaining
  it is temporally consistent;
- :func:`sf_milp_optimum`: the exact optimum *with* Π^f's temporal
  constraints (the duration bounds of each machine's start-to-end edge; every
  happening at or after the one before), as a mixed-integer program solved by
  HiGHS (:func:`scipy.optimize.milp`): positions by an assignment, times per
  position, the durations by big-M constraints over pairs of positions.
  Minutes from SF7 on.

Advanced Factory (AF-n) plans are checked with
:func:`olisipo_pgm.search.exhaustive_search`, which enumerates every valid
order with plain sets and evaluates each from scratch.

Usage (also imported by ``benchmark_search.py``)::

    python verification/reference_optimum.py sf 6 --seed 1
"""

from __future__ import annotations

import argparse
import math
import sys
import time


def _machines(problem) -> list[str]:
    return sorted(a[len("(go_maintain_machine "):-1] for a in problem.actions if a.startswith("(go_maintain_machine "))


def _chain(q: float, k: int, appear: float, disappear: float) -> float:
    """``P(f = T)`` after ``k`` layers of spontaneous change from ``P(f = T) = q`` (step by step)."""
    for _ in range(k):
        q = q * (1.0 - disappear) + (1.0 - q) * appear
    return q


def _sf_terms(problem, model):
    """Per machine: success, P(working) at each layer, stay, P(maintained at N) by the end's layer."""
    ms = _machines(problem)
    n = len(ms)
    last = 2 * n
    belief = model.initial_belief(problem.facts)
    terms = []
    for m in ms:
        act, work, done = f"(go_maintain_machine {m})", f"(machine_is_working {m})", f"(machine_is_maintained {m})"
        a, d = model.appear(work), model.disappear(work)
        working = [_chain(belief[work], t, a, d) for t in range(last + 1)]
        maintained = [_chain(model.effect(act, done), last - e, model.appear(done), model.disappear(done))
                      for e in range(last + 1)]
        terms.append((act, model.success(act), working, 1.0 - d, maintained))
    return terms, last


def sf_relaxed_optimum(problem, model) -> tuple[float, list[str]]:
    """The best SF order without temporal constraints: ``(P(A ∩ G), happenings)`` (an upper bound)."""
    terms, last = _sf_terms(problem, model)
    n = len(terms)
    best = {(0, 0): (1.0, ())}
    frontier = [(0, 0)]
    for t in range(last):
        nxt: dict[tuple[int, int], bool] = {}
        for done, open_ in frontier:
            value, path = best[(done, open_)]
            for i in range(n):
                bit = 1 << i
                if done & bit:
                    continue
                act, success, working, stay, maintained = terms[i]
                if open_ & bit:   # its end, at layer t + 1
                    key, factor, step = (done | bit, open_ & ~bit), maintained[t + 1], f"end {act}"
                else:             # its start reads working at layer t, holds it from t + 1
                    key, factor, step = (done, open_ | bit), success * working[t], f"start {act}"
                for k in range(n):
                    if key[1] >> k & 1:
                        factor *= terms[k][3]   # every open machine holds working through layer t + 1
                v = value * factor
                if key not in best or v > best[key][0]:
                    best[key] = (v, path + (step,))
                    nxt[key] = True
        frontier = list(nxt)
    value, path = best[((1 << n) - 1, 0)]
    return value, list(path)


def sf_milp_optimum(problem, model, graph, time_limit: float = 3600.0) -> tuple[float | None, list[str], bool]:
    """The best SF order with Π^f's temporal constraints: ``(P(A ∩ G), happenings, proven)``.

    ``proven`` is false when HiGHS stopped at ``time_limit`` (the value is then
    the best it found, or None).
    """
    import numpy as np
    from scipy.optimize import Bounds, LinearConstraint, milp
    from scipy.sparse import lil_matrix

    terms, last = _sf_terms(problem, model)
    n = len(terms)
    durations = {}
    for a, b, data in graph.graph.edges(data=True):
        if data["kind"] == "duration":
            durations[graph.graph.nodes[a]["happening"].action] = (data["lower"], data["upper"])
    hap = [("start", i) for i in range(n)] + [("end", i) for i in range(n)]
    nx = len(hap) * last
    nv = nx + last

    def x(h: int, p: int) -> int:   # happening h at position p (layer p + 1)
        return h * last + p

    def tau(p: int) -> int:
        return nx + p

    c = np.zeros(nv)
    tiny = -1e6   # log of a zero factor: never chosen
    for h, (kind, i) in enumerate(hap):
        act, success, working, stay, maintained = terms[i]
        for p in range(last):
            layer = p + 1
            if kind == "start":
                v = (math.log(success) + (math.log(working[layer - 1]) if working[layer - 1] > 0 else tiny)
                     - layer * math.log(stay))
            else:
                v = layer * math.log(stay) + (math.log(maintained[layer]) if maintained[layer] > 0 else tiny)
            c[x(h, p)] = -v
    rows = 2 * len(hap) + (last - 1) + 2 * n * last * last
    a = lil_matrix((rows, nv))
    lo, hi = [], []
    r = 0
    for h in range(len(hap)):        # each happening at one position
        for p in range(last):
            a[r, x(h, p)] = 1
        lo.append(1), hi.append(1)
        r += 1
    for p in range(last):            # each position holds one happening
        for h in range(len(hap)):
            a[r, x(h, p)] = 1
        lo.append(1), hi.append(1)
        r += 1
    for p in range(last - 1):        # times never decrease along the order
        a[r, tau(p + 1)], a[r, tau(p)] = 1, -1
        lo.append(0), hi.append(np.inf)
        r += 1
    big = 4.0 * last
    for i in range(n):               # start at p and end at q: lower <= tau(q) - tau(p) <= upper
        lower, upper = durations[terms[i][0]]
        for p in range(last):
            for q in range(last):
                a[r, tau(q)] += 1
                a[r, tau(p)] -= 1
                a[r, x(i, p)] += big
                a[r, x(n + i, q)] += big
                lo.append(-np.inf), hi.append(upper + 2 * big)
                r += 1
                a[r, tau(q)] += 1
                a[r, tau(p)] -= 1
                a[r, x(i, p)] -= big
                a[r, x(n + i, q)] -= big
                lo.append(lower - 2 * big), hi.append(np.inf)
                r += 1
    integrality = np.zeros(nv)
    integrality[:nx] = 1
    res = milp(c, constraints=LinearConstraint(a[:r].tocsr(), lo, hi), integrality=integrality,
               bounds=Bounds(np.zeros(nv), np.concatenate([np.ones(nx), np.full(last, 10.0 * last)])),
               options={"time_limit": time_limit, "mip_rel_gap": 1e-9})
    if res.x is None:
        return None, [], False
    sol = res.x[:nx].reshape(len(hap), last)
    order = [""] * last
    for h, (kind, i) in enumerate(hap):
        order[int(np.argmax(sol[h]))] = f"{kind} {terms[i][0]}"
    return math.exp(-res.fun), order, res.status == 0


def main(argv: list[str] | None = None) -> int:
    import tempfile
    from pathlib import Path

    import numpy as np

    from olisipo_pgm.generator import factory_domain, factory_problem, random_model
    from olisipo_pgm.partial_order import build_plan_graph, relax
    from olisipo_pgm.pddl import load_problem
    from olisipo_pgm.planning import make_planner

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("kind", choices=["sf"])
    ap.add_argument("machines", type=int)
    ap.add_argument("--seed", type=int, default=1, help="model seed: random_model(rng([seed, 1]))")
    ap.add_argument("--time-limit", type=float, default=3600.0)
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        (d / "domain.pddl").write_text(factory_domain(args.kind))
        (d / "problem.pddl").write_text(factory_problem(args.kind, args.machines))
        problem = load_problem(d / "domain.pddl", d / "problem.pddl")
        model = random_model(problem, np.random.default_rng([args.seed, 1]))
        graph = relax(build_plan_graph(problem, make_planner("tamer").plan(problem)))
        t0 = time.perf_counter()
        relaxed, _ = sf_relaxed_optimum(problem, model)
        print(f"without time: {relaxed:.12g} ({time.perf_counter() - t0:.2f} s)")
        t0 = time.perf_counter()
        value, order, proven = sf_milp_optimum(problem, model, graph, args.time_limit)
        print(f"with time (MILP): {value} proven {proven} ({time.perf_counter() - t0:.1f} s)")
        print("  " + " | ".join(order))
    return 0


if __name__ == "__main__":
    sys.exit(main())
