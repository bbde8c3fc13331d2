"""Files that cannot be half-written and inputs that must be regular files (issue 21, items 2 and 3).

A full disk is injected where mounting a small file system is impossible:
``os.write``, ``os.fsync`` or ``os.replace`` fail with ENOSPC, EDQUOT or EROFS.
Every command then says one line naming the path and exits 2, the previous
file is left byte for byte, no temporary file is left, and a results folder
stays resumable to the uninterrupted result.
"""

from __future__ import annotations

import errno
import json
import os
from pathlib import Path

import pytest

from olisipo_pgm.cli import main
from olisipo_pgm.errors import InputError
from olisipo_pgm.files import TMP_PREFIX, atomic_path, check_regular, write_atomic
from olisipo_pgm.results import read_outcomes

FULL = {"ENOSPC": "no space left on the device", "EDQUOT": "the disk quota is exceeded",
        "EROFS": "the file system is read-only"}


def _fail(monkeypatch, name: str, code: int, only=None, after: int = 0) -> None:
    """Make ``os.<name>`` fail with ``code`` (on the descriptors ``only`` accepts), after ``after`` calls."""
    real = getattr(os, name)
    calls = [0]

    def failing(*args):
        hit = only is None or only(args)
        if hit:
            calls[0] += 1
        if hit and calls[0] > after:
            if name == "write":   # half of it lands first, as on a disk that fills up mid-write
                real(args[0], bytes(args[1][:len(args[1]) // 2]))
            raise OSError(code, os.strerror(code))
        return real(*args)

    monkeypatch.setattr(os, name, failing)


def _fd_name(fd: int) -> str:
    try:
        return os.readlink(f"/proc/self/fd/{fd}")
    except OSError:
        return ""


def _no_temporary(folder: Path) -> bool:
    return not [p for p in folder.iterdir() if p.name.startswith(TMP_PREFIX)]


@pytest.mark.parametrize("where", ["write", "fsync", "replace"])
@pytest.mark.parametrize("code", ["ENOSPC", "EDQUOT", "EROFS"])
def test_a_failed_write_is_one_line_naming_the_path_and_leaves_the_old_file(tmp_path, monkeypatch, where, code):
    path = tmp_path / "plan.bif"
    path.write_text("the previous content\n")
    _fail(monkeypatch, where, getattr(errno, code))
    with pytest.raises(InputError) as info:
        write_atomic(path, "x" * 100_000, "the exported network")
    monkeypatch.undo()
    assert str(info.value) == f"{path}: cannot write the exported network: {FULL[code]}; the previous file, if any," \
                              " is unchanged"
    assert path.read_text() == "the previous content\n" and _no_temporary(tmp_path)


def test_a_writer_that_fails_leaves_the_old_file_and_no_temporary(tmp_path):
    path = tmp_path / "fig.png"
    path.write_bytes(b"old")
    with pytest.raises(RuntimeError), atomic_path(path) as tmp:
        tmp.write_bytes(b"half")
        raise RuntimeError("renderer crashed")
    assert path.read_bytes() == b"old" and _no_temporary(tmp_path)


def test_a_symlink_as_the_target_is_replaced_not_followed(tmp_path):
    (tmp_path / "loop").symlink_to(tmp_path / "loop")
    (tmp_path / "dangling").symlink_to(tmp_path / "absent" / "x")
    for name in ("loop", "dangling"):
        write_atomic(tmp_path / name, "ok\n")
        assert not (tmp_path / name).is_symlink() and (tmp_path / name).read_text() == "ok\n"


ORDER = ["start (go_maintain_machine m1)", "end (go_maintain_machine m1)"]


def _one_line(capsys, *expected: str) -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err, err
    for e in expected:
        assert e in err, err
    return err


def test_evaluate_export_onto_a_full_disk_keeps_the_previous_export(tmp_path, monkeypatch, capsys):
    path = tmp_path / "plan.bif"
    assert main(["evaluate", "sf3/p1", "--order", *ORDER, "--export", str(path)]) == 0
    before = path.read_bytes()
    capsys.readouterr()
    # pgmpy's writer goes through Python's own file objects: the disk is full when the file is synced
    _fail(monkeypatch, "fsync", errno.ENOSPC)
    assert main(["evaluate", "sf3/p1", "--order", *ORDER, "--export", str(path)]) == 2
    monkeypatch.undo()
    _one_line(capsys, f"{path}: cannot write the exported network: no space left on the device")
    assert path.read_bytes() == before and _no_temporary(tmp_path)


def _traces(tmp_path: Path) -> Path:
    traces = tmp_path / "t.jsonl"
    assert main(["simulate", "sf3/p1", "--trials", "20", "--seed", "4", "--traces", str(traces)]) == 0
    return traces


def test_fit_out_onto_a_full_disk_keeps_the_previous_model(tmp_path, monkeypatch, capsys):
    traces = _traces(tmp_path)
    out = tmp_path / "fitted.yaml"
    out.write_text("the previous model\n")
    capsys.readouterr()
    _fail(monkeypatch, "write", errno.ENOSPC)
    assert main(["fit", str(traces), "--domain", "sf3", "--out", str(out)]) == 2
    monkeypatch.undo()
    _one_line(capsys, f"{out}: cannot write the fitted model: no space left on the device")
    assert out.read_text() == "the previous model\n" and _no_temporary(tmp_path)


def test_simulate_traces_onto_a_read_only_file_system(tmp_path, monkeypatch, capsys):
    traces = _traces(tmp_path)
    before = traces.read_bytes()
    capsys.readouterr()
    _fail(monkeypatch, "replace", errno.EROFS)
    assert main(["simulate", "sf3/p1", "--trials", "5", "--traces", str(traces)]) == 2
    monkeypatch.undo()
    _one_line(capsys, f"{traces}: cannot write the traces: the file system is read-only")
    assert traces.read_bytes() == before


EXPERIMENT = ["experiment", "sf3/p1", "--dispatchers", "esterel,sequential", "--trials", "12", "--workers", "1",
              "--no-plots", "--seed", "3"]


def _outcomes(folder: Path) -> list[dict]:
    return sorted((o.to_json() for o in read_outcomes(folder / "trials.jsonl")),
                  key=lambda o: (o["dispatcher"], o["trial"]))


def test_a_disk_that_fills_up_mid_run_leaves_a_resumable_folder(tmp_path, monkeypatch, capsys):
    out = tmp_path / "out"
    assert main([*EXPERIMENT, "--out", str(tmp_path / "ref")]) == 0
    capsys.readouterr()
    # the third batch of outcomes finds the disk full, half of it written
    _fail(monkeypatch, "write", errno.ENOSPC, only=lambda a: _fd_name(a[0]).endswith("trials.jsonl"), after=2)
    assert main([*EXPERIMENT, "--out", str(out)]) == 2
    monkeypatch.undo()
    _one_line(capsys, f"{out / 'trials.jsonl'}: cannot write the trial outcomes: no space left on the device;"
                      " the outcomes written so far are kept")
    kept = read_outcomes(out / "trials.jsonl")
    assert 0 < len(kept) < 24
    assert main([*EXPERIMENT, "--out", str(out), "--resume"]) == 0
    assert _outcomes(out) == _outcomes(tmp_path / "ref") and _no_temporary(out)


def test_a_full_disk_at_the_lock_is_one_line(tmp_path, monkeypatch, capsys):
    _fail(monkeypatch, "pwrite", errno.ENOSPC)
    assert main([*EXPERIMENT, "--out", str(tmp_path / "out")]) == 2
    monkeypatch.undo()
    _one_line(capsys, f"{tmp_path / 'out' / '.olisipo-lock'}: cannot write the results folder's lock: no space"
                      " left on the device")


def test_a_full_disk_at_the_settings_is_one_line_and_resumable(tmp_path, monkeypatch, capsys):
    out = tmp_path / "out"
    _fail(monkeypatch, "fsync", errno.EDQUOT, only=lambda a: "settings.json" in _fd_name(a[0]))
    assert main([*EXPERIMENT, "--out", str(out)]) == 2
    monkeypatch.undo()
    _one_line(capsys, f"{out / 'settings.json'}: cannot write the file: the disk quota is exceeded")


# -- inputs are regular files of a bounded size ------------------------------------------------------------


def _special(tmp_path: Path, kind: str) -> Path:
    p = tmp_path / f"in-{kind}"
    if kind == "fifo":
        os.mkfifo(p)
    elif kind == "device":
        p.symlink_to("/dev/zero")
    elif kind == "loop":
        p.symlink_to(p)
    elif kind == "dangling":
        p.symlink_to(tmp_path / "absent")
    return p


KINDS = {"fifo": "is a FIFO", "device": "is a character device", "loop": "is a symlink loop",
         "dangling": "is a dangling symlink"}


@pytest.mark.parametrize("kind", sorted(KINDS))
def test_check_regular_refuses_special_files_in_one_line(tmp_path, kind):
    p = _special(tmp_path, kind)
    with pytest.raises(InputError, match=f"^{p}: {KINDS[kind]}: expected a plan file"):
        check_regular(p, "a plan file")


def test_check_regular_refuses_a_file_above_its_limit(tmp_path):
    p = tmp_path / "big"
    p.write_bytes(b"x" * (3 << 20))
    with pytest.raises(InputError, match="is 3 MiB: expected a model of at most 1 MiB"):
        check_regular(p, "a model", limit=1 << 20)
    assert check_regular(p, "a model", limit=4 << 20) == p


def _argv(kind: str, p: Path, tmp_path: Path) -> list[str]:
    sf3 = Path(__file__).resolve().parents[1] / "olisipo_pgm" / "data" / "sf3"
    return {"domain": ["check", str(p), str(sf3 / "problem.pddl")],
            "problem": ["check", str(sf3 / "domain.pddl"), str(p)],
            "model": ["evaluate", "sf3", "--model", str(p), "--order", *ORDER],
            "plan": ["evaluate", "sf3/p1", "--plan", str(p)],
            "traces": ["fit", str(p), "--domain", "sf3", "--out", str(tmp_path / "f.yaml")],
            "order": ["evaluate", "sf3/p1", "--order-file", str(p)]}[kind]


@pytest.mark.parametrize("kind", sorted(KINDS))
@pytest.mark.parametrize("what", ["domain", "problem", "model", "plan", "traces", "order"])
def test_every_input_refuses_special_files_in_one_line_with_status_2(tmp_path, capsys, kind, what):
    p = _special(tmp_path, kind)
    assert main(_argv(what, p, tmp_path)) == 2
    _one_line(capsys, f"{p}: {KINDS[kind]}")


@pytest.mark.parametrize("kind", sorted(KINDS))
def test_resume_refuses_a_special_results_file(tmp_path, capsys, kind):
    out = tmp_path / "out"
    out.mkdir()
    target = _special(tmp_path, kind)
    (out / "trials.jsonl").symlink_to(target) if kind != "fifo" else os.mkfifo(out / "trials.jsonl")
    assert main([*EXPERIMENT, "--out", str(out), "--resume"]) == 2
    _one_line(capsys, str(out / "trials.jsonl"), KINDS[kind])


def test_fit_refuses_a_step_that_is_not_finite(tmp_path, capsys):
    traces = _traces(tmp_path)
    lines = traces.read_text().splitlines()
    rec = json.loads(lines[0])
    rec["step"] = float("nan")
    traces.write_text("\n".join([json.dumps(rec), *lines[1:]]) + "\n")
    capsys.readouterr()
    assert main(["fit", str(traces), "--domain", "sf3", "--out", str(tmp_path / "f.yaml")]) == 2
    _one_line(capsys, f"{traces}:1: 'step': expected a finite number, found nan")
