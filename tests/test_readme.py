"""The README's Python examples run as written, and its two commands are the ones CI runs."""

from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()


def test_readme_python_blocks_run(capsys, tmp_path, monkeypatch):
    blocks = re.findall(r"```python\n(.*?)```", README, re.S)
    assert len(blocks) >= 2
    namespace: dict = {}
    monkeypatch.chdir(tmp_path)
    monkeypatch.syspath_prepend(str(tmp_path))
    files = []
    for block in blocks:  # later blocks use the names the earlier ones define
        first = block.splitlines()[0]
        if re.fullmatch(r"# [a-z_]+\.py", first):   # a file of the reader's own, as the README names it
            files.append(tmp_path / first[2:])
            files[-1].write_text(block)
            continue
        exec(compile(block, "README.md", "exec"), namespace)
    assert [f.name for f in files] == ["my_dispatchers.py"]
    from olisipo_pgm.dispatch import DISPATCHERS

    DISPATCHERS.unregister("patient")
    assert set(namespace["r"].summaries[0].dispatchers) == {"patient", "esterel"}
    out = capsys.readouterr().out
    assert "success" in out or "failure" in out
    assert namespace["best"].found and 0.0 < namespace["best"].p_success <= 1.0


def test_readme_shows_exactly_the_commands_ci_runs():
    shell = re.findall(r"```sh\n(.*?)```", README, re.S)
    assert shell[0].strip() == 'pip install -e ".[test]" && olisipo demo'
    assert shell[1].strip().splitlines() == ["pytest", "pytest -m slow"]   # the fast tier, then the slow one
    ci = (ROOT / ".ci" / "run").read_text()
    assert 'pip install --quiet -e ".[test]"' in ci
    fast, slow = ci.index("pytest -q --durations=20\n"), ci.index("pytest -q --durations=20 -m slow\n")
    assert fast < slow


def test_the_fast_tier_leaves_out_exactly_the_slow_marker(pytestconfig):
    assert pytestconfig.getini("markers")[0].startswith("slow: the slow tier")
    opts = pytestconfig.getini("addopts")
    assert opts[opts.index("-m") + 1] == "not slow"


def test_bundled_names_in_the_readme_exist():
    from olisipo_pgm.data import is_bundled

    table = [ln for ln in README.splitlines() if ln.startswith("| `")]
    names = [n for ln in table for n in re.findall(r"`([a-z_0-9]+(?:/[a-z_0-9]+)?)`", ln.split("|")[1])]
    assert len(names) >= 8
    assert [n for n in names if not is_bundled(n)] == []
