"""The standing bad-input campaign (issue 21, item 6): every command, every input kind, in the slow tier.

Each case is a command line and the verdict it must get:

- ``refused``: exit status 2, one line on stderr that names the path where a
  file is at fault, no traceback, within :data:`CASE_SECONDS`;
- ``accepted``: a documented acceptance (exit status 0, or 1 for "no plan"
  on stderr), with the place in the README or docs/MODEL.md that says so.

Run with ``pytest -m slow tests/test_bad_input_campaign.py``; ``python
tests/test_bad_input_campaign.py`` prints the count of cases by verdict.
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import signal
import sys
from dataclasses import dataclass, field
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SF3 = ROOT / "olisipo_pgm" / "data" / "sf3"
DOMAIN, PROBLEM, MODEL = SF3 / "domain.pddl", SF3 / "problem.pddl", SF3 / "p1.txt"
PLAN = """0.000: (go_maintain_machine m1) [1.000]
1.001: (go_maintain_machine m2) [1.000]
2.002: (go_maintain_machine m3) [1.000]
"""
ORDER = ["start (go_maintain_machine m1)", "end (go_maintain_machine m1)"]
#: One trial outcome of ``experiment sf3/p1 --dispatchers esterel`` (seed 0).
LINE = json.dumps({"problem": "sf3/p1", "dispatcher": "esterel", "trial": 0, "success": True, "replans": 0,
                   "happenings": 6, "reason": None, "seed": 0})

#: Seconds a case may take (a case that reads a FIFO or loops for ever fails here, not the suite);
#: ``OLISIPO_CASE_SECONDS`` overrides it.
CASE_SECONDS = int(os.environ.get("OLISIPO_CASE_SECONDS", "60"))


@dataclass(frozen=True)
class Case:
    """One attack: ``argv`` with ``{T}`` for the case's folder, the files to make there, the verdict."""

    name: str
    argv: tuple[str, ...]
    verdict: str = "refused"            # or "accepted"
    files: dict = field(default_factory=dict)   # name -> text, bytes, or ("fifo"|"device"|"loop"|"dangling"|"dir")
    names: str | None = None            # the path the one line must name ({T}/...)
    documented: str = ""                # where an acceptance is documented


def _make(folder: Path, files: dict) -> None:
    for name, what in files.items():
        p = folder / name
        p.parent.mkdir(parents=True, exist_ok=True)
        if what == "fifo":
            os.mkfifo(p)
        elif what == "device":
            p.symlink_to("/dev/zero")
        elif what == "loop":
            p.symlink_to(p)
        elif what == "dangling":
            p.symlink_to(folder / "nowhere" / "x")
        elif what == "dir":
            p.mkdir()
        elif isinstance(what, bytes):
            p.write_bytes(what)
        else:
            p.write_text(what)


SPECIAL = ("fifo", "device", "loop", "dangling", "dir")


def _cases() -> list[Case]:
    out: list[Case] = []
    T = "{T}"
    # -- special files in every input place ------------------------------------------------------------
    places = {
        "domain": [("check", "X", str(PROBLEM)), ("plan", "X", str(PROBLEM)), ("graph", "X", str(PROBLEM)),
                   ("optimum", "X", str(PROBLEM), "--model", "deterministic"),
                   ("evaluate", "X", str(PROBLEM), "--model", "deterministic", "--order", *ORDER),
                   ("search", "X", str(PROBLEM), "--model", "deterministic")],
        "problem": [("check", str(DOMAIN), "X"), ("plan", str(DOMAIN), "X"), ("graph", str(DOMAIN), "X"),
                    ("optimum", str(DOMAIN), "X", "--model", "deterministic"),
                    ("evaluate", str(DOMAIN), "X", "--model", "deterministic", "--order", *ORDER),
                    ("search", str(DOMAIN), "X", "--model", "deterministic")],
        "model": [("evaluate", "sf3", "--model", "X", "--order", *ORDER), ("optimum", "sf3", "--model", "X"),
                  ("simulate", "sf3", "--model", "X", "--trials", "2"), ("check", "sf3", "--model", "X")],
        "plan": [("check", "sf3", "--plan", "X"), ("evaluate", "sf3/p1", "--plan", "X"),
                 ("graph", "sf3", "--plan", "X"), ("search", "sf3/p1", "--plan", "X")],
        "order": [("evaluate", "sf3/p1", "--order-file", "X")],
        "state": [("plan", "sf3", "--state", "X"), ("evaluate", "sf3/p1", "--state", "X", "--order", *ORDER)],
        "traces": [("fit", "X", "--domain", "sf3", "--out", f"{T}/fit.yaml")],
    }
    for kind in SPECIAL:
        for place, commands in places.items():
            for argv in commands:
                if kind == "dir" and place == "traces":
                    continue   # a folder of traces is an input of its own (its *.jsonl files)
                x = f"{T}/in-{place}"
                out.append(Case(f"{kind}-{place}-{argv[0]}", tuple(x if a == "X" else a for a in argv),
                                files={f"in-{place}": kind}, names=x))
        for f in ("trials.jsonl", "settings.json"):
            out.append(Case(f"{kind}-resume-{f}", ("experiment", "sf3/p1", "--dispatchers", "esterel", "--trials", "2",
                                                   "--workers", "1", "--no-plots", "--out", f"{T}/out", "--resume"),
                            files={"out/trials.jsonl": LINE + "\n" if f != "trials.jsonl" else kind,
                                   **({f"out/{f}": kind} if f != "trials.jsonl" else {})},
                            names=f"{T}/out/{f}"))
        if kind in ("loop", "dangling"):
            out.append(Case(f"{kind}-out-experiment", ("experiment", "sf3/p1", "--trials", "1", "--out", f"{T}/res"),
                            files={"res": kind}, names=f"{T}/res"))
    # -- numbers out of range in every numeric flag --------------------------------------------------------
    flags = {
        "experiment": ["--trials", "--workers", "--seed", "--max-replans", "--max-happenings", "--planner-timeout",
                       "--planner-memory", "--pgen-budget", "--dask-timeout"],
        "simulate": ["--trials", "--seed", "--max-replans", "--max-happenings", "--planner-timeout",
                     "--pgen-budget"],
        "search": ["--max-nodes", "--budget", "--planner-timeout", "--planner-memory"],
        "optimum": ["--horizon"],
        "plan": ["--planner-timeout", "--planner-memory"],
    }
    values = ["-1", "nan", "inf", "-inf", "abc", "1e400", str(10 ** 30), ""]
    for command, fl in flags.items():
        name = "sf3/p1"
        for flag in fl:
            for v in values:
                if command == "optimum" and v == str(10 ** 30):
                    continue   # accepted: below, documented
                if flag in ("--seed",) and v == str(10 ** 30):
                    continue   # a seed of any size is a seed
                if flag in ("--budget", "--pgen-budget") and v in ("inf",):
                    continue   # both read "none" and numbers; inf seconds is refused below with its own case
                out.append(Case(f"number-{command}{flag}={v or 'empty'}",
                                (command, name, flag, v, *(("--out", f"{T}/o") if command == "experiment" else ()))))
    out.append(Case("number-optimum-huge-horizon", ("optimum", "sf3/p1", "--horizon", str(10 ** 30)),
                    verdict="accepted", documented="docs/MODEL.md §7 and olisipo optimum: the fixpoint"))
    # -- PDDL text ------------------------------------------------------------------------------------------
    dom, prob = DOMAIN.read_text(), PROBLEM.read_text()
    pddl = {
        "empty": "", "one-paren": "(", "unbalanced": dom[: len(dom) // 2], "latin-1": b"(define (domain caf\xe9))",
        "nul": b"(define\x00 (domain x))",
        "bidi-name": dom.replace("machine_is_working", "machine_is_wor\u202eking", 1),
        "accented-name": dom.replace("machine_is_working", "m\u00e1quina", 1), "deep": "(" * 100_000,
        "not-pddl": "hello world\n", "json": '{"domain": 1}', "problem-as-domain": prob,
        "unknown-requirement": dom.replace(":durative-actions", ":durative-actions :no-such-requirement", 1),
    }
    for k, text in pddl.items():
        out.append(Case(f"pddl-domain-{k}", ("check", f"{T}/d.pddl", str(PROBLEM)), files={"d.pddl": text},
                        names=f"{T}/d.pddl"))
    pp = {
        "empty": "", "unbalanced": prob[: len(prob) // 2], "latin-1": b"(define (problem caf\xe9))",
        "bidi-object": prob.replace("m1 m2 m3 - machine", "m1 m\u20672 m3 - machine", 1),
        "unknown-object-in-init": prob.replace("(machine_is_working m1)", "(machine_is_working m9)", 1),
        "unknown-predicate": prob.replace("(machine_is_working m1)", "(no_such_predicate m1)", 1),
        "wrong-domain": prob.replace("factory_robot", "other_domain", 1), "domain-as-problem": dom,
        "deep": "(" * 100_000,
    }
    for k, text in pp.items():
        out.append(Case(f"pddl-problem-{k}", ("check", str(DOMAIN), f"{T}/p.pddl"), files={"p.pddl": text},
                        names=f"{T}/p.pddl"))
    out.append(Case("pddl-comment-with-unicode", ("check", str(DOMAIN), f"{T}/p.pddl"), verdict="accepted",
                    files={"p.pddl": "; caf\u00e9 \u202e\n" + prob}, documented="comments may hold any character"))
    # -- probability files ----------------------------------------------------------------------------------
    models = {
        "negative": "successes:\n  (go_maintain_machine m1): -0.5\n",
        "above-one": "successes:\n  (go_maintain_machine m1): 2\n",
        "nan": "successes:\n  (go_maintain_machine m1): .nan\n",
        "text": "successes:\n  (go_maintain_machine m1): high\n",
        "unknown-action": "successes:\n  (fly m1): 0.5\n",
        "duplicate-key": "successes:\n  (go_maintain_machine m1): 0.5\n  (go_maintain_machine m1): 0.6\n",
        "not-yaml": "successes: [\n", "list": "- 1\n- 2\n", "binary": b"\x89PNG\r\n\x1a\n\x00\x00",
        "latin-1": b"successes:\n  caf\xe9: 0.5\n", "text-format-bad": "machine_is_working#m1 x y\n",
        "text-format-range": "machine_is_working#m1 0.5 1.5\n", "inf": "successes:\n  (go_maintain_machine m1): .inf\n",
    }
    for k, text in models.items():
        out.append(Case(f"model-{k}", ("evaluate", "sf3", "--model", f"{T}/m.yaml", "--order", *ORDER),
                        files={"m.yaml": text}, names=f"{T}/m.yaml"))
        out.append(Case(f"model-{k}-optimum", ("optimum", "sf3", "--model", f"{T}/m.yaml"),
                        files={"m.yaml": text}, names=f"{T}/m.yaml"))
    # -- plans and orders -----------------------------------------------------------------------------------
    plans = {
        "empty-but-goal-false": "", "garbage": "this is not a plan\n", "unknown-action": "0.000: (fly m1) [1.000]\n",
        "negative-duration": "0.000: (go_maintain_machine m1) [-1.000]\n",
        "nan-time": "nan: (go_maintain_machine m1) [1.000]\n", "latin-1": b"0.000: (caf\xe9) [1.0]\n",
        "wrong-arity": "0.000: (go_maintain_machine m1 m2) [1.000]\n",
    }
    for k, text in plans.items():
        for command in ("check", "evaluate"):
            out.append(Case(f"plan-{k}-{command}", (command, "sf3/p1", "--plan", f"{T}/x.plan"),
                            files={"x.plan": text}, names=f"{T}/x.plan"))
    orders = {"unknown": "start (fly m1)\n", "garbage": "hello\n", "latin-1": b"start (caf\xe9)\n",
              "end-before-start": "end (go_maintain_machine m1)\n"}
    for k, text in orders.items():
        out.append(Case(f"order-{k}", ("evaluate", "sf3/p1", "--order-file", f"{T}/o.txt"), files={"o.txt": text},
                        names=f"{T}/o.txt"))
    # -- traces ---------------------------------------------------------------------------------------------
    good = {"trial": 0, "step": 0, "happening": "start (go_maintain_machine m1)", "succeeded": True,
            "before": ["(machine_is_working m1)"], "after": ["(machine_is_working m1)"]}
    traces = {
        "nan-step": json.dumps({**good, "step": float("nan")}), "inf-step": json.dumps({**good, "step": float("inf")}),
        "text-step": json.dumps({**good, "step": "one"}), "not-json": "{", "list": "[1, 2]",
        "unknown-happening": json.dumps({**good, "happening": "start (fly m1)"}),
        "no-succeeded": json.dumps({k: v for k, v in good.items() if k != "succeeded"}),
        "succeeded-text": json.dumps({**good, "succeeded": "yes"}),
        "unknown-fact": json.dumps({**good, "before": ["(no_such m1)"]}), "latin-1": b'{"caf\xe9": 1}\n',
    }
    for k, text in traces.items():
        out.append(Case(f"traces-{k}", ("fit", f"{T}/t.jsonl", "--domain", "sf3", "--out", f"{T}/f.yaml"),
                        files={"t.jsonl": text if isinstance(text, bytes) else text + "\n"}, names=f"{T}/t.jsonl"))
    for prior in ("-1,nan", "-1,1", "0,1", "1,inf", "nan,nan", "1", "a,b", "1,2,3"):
        out.append(Case(f"prior-{prior}", ("fit", f"{T}/t.jsonl", "--domain", "sf3", "--out", f"{T}/f.yaml",
                                           "--prior", prior), files={"t.jsonl": json.dumps(good) + "\n"}))
    # -- results folders ------------------------------------------------------------------------------------
    run = ("experiment", "sf3/p1", "--dispatchers", "esterel", "--trials", "2", "--workers", "1", "--no-plots",
           "--out", f"{T}/out")
    line = LINE
    results = {
        "malformed-middle": "{\n" + line + "\n", "conflict": line + "\n" + line.replace("true", "false") + "\n",
        "other-seed": line.replace('"seed": 0', '"seed": 9') + "\n",
        "binary": b"\x00\xff\xfe\n" + line.encode() + b"\n",
    }
    for k, text in results.items():
        out.append(Case(f"resume-{k}", (*run, "--resume"), files={"out/trials.jsonl": text},
                        names=f"{T}/out/trials.jsonl"))
    out.append(Case("resume-settings-damaged", (*run, "--resume"),
                    files={"out/trials.jsonl": line + "\n", "out/settings.json": "{"}, names=f"{T}/out/settings.json"))
    out.append(Case("resume-torn-last-line", (*run, "--resume"), verdict="accepted",
                    files={"out/trials.jsonl": line + "\n" + line[:20]},
                    documented="README, What you can rely on: a torn last line is dropped"))
    out.append(Case("out-is-a-file", run, files={"out": "a file\n"}, names=f"{T}/out"))
    out.append(Case("resume-and-overwrite", (*run, "--resume", "--overwrite")))
    out.append(Case("export-unknown-suffix", ("evaluate", "sf3/p1", "--order", *ORDER, "--export", f"{T}/x.txt")))
    out.append(Case("export-into-a-folder", ("evaluate", "sf3/p1", "--order", *ORDER, "--export", f"{T}/d.bif"),
                    files={"d.bif": "dir"}, names=f"{T}/d.bif"))
    out.append(Case("fit-out-a-folder", ("fit", f"{T}/t.jsonl", "--domain", "sf3", "--out", f"{T}/d"),
                    files={"t.jsonl": json.dumps(good) + "\n", "d": "dir"}, names=f"{T}/d"))
    out.append(Case("fit-out-a-symlink-loop", ("fit", f"{T}/t.jsonl", "--domain", "sf3", "--out", f"{T}/l"),
                    files={"t.jsonl": json.dumps(good) + "\n", "l": "loop"}, verdict="accepted",
                    documented="files.py atomic_path: a symlink at the target is replaced, never followed"))
    out.append(Case("planner-output-flood", ("plan", "sf3", "--planner-cmd", "yes {domain} {problem}"),
                    verdict="accepted", documented="README: past 64 MiB of output, no plan (exit 1)"))
    out.append(Case("unknown-dispatcher", ("experiment", "sf3/p1", "--dispatchers", "nobody", "--out", f"{T}/o")))
    out.append(Case("unknown-bundled-name", ("check", "sf9/p1")))
    out.append(Case("unknown-planner", ("plan", "sf3", "--planner", "no-such-planner")))
    out.append(Case("planner-cmd-without-fields", ("plan", "sf3", "--planner-cmd", "popf")))
    return out


CASES = _cases()


def _run(case: Case, folder: Path) -> tuple[int | str, str, str]:
    """Run the case in this process (a timer bounds it); return (status, stdout, stderr).

    The status is ``"slow"`` for a case that ran past :data:`CASE_SECONDS`, ``"traceback"`` for one
    that raised (its traceback on the returned stderr).
    """
    import traceback

    from olisipo_pgm.cli import main

    _make(folder, case.files)
    argv = [a.replace("{T}", str(folder)) for a in case.argv]
    out, err = io.StringIO(), io.StringIO()

    def late(signum, frame):
        raise TimeoutError(f"the case ran past {CASE_SECONDS} s")

    old = signal.signal(signal.SIGALRM, late)
    signal.alarm(CASE_SECONDS)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                code = main(argv)
            except SystemExit as exc:
                code = exc.code if isinstance(exc.code, int) else 2
            except TimeoutError:
                code = "slow"
            except Exception:   # noqa: BLE001 - a bug of the command: the case's verdict says so
                code = "traceback"
                traceback.print_exc()
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
    return code, out.getvalue(), err.getvalue()


def verdict(case: Case, code: int | str, out: str, err: str, folder: Path) -> str:
    """What the run got: ``refused``, ``accepted``, or the failure (``slow``, ``traceback``, ``weak``)."""
    if code == "slow":
        return "slow"
    if "Traceback" in err or code == "traceback":
        return "traceback"
    if code == 2:
        lines = err.strip().splitlines()
        if len(lines) != 1:
            return "weak: not one line"
        if case.names is not None and case.names.replace("{T}", str(folder)) not in lines[0]:
            return "weak: the path is not named"
        return "refused"
    if code in (0, 1):
        return "accepted"
    return f"status {code}"


@pytest.mark.slow
@pytest.mark.parametrize("case", CASES, ids=[c.name for c in CASES])
def test_bad_input(case, tmp_path):
    code, out, err = _run(case, tmp_path)
    got = verdict(case, code, out, err, tmp_path)
    assert got == case.verdict, f"{case.name}: {got} (status {code}): {err.strip()[-400:]}"


def test_the_campaign_has_at_least_250_cases_and_documents_every_acceptance():
    assert len(CASES) >= 250
    assert len({c.name for c in CASES}) == len(CASES)
    assert all(c.documented for c in CASES if c.verdict == "accepted")


if __name__ == "__main__":   # the count of cases by verdict, for the closing note
    import tempfile
    from collections import Counter

    counts: Counter = Counter()
    for c in CASES:
        with tempfile.TemporaryDirectory() as d:
            code, o, e = _run(c, Path(d))
            got = verdict(c, code, o, e, Path(d))
        counts[(c.verdict, got)] += 1
        if got != c.verdict:
            print(f"{c.name}: expected {c.verdict}, got {got}: {e.strip()[-300:]}", file=sys.stderr)
    for (want, got), n in sorted(counts.items()):
        print(f"expected {want:9s} got {got:28s} {n}")
    print(f"{len(CASES)} cases")
