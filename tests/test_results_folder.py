"""Results folders that cannot be corrupted: the lock, deduplicated outcomes, atomic rewrites, kills.

The kill tests run ``olisipo experiment`` in a subprocess and SIGKILL it
(verification/kill_resume.py holds the machinery and runs 50 kill points).
"""

from __future__ import annotations

import importlib.util
import json
import os
import random
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from olisipo_pgm.cli import main
from olisipo_pgm.errors import InputError
from olisipo_pgm.experiment import (LOCK_NAME, TrialOutcome, bundled_config, read_outcomes, results_lock,
                                    run_experiment, write_atomic)

ROOT = Path(__file__).resolve().parents[1]


def _kill_resume():
    spec = importlib.util.spec_from_file_location("kill_resume", ROOT / "verification" / "kill_resume.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module   # its dataclasses look their module up
    spec.loader.exec_module(module)
    return module


def _line(o: TrialOutcome) -> str:
    return json.dumps(o.to_json()) + "\n"


def _env():
    return {**os.environ, "PYTHONPATH": str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", "")}


# ------------------------------------------------------------------------------------------------
# Deduplicated outcomes
# ------------------------------------------------------------------------------------------------


def test_read_outcomes_drops_an_identical_duplicate(tmp_path):
    a = TrialOutcome("sf3/p1", "esterel", 0, True, 0, 7)
    b = TrialOutcome("sf3/p1", "esterel", 1, False, 2, 9, "no plan")
    path = tmp_path / "trials.jsonl"
    path.write_text(_line(a) + _line(b) + _line(a))
    assert read_outcomes(path) == [a, b]


def test_read_outcomes_refuses_conflicting_duplicates_naming_both_lines(tmp_path):
    a = TrialOutcome("sf3/p1", "esterel", 0, True, 0, 7)
    c = TrialOutcome("sf3/p1", "esterel", 0, False, 0, 7)
    other = TrialOutcome("sf3/p1", "olisipo", 0, False, 0, 7)
    path = tmp_path / "trials.jsonl"
    path.write_text(_line(a) + _line(other) + _line(c))
    with pytest.raises(InputError, match=r"trials.jsonl:3: trial 0 of esterel on sf3/p1 .* lines 1 and 3"):
        read_outcomes(path)


def test_read_outcomes_of_a_folder_is_refused(tmp_path):
    (tmp_path / "trials.jsonl").mkdir()
    with pytest.raises(InputError, match="is a folder"):
        read_outcomes(tmp_path / "trials.jsonl")


def test_resume_deduplicates_the_file_and_keeps_the_numbers(tmp_path):
    c = [bundled_config("sf3/p1")]
    full = run_experiment(c, ["esterel"], trials=6, seed=4, out=tmp_path / "full")
    run_experiment(c, ["esterel"], trials=3, seed=4, out=tmp_path / "part")
    path = tmp_path / "part" / "trials.jsonl"
    with open(path, "a") as fh:   # e.g. two runs that both appended the same chunk
        fh.write(path.read_text())
    r = run_experiment(c, ["esterel"], trials=6, seed=4, out=tmp_path / "part", resume=True)
    assert r.ran == 3 and r.outcomes == full.outcomes
    assert path.read_text() == (tmp_path / "full" / "trials.jsonl").read_text()


# ------------------------------------------------------------------------------------------------
# The lock
# ------------------------------------------------------------------------------------------------


def test_a_second_run_on_a_locked_folder_is_refused_naming_the_holder(tmp_path):
    holder = subprocess.Popen(
        [sys.executable, "-c", textwrap.dedent(f"""
            import sys, time
            from olisipo_pgm.experiment import results_lock
            with results_lock({str(tmp_path)!r}):
                print("held", flush=True)
                sys.stdin.read()
        """)], env=_env(), stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        with pytest.raises(InputError, match=rf"another run \(pid {holder.pid}\)"):
            run_experiment([bundled_config("sf3/p1")], ["esterel"], trials=2, out=tmp_path)
        assert not (tmp_path / "trials.jsonl").exists()
    finally:
        holder.communicate("")
    # Once the holder has ended, its lock is gone.
    r = run_experiment([bundled_config("sf3/p1")], ["esterel"], trials=2, out=tmp_path)
    assert r.ran == 2


def test_a_stale_lock_of_a_dead_process_is_taken_over(tmp_path):
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True,
                          text=True).stdout.strip()
    (tmp_path / LOCK_NAME).write_text(dead + "\n")
    r = run_experiment([bundled_config("sf3/p1")], ["esterel"], trials=2, out=tmp_path)
    assert r.ran == 2
    assert (tmp_path / LOCK_NAME).read_text().strip() == str(os.getpid())


def test_the_lock_nests_in_one_process_and_removes_stale_temporary_files(tmp_path):
    stale = tmp_path / ".olisipo-tmp-trials.jsonl.abc"
    stale.write_text("half a rewrite")
    with results_lock(tmp_path):
        assert not stale.exists()
        with results_lock(tmp_path):   # as the command line does around run_experiment
            pass
        r = run_experiment([bundled_config("sf3/p1")], ["esterel"], trials=1, out=tmp_path)
        assert r.ran == 1


# ------------------------------------------------------------------------------------------------
# Atomic rewrites
# ------------------------------------------------------------------------------------------------


def test_write_atomic_leaves_the_old_file_when_interrupted(tmp_path, monkeypatch):
    path = tmp_path / "settings.json"
    path.write_text('{"seed": 1}\n')

    def boom(src, dst):
        raise KeyboardInterrupt

    monkeypatch.setattr(os, "replace", boom)
    with pytest.raises(KeyboardInterrupt):
        write_atomic(path, '{"seed": 2}\n')
    assert path.read_text() == '{"seed": 1}\n'
    assert sorted(p.name for p in tmp_path.iterdir()) == ["settings.json"]


def test_an_interrupted_resume_rewrite_loses_nothing(tmp_path, monkeypatch):
    c = [bundled_config("sf3/p1")]
    run_experiment(c, ["esterel"], trials=4, seed=0, out=tmp_path)
    path = tmp_path / "trials.jsonl"
    with open(path, "a") as fh:
        fh.write('{"problem": "sf3/p1", "disp')      # a torn last line: resume rewrites the file
    before = path.read_text()
    real = os.replace

    def interrupted(src, dst):
        if Path(dst) == path:
            raise KeyboardInterrupt
        real(src, dst)

    monkeypatch.setattr(os, "replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        run_experiment(c, ["esterel"], trials=8, seed=0, out=tmp_path, resume=True)
    assert path.read_text() == before
    monkeypatch.setattr(os, "replace", real)
    r = run_experiment(c, ["esterel"], trials=8, seed=0, out=tmp_path, resume=True)
    assert r.ran == 4 and [o.trial for o in r.outcomes] == list(range(8))


# ------------------------------------------------------------------------------------------------
# Bad folders and files, through the command line
# ------------------------------------------------------------------------------------------------

ARGV = ["experiment", "sf3/p1", "--trials", "2", "--workers", "1", "--dispatchers", "esterel", "--no-plots"]


def _one_line_error(capsys, argv) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1, err
    return err


def test_out_naming_a_file_is_refused(tmp_path, capsys):
    f = tmp_path / "file"
    f.write_text("mine")
    assert "is a file" in _one_line_error(capsys, ARGV + ["--out", str(f)])
    assert f.read_text() == "mine"


def test_out_in_a_read_only_folder_is_refused(tmp_path, capsys):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    if os.access(ro, os.W_OK):   # root writes anywhere: a read-only file system instead
        ro = Path("/sys/kernel")
        if not (ro.is_dir() and _read_only(ro)):
            pytest.skip("no read-only folder available to this user")
    assert "cannot write in the results folder" in _one_line_error(capsys, ARGV + ["--out", str(ro)])


def _read_only(folder: Path) -> bool:
    probe = folder / ".olisipo-probe"
    try:
        probe.touch()
    except OSError:
        return True
    probe.unlink()
    return False


def test_trials_file_being_a_folder_is_refused(tmp_path, capsys):
    (tmp_path / "trials.jsonl").mkdir()
    err = _one_line_error(capsys, ARGV + ["--out", str(tmp_path), "--resume"])
    assert "trials.jsonl: is a folder" in err


def test_a_truncated_settings_file_on_resume_is_refused(tmp_path, capsys):
    assert main(ARGV + ["--out", str(tmp_path)]) == 0
    capsys.readouterr()
    meta = tmp_path / "settings.json"
    meta.write_text(meta.read_text()[:12])
    before = (tmp_path / "trials.jsonl").read_text()
    err = _one_line_error(capsys, ARGV + ["--out", str(tmp_path), "--resume"])
    assert "settings.json:1:" in err and "--overwrite" in err
    assert (tmp_path / "trials.jsonl").read_text() == before


# ------------------------------------------------------------------------------------------------
# Kills
# ------------------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def clean_run(tmp_path_factory):
    kr = _kill_resume()
    lines, seconds = kr.clean_run(tmp_path_factory.mktemp("clean"), 5)
    return kr, lines, seconds


@pytest.mark.slow   # kill and resume: the slow tier (issue 20)
def test_a_kill_inside_the_resume_rewrite_then_resume_gives_the_uninterrupted_result(tmp_path, clean_run):
    kr, clean, seconds = clean_run
    cmp, lost_by_kill, what = kr.kill_point(tmp_path, 5, random.Random(1), clean, seconds, in_rewrite=True)
    assert what[1] == "killed in rewrite"
    assert cmp == (0, 0, 0) and lost_by_kill == 0


@pytest.mark.slow   # kill and resume: the slow tier (issue 20)
def test_a_kill_mid_run_then_resume_gives_the_uninterrupted_result(tmp_path, clean_run):
    kr, clean, seconds = clean_run
    out = tmp_path / "out"
    env = _env()
    # Kill once some outcomes are written (not before the first chunk, not after the last).
    proc = subprocess.Popen(kr.experiment_argv(out, 5), env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    while proc.poll() is None and len(kr.file_lines(out / "trials.jsonl")) == 0:
        time.sleep(0.005)
    proc.kill()
    proc.wait()
    written = kr.file_lines(out / "trials.jsonl")
    assert 0 < len(written) < len(clean)
    kr.run_to_end(out, 5, resume=True)
    assert kr.compare(kr.file_lines(out / "trials.jsonl"), clean) == (0, 0, 0)


@pytest.mark.slow
@pytest.mark.parametrize("point", range(6))
def test_random_kill_points_then_resume_give_the_uninterrupted_result(tmp_path, clean_run, point):
    kr, clean, seconds = clean_run
    cmp, lost_by_kill, _ = kr.kill_point(tmp_path, 5, random.Random(100 + point), clean, seconds,
                                         in_rewrite=point % 3 == 2)
    assert cmp == (0, 0, 0) and lost_by_kill == 0


@pytest.mark.slow   # 9 s: two experiment processes; the lock itself is tested in the fast tier
def test_two_runs_at_once_on_one_folder_one_refuses(tmp_path, clean_run):
    kr, clean, _ = clean_run
    refused, msg = kr.concurrent_runs(tmp_path, 5)
    assert refused == 1 and "another run (pid" in msg
    assert kr.compare(kr.file_lines(tmp_path / "trials.jsonl"), clean) == (0, 0, 0)
