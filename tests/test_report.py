"""Table 1, Figures 4-6 and the paper side-by-side."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from olisipo_pgm.experiment import TrialOutcome, summarise
from olisipo_pgm.report import (DIFFERENCES, TABLE_NOTE, comparison_markdown, comparison_rows, paper_summaries,
                                plot_distributions, read_paper_trials, table_markdown, table_rows,
                                table_note, write_report, write_table_csv)


def fake(name="sf3/p1"):
    outs = []
    for k in range(40):
        outs.append(TrialOutcome(name, "esterel", k, k % 4 == 0, k % 3, 6 + k % 5))
        outs.append(TrialOutcome(name, "olisipo", k, k % 2 == 0, 0, 6 + k % 2))
    return summarise(outs, dispatchers=["olisipo", "esterel"])


def test_paper_trials_are_bundled():
    rows = read_paper_trials("af3", 8, "olisipo")
    assert len(rows) == 2000 and sum(r[0] for r in rows) == 60
    names = [s.name for s in paper_summaries()]
    assert names == [f"sf3/p{k}" for k in range(1, 11)] + [f"af3/p{k}" for k in range(1, 9)]
    assert [s.name for s in paper_summaries(["af3/p2", "delivery/x", "sf3/p10"])] == ["af3/p2", "sf3/p10"]


def test_table_has_the_shape_of_table1():
    md = table_markdown(fake(), note=False)
    head, rule, row = md.splitlines()
    # Esterel before Olisipo, as in the paper, whatever order the run used.
    assert head.index("esterel success") < head.index("olisipo success") < head.index("improvement olisipo vs esterel")
    assert row.startswith("| sf3/p1 | 10/40 = 0.2500 [")
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert len(cells) == len(head.strip("|").split("|"))
    (r,) = table_rows(fake())
    assert r["esterel_successes"] == 10 and r["olisipo_successes"] == 20
    assert r["improvement_vs_esterel_low"] < r["improvement_vs_esterel_high"]


def test_table_with_plus_and_the_ceiling():
    from olisipo_pgm.experiment import Ceiling, ProblemSummary

    outs = [TrialOutcome("af3/p1", d, k, k % r == 0, 0, 9)
            for d, r in (("esterel", 4), ("olisipo", 3), ("olisipo-plus", 2)) for k in range(40)]
    (s,) = summarise(outs)
    s = ProblemSummary(s.name, s.dispatchers, Ceiling(0.5, 200, 1000, 1.0))
    head, rule, row = table_markdown([s], note=False).splitlines()
    cols = [c.strip() for c in head.strip("|").split("|")]
    cells = dict(zip(cols, (c.strip() for c in row.strip("|").split("|"))))
    assert cols.index("esterel success k/n = rate [Wilson]") < cols.index("olisipo success k/n = rate [Wilson]")
    assert "improvement olisipo-plus vs esterel" in cols and "improvement olisipo vs esterel" in cols
    assert cells["ceiling p_optimal_give_up"] == "0.5000"
    assert cells["olisipo-plus / ceiling"] == "1.000" and cells["esterel / ceiling"] == "0.500"
    (r,) = table_rows([s])
    assert r["ceiling_p_optimal_give_up"] == 0.5 and r["olisipo-plus_ratio_to_ceiling"] == 1.0
    assert r["improvement_olisipo-plus_vs_esterel_low"] < r["improvement_olisipo-plus_vs_esterel_high"]
    # a configuration above the ceiling's size limit says why
    s2 = ProblemSummary("big", s.dispatchers, Ceiling(None, 200, None, 0.0, "too large"))
    assert "- (too large)" in table_markdown([s2], note=False)


def test_csv_round_trip(tmp_path):
    path = write_table_csv(fake() + fake("af3/p2"), tmp_path / "t.csv")
    rows = list(csv.DictReader(open(path)))
    assert [r["problem"] for r in rows] == ["sf3/p1", "af3/p2"]
    assert int(rows[0]["olisipo_trials"]) == 40 and float(rows[0]["olisipo_mean_replans_success"]) == 0.0


def test_comparison_with_the_paper():
    ours = fake()
    rows = comparison_rows(ours, paper_summaries())
    assert len(rows) == 1 and rows[0]["esterel_rate_paper"] == pytest.approx(250 / 2000)
    assert rows[0]["olisipo_rate_ours"] == pytest.approx(0.5)
    md = comparison_markdown(ours, paper_summaries())
    assert "250/2000 = 0.1250 [0.1112, 0.1402]" in md and "rand()" in md and DIFFERENCES in md
    assert "±" not in md and "mean replans over successes" in md
    assert "no problem of this run" in comparison_markdown(fake("delivery/w4_m3_g2"), paper_summaries())


def test_plots_one_per_metric_and_group(tmp_path):
    paths = plot_distributions(fake() + fake("af3/p1"), tmp_path)
    names = sorted(p.name for p in paths)
    assert names == sorted(f"{f}_{g}.png" for f in ("fig4_replans_success", "fig5_happenings_success",
                                                      "fig6_happenings_failure") for g in ("sf3", "af3"))
    for p in paths:
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and p.stat().st_size > 5000


def test_write_report(tmp_path):
    rep = write_report(fake(), tmp_path, extra={"settings": {"seed": 1}})
    for key in ("table_md", "table_csv", "summary", "comparison"):
        assert rep[key].exists()
    js = json.loads(rep["summary"].read_text())
    assert js["settings"] == {"seed": 1}
    assert js["problems"][0]["dispatchers"]["olisipo"]["successes"] == 20
    assert js["paper"][0]["name"] == "sf3/p1"
    assert any(p.name.endswith("_paper.png") for p in rep["figures"])
    rep2 = write_report(fake("mine/x"), tmp_path / "b", plots=False)
    assert rep2["figures"] == [] and "comparison" not in rep2


def test_tables_show_the_observed_rate_not_the_wilson_centre():
    outs = [TrialOutcome("p", d, k, True, k % 2, 6) for d in ("esterel", "olisipo") for k in range(100)]
    md = table_markdown(summarise(outs))
    # 100/100 used to print as 0.9815 ± 0.0185, the interval's centre and half-width
    assert md.count("100/100 = 1.0000 [0.9630, 1.0000]") == 2 and "0.9815" not in md
    assert "mean replans over successes olisipo" in md and "mean happenings over failures esterel" in md
    assert "over the successful trials only" in TABLE_NOTE
    # footnotes only for the columns shown: no ceiling column, no word on it (issue 19)
    assert md.rstrip().endswith(table_note(True, False)) and "Ceiling" not in md and "Ceiling" in TABLE_NOTE


def _capture_figures(monkeypatch):
    """Record the title, axis labels, legend and pixel size of every figure saved."""
    from matplotlib.figure import Figure

    seen = []
    original = Figure.savefig

    def savefig(fig, path, *args, **kwargs):
        ax = fig.axes[0]
        w, h = fig.get_size_inches() * kwargs.get("dpi", fig.dpi)
        seen.append({"path": Path(path).name, "title": ax.get_title(), "ylabel": ax.get_ylabel(),
                     "ticks": [t.get_text() for t in ax.get_xticklabels()],
                     "legend": [t.get_text() for t in ax.get_legend().get_texts()], "px": (w, h)})
        return original(fig, path, *args, **kwargs)

    monkeypatch.setattr(Figure, "savefig", savefig)
    return seen


def test_figures_are_readable_as_they_are(tmp_path, monkeypatch):
    seen = _capture_figures(monkeypatch)
    write_report(fake(), tmp_path)
    ours = [f for f in seen if not f["path"].endswith("_paper.png")]
    paper = [f for f in seen if f["path"].endswith("_paper.png")]
    assert len(ours) == len(paper) == 3
    for f in seen:
        assert "mean" in f["legend"] and {"olisipo", "esterel"} <= set(f["legend"])
        assert f["px"][0] >= 800 and f["px"][1] >= 500
    # the paper counted actions, we count happenings
    assert [f["ylabel"] for f in paper] == ["replans on successful trials", "actions on successful trials",
                                            "actions on failed trials"]
    assert [f["ylabel"] for f in ours][1:] == ["happenings on successful trials", "happenings on failed trials"]
    assert all("happenings" not in f["title"] for f in paper)


def test_figures_of_your_own_domain_name_it(tmp_path, monkeypatch):
    seen = _capture_figures(monkeypatch)
    paths = plot_distributions(fake("p01/probs"), tmp_path, title="this run", domains={"p01/probs": "factory"})
    assert sorted(p.name for p in paths) == sorted(f"{f}_factory.png" for f in (
        "fig4_replans_success", "fig5_happenings_success", "fig6_happenings_failure"))
    assert seen[0]["title"] == "this run: domain factory, replans on successful trials"
    assert seen[0]["ticks"] == ["p01/probs"]


def test_a_failing_write_leaves_the_previous_report_whole(tmp_path, monkeypatch):
    # every file of a report is written beside it and renamed over it: a write that fails half way
    # (here: the disk fills up after the first half of each file) leaves the last report as it was
    import os

    from olisipo_pgm.errors import InputError

    write_report(fake(), tmp_path)
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    assert {"table.md", "table.csv", "summary.json", "comparison.md"} <= set(before)
    assert any(n.endswith(".png") for n in before)
    real_write = os.write

    def disk_full(fd, data):   # half of the first write lands, then the disk is full
        real_write(fd, bytes(data[:len(data) // 2]))
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "write", disk_full)
    with pytest.raises(InputError, match=r"\.(md|csv|json): cannot write the file: no space left on the device"):
        write_report(fake("sf3/p2"), tmp_path)
    monkeypatch.undo()
    # a figure whose drawing fails half way
    from matplotlib.figure import Figure

    def broken_savefig(fig, path, *args, **kwargs):
        Path(path).write_bytes(b"\x89PNG half")
        raise RuntimeError("renderer crashed")

    monkeypatch.setattr(Figure, "savefig", broken_savefig)
    with pytest.raises(RuntimeError, match="renderer crashed"):
        from olisipo_pgm.report import plot_distributions
        plot_distributions(fake("sf3/p2"), tmp_path)
    after = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    assert after == before   # the same files, the same bytes, no temporary file left
