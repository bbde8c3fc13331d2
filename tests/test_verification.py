"""The quick three-way cross-check of verification/ runs as part of the suite."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import pytest

VERIFICATION = Path(__file__).resolve().parents[1] / "verification"


def _load(name: str):
    spec = importlib.util.spec_from_file_location(name, VERIFICATION / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.slow
def test_cross_check_quick_finds_no_disagreement(capsys):
    status = _load("cross_check").main(["--quick"])
    out = capsys.readouterr().out
    assert "no disagreement above 1e-9" in out
    assert status == 0
    # Every bundled configuration took part.
    for name in [f"sf3/p{k}" for k in range(1, 11)] + [f"af3/p{k}" for k in range(1, 9)]:
        assert f"\n{name} " in out
