"""Tables and figures of an experiment, and the side-by-side with the paper's own trials.

* :func:`table_markdown` / :func:`write_table_csv`: Table 1 of the paper (the
  observed success rate ``k/n`` with its Wilson interval ``[lo, hi]`` per
  dispatcher, the improvement interval, the mean number of replans over the
  successful trials, and the mean number of happenings over the successful and
  over the failed trials).
* :func:`plot_distributions`: Figures 4-6 (distributions of replans on successes,
  of happenings on successes and of happenings on failures, per problem and
  dispatcher), drawn as discrete violins: the metrics are small integers, so
  each value gets a bar whose width is its frequency (a kernel density would
  invent values in between and breaks on constant data).
* :func:`paper_summaries`: the same summaries computed from the paper's raw
  trials bundled in ``olisipo_pgm/data/results/`` (``exp_adaptable`` = Olisipo,
  ``exp_esterel`` = Esterel), and :func:`comparison_markdown`, ours next to theirs.
* :func:`write_report`: all of it into one directory.

matplotlib runs on its Agg backend; nothing is shown on screen.
"""

from __future__ import annotations

import csv
import io
import json
import math
import re
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from .data import DATA_DIR
from .dispatch import ROLES, dispatcher_colour, dispatcher_role, oracle_base, oracle_label
from .experiment import ExperimentResult, ProblemSummary
from .results import atomic_path, write_atomic
from .statistics import improvement_interval, summarise_outcomes

__all__ = ["DIFFERENCES", "TABLE_NOTE", "MEAN_COLUMNS", "table_rows", "table_markdown", "write_table_csv",
           "paper_summaries",
           "comparison_markdown", "comparison_rows", "plot_distributions", "write_report", "read_paper_trials"]

RESULTS_DIR = DATA_DIR / "results"

#: Why our numbers differ from the paper's (printed under every comparison).
DIFFERENCES = """\
Why the numbers differ from the paper's. The paper's trials ran in a ROS simulator that did
not implement its own probability configuration: the C++ processes that draw action and
effect outcomes called rand() without ever seeding it and every trial was a fresh roslaunch,
so every trial saw the same sequence of draws (with P(success) = 0.75 the first start attempt
always failed: all 202 zero-replan Esterel successes of SF3 p1 use exactly 10 actions); the
perturbation script applied at most one spontaneous change per step and left some facts
unperturbed. Our world (docs/MODEL.md section 4) draws every outcome and every fact's spontaneous
change independently at every happening, from one seeded stream per trial, exactly as the
plan DBN assumes. Success rates, replans and action counts therefore differ in level; what
carries over is the comparison between dispatchers under the same world. Also: the paper
counted ROSPlan "actions"; we count happenings dispatched (starts and ends, failed attempts
included, docs/MODEL.md section 5); and our planner (Tamer through unified-planning, plans cached per
observed state since it is deterministic) is not POPF."""


def _fmt(x: float | None, nd: int = 3) -> str:
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{nd}f}"


def _rate_cell(successes: int, trials: int, wilson: tuple[float, float]) -> str:
    """``k/n = rate [lo, hi]``: the observed rate, then its Wilson interval (not its centre).

    >>> _rate_cell(100, 100, (0.963, 1.0))
    '100/100 = 1.0000 [0.9630, 1.0000]'
    """
    lo, hi = wilson
    if not trials or math.isnan(lo):
        return "-"
    return f"{successes}/{trials} = {successes / trials:.4f} [{lo:.4f}, {hi:.4f}]"


def _summary_cell(x) -> str:
    return _rate_cell(x.successes, x.trials, x.wilson)


#: Column names of the means in the Markdown tables (what each is a mean over).
MEAN_COLUMNS = (("mean_replans_success", "mean replans over successes"),
                ("mean_happenings_success", "mean happenings over successes"),
                ("mean_happenings_failure", "mean happenings over failures"))

#: Added to :data:`TABLE_NOTE` when the table has oracle runs (a world that differs from the belief).
LOSS_NOTE = (" NAME@oracle: the dispatcher believing the world's own model, on the same trial streams. Loss:"
             " the oracle's rate minus the dispatcher's, with the interval [lo_oracle - hi_D, hi_oracle - lo_D].")


def table_note(improvement: bool = True, ceiling: bool = True) -> str:
    """The line under a table, explaining only the columns it has (:data:`TABLE_NOTE` has them all).

    >>> "Ceiling" in table_note(ceiling=False)
    False
    """
    parts = ["Success: k/n = observed rate [95% Wilson interval, z = 1.9599]."]
    if improvement:
        parts.append("Improvement: the paper's interval [lo_O - hi_E, hi_O - lo_E].")
    if ceiling:
        parts.append("Ceiling: the optimal policy's success probability when it gives up in dead ends"
                     " (docs/MODEL.md section 7), and each dispatcher's observed rate over it.")
    parts.append("Replans and happenings: means over the successful trials only, or over the failed trials"
                 " only, as the column says.")
    return " ".join(parts)


#: The line under every Markdown table that says how to read it (every column's sentence).
TABLE_NOTE = table_note()


def _improvement_cells(s: ProblemSummary, pairs: Sequence[tuple[str, str]]) -> list[str]:
    """The improvement interval of each pair ``(ours, baseline)`` on one problem, "-" where one is missing."""
    cells = []
    for o, b in pairs:
        if o in s.dispatchers and b in s.dispatchers:
            lo, hi = improvement_interval(s.dispatchers[o].wilson, s.dispatchers[b].wilson)
            cells.append(f"[{lo:.4f}, {hi:.4f}]")
        else:
            cells.append("-")
    return cells


def table_text(summaries: Sequence[ProblemSummary], width: int = 100) -> str:
    """Table 1 for a terminal of ``width`` columns: success rates and improvements only, plain text.

    The wide table (intervals, ceiling, means) is :func:`table_markdown`'s, in ``table.md``. Lines
    wider than ``width`` become one block per problem, a line per dispatcher.

    >>> from olisipo_pgm.experiment import summarise, TrialOutcome
    >>> outs = [TrialOutcome("p", d, k, k % 2 == 0, 0, 6) for d in ("esterel", "olisipo") for k in range(4)]
    >>> print(table_text(summarise(outs)))
    problem  esterel                    olisipo                    olisipo vs esterel
    p        2/4 = 0.5000 [0.15, 0.85]  2/4 = 0.5000 [0.15, 0.85]  [-0.6999, 0.6999]
    >>> print(table_text(summarise(outs), width=40))
    p
      esterel: 2/4 = 0.5000 [0.15, 0.85]
      olisipo: 2/4 = 0.5000 [0.15, 0.85]
      olisipo vs esterel: [-0.6999, 0.6999]
    """
    ds = _dispatchers(summaries)
    pairs = _pairs(ds)
    rows = []
    for s in summaries:
        cells = [s.name]
        for d in ds:
            x = s.dispatchers.get(d)
            cells.append("-" if x is None or not x.trials else f"{x.successes}/{x.trials} ="
                         f" {x.successes / x.trials:.4f} [{x.wilson[0]:.2f}, {x.wilson[1]:.2f}]")
        cells += _improvement_cells(s, pairs)
        rows.append(cells)
    head = ["problem", *ds, *(f"{o} vs {b}" for o, b in pairs)]
    widths = [max(len(r[i]) for r in [head, *rows]) for i in range(len(head))]
    lines = ["  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip() for r in [head, *rows]]
    if max(len(line) for line in lines) <= width:
        return "\n".join(lines)
    out = []
    for cells in rows:
        out.append(cells[0])
        out += [f"  {h}: {c}" for h, c in zip(head[1:], cells[1:])]
    return "\n".join(out)


#: The roles (:data:`olisipo_pgm.dispatch.ROLES`) compared against the baselines in the improvement
#: columns (Table 1's "ours"): the paper's Olisipo and its refinements.
OURS_ROLES = ("paper", "refined")


def _dispatchers(summaries: Sequence[ProblemSummary]) -> list[str]:
    """The dispatchers of the summaries in column order: by role (baselines first, the ceiling last)."""
    out: list[str] = []
    for s in summaries:
        out.extend(d for d in s.dispatchers if d not in out)
    return sorted(out, key=lambda d: (ROLES.index(dispatcher_role(d)), out.index(d)))


def _pairs(ds: Sequence[str]) -> list[tuple[str, str]]:
    """The (ours, baseline) pairs of the improvement columns (oracle runs are in none)."""
    base = [d for d in ds if dispatcher_role(d) == "baseline" and oracle_base(d) is None]
    return [(o, b) for o in ds if dispatcher_role(o) in OURS_ROLES and oracle_base(o) is None for b in base]


def _losses(ds: Sequence[str]) -> list[tuple[str, str]]:
    """The (oracle, dispatcher) pairs of the loss columns: what the wrong belief costs (docs/MODEL.md §10)."""
    return [(oracle_label(d), d) for d in ds if oracle_label(d) in ds]


def _improvement_prefix(d: str) -> str:
    """``improvement`` for the paper's Olisipo (Table 1's column), ``improvement_<name>`` for a refinement."""
    return "improvement" if dispatcher_role(d) == "paper" else f"improvement_{d}"


def _has_ceiling(summaries: Sequence[ProblemSummary]) -> bool:
    return any(getattr(s, "ceiling", None) is not None for s in summaries)


def table_rows(summaries: Sequence[ProblemSummary]) -> list[dict[str, Any]]:
    """Return Table 1 as a list of flat rows (one per problem), ready for CSV."""
    ds = _dispatchers(summaries)
    rows = []
    for s in summaries:
        row: dict[str, Any] = {"problem": s.name}
        for d in ds:
            x = s.dispatchers.get(d)
            if x is None:
                continue
            lo, hi = x.wilson
            row.update({f"{d}_trials": x.trials, f"{d}_successes": x.successes,
                        f"{d}_rate": x.rate, f"{d}_wilson_low": lo, f"{d}_wilson_high": hi})
        for o, b in _pairs(ds):
            if o in s.dispatchers and b in s.dispatchers:
                lo, hi = improvement_interval(s.dispatchers[o].wilson, s.dispatchers[b].wilson)
                prefix = _improvement_prefix(o)
                row[f"{prefix}_vs_{b}_low"], row[f"{prefix}_vs_{b}_high"] = lo, hi
        for o, d in _losses(ds):
            if o in s.dispatchers and d in s.dispatchers:
                row[f"{d}_loss"] = s.dispatchers[o].rate - s.dispatchers[d].rate
                row[f"{d}_loss_low"], row[f"{d}_loss_high"] = improvement_interval(s.dispatchers[o].wilson,
                                                                                   s.dispatchers[d].wilson)
        for metric in ("mean_replans_success", "mean_happenings_success", "mean_happenings_failure"):
            for d in ds:
                if d in s.dispatchers:
                    row[f"{d}_{metric}"] = getattr(s.dispatchers[d], metric)
        c = getattr(s, "ceiling", None)
        if c is not None:
            row["ceiling_p_optimal_give_up"] = c.p_optimal_give_up
            for d in ds:
                if d in s.dispatchers:
                    row[f"{d}_ratio_to_ceiling"] = s.ratio(d)
        rows.append(row)
    return rows


def write_table_csv(summaries: Sequence[ProblemSummary], path: str | Path) -> Path:
    """Write :func:`table_rows` as CSV."""
    rows = table_rows(summaries)
    cols: list[str] = []
    for r in rows:
        cols.extend(k for k in r if k not in cols)
    path = Path(path)
    buf = io.StringIO(newline="")
    w = csv.DictWriter(buf, fieldnames=cols)
    w.writeheader()
    for r in rows:
        w.writerow({k: ("" if v is None else (round(v, 6) if isinstance(v, float) else v))
                    for k, v in r.items()})
    # bytes: the csv module's \r\n line ends as written, whatever the platform
    write_atomic(path, buf.getvalue().encode())
    return path


def table_markdown(summaries: Sequence[ProblemSummary], title: str | None = None, note: bool = True) -> str:
    """Return Table 1 as Markdown: success ``k/n = rate [Wilson lo, hi]``, improvement, M2, M3.

    Parameters
    ----------
    summaries : sequence of ProblemSummary
    title : str, optional
        A bold line above the table.
    note : bool
        Add :data:`TABLE_NOTE` under the table.

    Examples
    --------
    >>> from olisipo_pgm.experiment import summarise, TrialOutcome
    >>> outs = [TrialOutcome("p", d, k, k % 2 == 0, 0, 6) for d in ("esterel", "olisipo") for k in range(4)]
    >>> print(table_markdown(summarise(outs)).splitlines()[2])   # doctest: +NORMALIZE_WHITESPACE
    | p | 2/4 = 0.5000 [0.1500, 0.8500] | 2/4 = 0.5000 [0.1500, 0.8500] | [-0.6999, 0.6999] | 0.000 | 0.000 |
      6.000 | 6.000 | 6.000 | 6.000 |
    """
    ds = _dispatchers(summaries)
    pairs = _pairs(ds)
    ceiling = _has_ceiling(summaries)
    head = ["problem"] + [f"{d} success k/n = rate [Wilson]" for d in ds]
    head += [f"improvement {o} vs {b}" for o, b in pairs]
    losses = _losses(ds)
    head += [f"loss of {d} (oracle − believed)" for _, d in losses]
    if ceiling:
        head += ["ceiling p_optimal_give_up"] + [f"{d} / ceiling" for d in ds]
    for _, label in MEAN_COLUMNS:
        head += [f"{label} {d}" for d in ds]
    lines = []
    if title:
        lines += [f"**{title}**", ""]
    lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for s in summaries:
        cells = [s.name] + [_summary_cell(s.dispatchers[d]) if d in s.dispatchers else "-" for d in ds]
        cells += _improvement_cells(s, pairs)
        for o, d in losses:
            if o in s.dispatchers and d in s.dispatchers:
                lo, hi = improvement_interval(s.dispatchers[o].wilson, s.dispatchers[d].wilson)
                cells.append(f"{s.dispatchers[o].rate - s.dispatchers[d].rate:+.4f} [{lo:.4f}, {hi:.4f}]")
            else:
                cells.append("-")
        if ceiling:
            c = getattr(s, "ceiling", None)
            if c is None or c.p_optimal_give_up is None:
                cells.append("-" if c is None else "- ({})".format(str(c.error).replace("|", "\\|")))
                cells += ["-"] * len(ds)
            else:
                cells.append(f"{c.p_optimal_give_up:.4f}")
                cells += [_fmt(s.ratio(d)) if d in s.dispatchers else "-" for d in ds]
        for metric, _ in MEAN_COLUMNS:
            cells += [_fmt(getattr(s.dispatchers[d], metric)) if d in s.dispatchers else "-" for d in ds]
        lines.append("| " + " | ".join(cells) + " |")
    if note:
        lines += ["", table_note(bool(pairs), ceiling) + (LOSS_NOTE if losses else "")]
    return "\n".join(lines) + "\n"


# ------------------------------------------------------------------------------------------------
# The paper's raw trials
# ------------------------------------------------------------------------------------------------


def read_paper_trials(domain: str, config: int, dispatcher: str,
                      results_dir: str | Path = RESULTS_DIR) -> list[tuple[bool, int, int]]:
    """Read one of the paper's raw trial files: ``success, replans, actions`` per line.

    ``dispatcher`` is ``olisipo`` (the paper's ``exp_adaptable``) or ``esterel``.

    >>> rows = read_paper_trials("sf3", 1, "esterel")
    >>> len(rows), sum(r[0] for r in rows)
    (2000, 250)
    """
    tag = {"olisipo": "adaptable", "esterel": "esterel"}[dispatcher]
    path = Path(results_dir) / domain.lower() / f"exp_{tag}-problem_m3-{config}.csv"
    rows = []
    for line in path.read_text().splitlines():
        if line.strip():
            s, r, a = (int(x) for x in line.split(","))
            rows.append((bool(s), r, a))
    return rows


def paper_summaries(names: Sequence[str] | None = None,
                    results_dir: str | Path = RESULTS_DIR) -> list[ProblemSummary]:
    """The paper's Table 1 computed from its bundled raw trials, named like ours (``sf3/p1``).

    ``names`` selects configurations (those without paper data are skipped);
    None gives all 18.
    """
    results_dir = Path(results_dir)
    avail = []
    for dom in ("sf3", "af3"):
        for p in sorted((results_dir / dom).glob("exp_esterel-problem_m3-*.csv"),
                        key=lambda p: int(re.findall(r"\d+", p.stem)[-1])):
            avail.append((f"{dom}/p{int(re.findall(r'[0-9]+', p.stem)[-1])}", dom,
                          int(re.findall(r"\d+", p.stem)[-1])))
    by_name = {n: (d, k) for n, d, k in avail}
    wanted = [n for n, _, _ in avail] if names is None else [n for n in names if n in by_name]
    out = []
    for n in wanted:
        d, k = by_name[n]
        out.append(ProblemSummary(n, {disp: summarise_outcomes(read_paper_trials(d, k, disp, results_dir))
                                      for disp in ("esterel", "olisipo")}))
    return out


def comparison_rows(ours: Sequence[ProblemSummary], paper: Sequence[ProblemSummary]) -> list[dict[str, Any]]:
    """One row per problem present in both: success rates, replans and happenings, ours and the paper's."""
    theirs = {s.name: s for s in paper}
    rows = []
    for s in ours:
        t = theirs.get(s.name)
        if t is None:
            continue
        row: dict[str, Any] = {"problem": s.name}
        for d in ("esterel", "olisipo"):
            if d not in s.dispatchers:
                continue
            o, p = s.dispatchers[d], t.dispatchers[d]
            row.update({f"{d}_rate_paper": p.rate, f"{d}_rate_ours": o.rate,
                        f"{d}_successes_paper": p.successes, f"{d}_successes_ours": o.successes,
                        f"{d}_trials_paper": p.trials, f"{d}_trials_ours": o.trials,
                        f"{d}_wilson_paper": p.wilson, f"{d}_wilson_ours": o.wilson,
                        f"{d}_replans_success_paper": p.mean_replans_success,
                        f"{d}_replans_success_ours": o.mean_replans_success,
                        f"{d}_actions_success_paper": p.mean_happenings_success,
                        f"{d}_happenings_success_ours": o.mean_happenings_success,
                        f"{d}_actions_failure_paper": p.mean_happenings_failure,
                        f"{d}_happenings_failure_ours": o.mean_happenings_failure})
        if "esterel" in s.dispatchers and "olisipo" in s.dispatchers:
            row["improvement_paper"] = t.improvement()
            row["improvement_ours"] = s.improvement()
        rows.append(row)
    return rows


def comparison_markdown(ours: Sequence[ProblemSummary], paper: Sequence[ProblemSummary],
                        explain: bool = True) -> str:
    """Return our results next to the paper's (success rates, improvement, M2, M3) as Markdown."""
    rows = comparison_rows(ours, paper)
    if not rows:
        return "(no problem of this run has paper data: the paper ran sf3/p1-p10 and af3/p1-p8)\n"
    head = ["problem", "Esterel success paper", "Esterel success ours", "Olisipo success paper",
            "Olisipo success ours", "improvement paper", "improvement ours",
            "mean replans over successes E/O paper", "mean replans over successes E/O ours",
            "mean actions over successes E/O paper", "mean happenings over successes E/O ours",
            "mean actions over failures E/O paper", "mean happenings over failures E/O ours"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]

    def pair(r, key):
        return f"{_fmt(r.get(key.format('esterel')), 2)} / {_fmt(r.get(key.format('olisipo')), 2)}"

    for r in rows:
        def rate(d, who):
            w = r.get(f"{d}_wilson_{who}")
            return "-" if w is None else _rate_cell(r[f"{d}_successes_{who}"], r[f"{d}_trials_{who}"], w)

        def imp(who):
            v = r.get(f"improvement_{who}")
            return "-" if v is None else f"[{v[0]:.3f}, {v[1]:.3f}]"

        cells = [r["problem"], rate("esterel", "paper"), rate("esterel", "ours"), rate("olisipo", "paper"),
                 rate("olisipo", "ours"), imp("paper"), imp("ours"),
                 pair(r, "{}_replans_success_paper"), pair(r, "{}_replans_success_ours"),
                 pair(r, "{}_actions_success_paper"), pair(r, "{}_happenings_success_ours"),
                 pair(r, "{}_actions_failure_paper"), pair(r, "{}_happenings_failure_ours")]
        lines.append("| " + " | ".join(cells) + " |")
    text = "\n".join(lines) + "\n\n" + TABLE_NOTE.replace("happenings", "happenings (the paper: actions)") + "\n"
    if explain:
        text += "\n" + DIFFERENCES + "\n"
    return text


# ------------------------------------------------------------------------------------------------
# Figures 4-6
# ------------------------------------------------------------------------------------------------

#: (file stem, summary attribute, what is counted, on which trials).
_FIGURES = (("fig4_replans_success", "replans_success", "replans", "successful trials"),
            ("fig5_happenings_success", "happenings_success", None, "successful trials"),
            ("fig6_happenings_failure", "happenings_failure", None, "failed trials"))
#: Resolution of the figures: with the minimum width below they are at least 880 pixels wide.
FIGURE_DPI = 110
FIGURE_MIN_WIDTH = 8.0   # inches


def _group(name: str) -> str:
    return name.split("/", 1)[0] if "/" in name else "problems"


def plot_distributions(summaries: Sequence[ProblemSummary], outdir: str | Path, suffix: str = "",
                       title: str | None = None, counted: str = "happenings",
                       domains: Mapping[str, str] | None = None) -> list[Path]:
    """Draw Figures 4-6 as PNGs, one per metric and problem group (``sf3``, ``af3``, a domain).

    Each value of a metric gets a bar whose width is its frequency (a discrete
    violin); a black line marks the mean, and the legend says so.

    Parameters
    ----------
    summaries : sequence of ProblemSummary
    outdir : path
    suffix : str
        Added to every file name (``"_paper"`` for the paper's trials).
    title : str, optional
        Put before every figure's title (``"this run"``, ``"paper"``).
    counted : str
        What Figures 5 and 6 count: ``"happenings"`` (ours, docs/MODEL.md section 5)
        or ``"actions"`` (what the paper counted, ROSPlan actions).
    domains : mapping, optional
        ``{problem name: domain name}``: groups those problems by their domain
        and names it in the titles (for problems of your own files, whose names
        such as ``p01/probs`` say nothing of the domain).  Other names are
        grouped by their prefix (``sf3/p1`` -> ``sf3``).

    Returns
    -------
    list of Path
        The files written: ``fig4_replans_success_<group><suffix>.png`` and so on.
    """
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch, Rectangle

    domains = dict(domains or {})
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    groups: dict[str, list[ProblemSummary]] = {}
    for s in summaries:
        groups.setdefault(domains.get(s.name) or _group(s.name), []).append(s)
    ds = _dispatchers(summaries)
    paths = []
    for fname, attr, what, trials in _FIGURES:
        label = f"{what or counted} on {trials}"
        for g, items in groups.items():
            by_domain = any(s.name in domains for s in items)
            width_in = max(FIGURE_MIN_WIDTH, 0.9 * len(items) * max(1, len(ds)) + 2.0)
            fig, ax = plt.subplots(figsize=(width_in, 5.0))
            width = 0.8 / max(1, len(ds))
            for i, s in enumerate(items):
                for j, d in enumerate(ds):
                    x0 = i + (j - (len(ds) - 1) / 2) * width
                    summ = s.dispatchers.get(d)
                    dist: Mapping[int, int] = getattr(summ, attr) if summ is not None else {}
                    total = sum(dist.values())
                    if not total:
                        continue
                    peak = max(dist.values())
                    for v, c in dist.items():
                        half = 0.45 * width * c / peak
                        ax.add_patch(Rectangle((x0 - half, v - 0.4), 2 * half, 0.8, color=dispatcher_colour(d),
                                               alpha=0.8, linewidth=0))
                    mean = sum(v * c for v, c in dist.items()) / total
                    ax.plot([x0 - 0.45 * width, x0 + 0.45 * width], [mean, mean], color="black", lw=1.5)
            ax.set_xticks(range(len(items)))
            ax.set_xticklabels([s.name if by_domain else s.name.split("/", 1)[-1] for s in items], fontsize=10)
            ax.set_xlim(-0.6, len(items) - 0.4)
            ymax = max([v for s in items for d in ds if d in s.dispatchers
                        for v in getattr(s.dispatchers[d], attr)] or [1])
            ax.set_ylim(-0.8, ymax + 0.8)
            ax.set_ylabel(label, fontsize=11)
            ax.set_xlabel("problem" if by_domain else f"{g} configuration", fontsize=11)
            name = f"domain {g}" if by_domain else g.upper()
            ax.set_title((title + ": " if title else "") + f"{name}, {label}", fontsize=12)
            handles = [Patch(color=dispatcher_colour(d), label=d) for d in ds]
            handles.append(Line2D([], [], color="black", lw=1.5, label="mean"))
            ax.legend(handles=handles, fontsize=10, loc="upper right")
            ax.tick_params(labelsize=10)
            ax.grid(axis="y", alpha=0.3)
            fig.tight_layout()
            path = outdir / f"{fname}_{re.sub(r'[^A-Za-z0-9_.-]+', '_', g)}{suffix}.png"
            try:
                with atomic_path(path) as tmp:
                    fig.savefig(tmp, dpi=FIGURE_DPI, format="png")
            finally:
                plt.close(fig)
            paths.append(path)
    return paths


# ------------------------------------------------------------------------------------------------
# Everything
# ------------------------------------------------------------------------------------------------


def write_report(result: ExperimentResult | Sequence[ProblemSummary], outdir: str | Path,
                 compare: bool = True, plots: bool = True, extra: Mapping[str, Any] | None = None,
                 domains: Mapping[str, str] | None = None) -> dict[str, Any]:
    """Write ``table.md``, ``table.csv``, ``summary.json``, ``comparison.md`` and the figures.

    Every file is written to a temporary file in ``outdir`` and renamed over
    the old one (:func:`olisipo_pgm.experiment.write_atomic`): a write that
    fails or is killed leaves the previous file whole.

    Parameters
    ----------
    result : ExperimentResult or sequence of ProblemSummary
    outdir : path
    compare : bool
        Add the side-by-side with the paper (for the bundled SF3/AF3 configurations).
    plots : bool
        Draw Figures 4-6 (ours and, with ``compare``, the paper's from its raw trials).
    extra : mapping, optional
        Added to ``summary.json`` (for instance timings and settings).
    domains : mapping, optional
        ``{problem name: domain name}`` for the figures' groups and titles
        (see :func:`plot_distributions`).

    Returns
    -------
    dict
        Paths written (``table_md``, ``table_csv``, ``summary``, ``comparison``, ``figures``)
        and the texts ``table`` and ``comparison_text``.
    """
    summaries = list(result.summaries if isinstance(result, ExperimentResult) else result)
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    table = table_markdown(summaries)
    write_atomic(outdir / "table.md", table)
    write_table_csv(summaries, outdir / "table.csv")
    out: dict[str, Any] = {"table_md": outdir / "table.md", "table_csv": outdir / "table.csv", "table": table}
    summary = {"problems": [s.to_json() for s in summaries]}
    if extra:
        summary.update(extra)
    paper = paper_summaries([s.name for s in summaries]) if compare else []
    comp = ""
    if paper:
        comp = comparison_markdown(summaries, paper)
        write_atomic(outdir / "comparison.md", comp)
        out["comparison"] = outdir / "comparison.md"
        summary["paper"] = [s.to_json() for s in paper]
    out["comparison_text"] = comp
    write_atomic(outdir / "summary.json", json.dumps(summary, indent=1, allow_nan=False,
                                                     default=_json_default) + "\n")
    out["summary"] = outdir / "summary.json"
    figs: list[Path] = []
    if plots:
        figs += plot_distributions(summaries, outdir, title="this run", domains=domains)
        if paper:
            # the paper counted ROSPlan actions where we count happenings (DIFFERENCES)
            figs += plot_distributions(paper, outdir, suffix="_paper", title="paper", counted="actions")
    out["figures"] = figs
    return out


def _json_default(obj):
    if isinstance(obj, Path):
        return str(obj)
    if isinstance(obj, io.IOBase):
        return None
    raise TypeError(f"not JSON serialisable: {type(obj).__name__}")
