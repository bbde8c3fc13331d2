"""Execute every notebook in notebooks/ headless; a failing cell fails the test.

The notebooks name the ``python3`` kernel; it must be the interpreter running the tests (the
virtualenv's), so the kernel is started with ``sys.executable`` whatever kernelspec is installed.
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

NOTEBOOKS = sorted((Path(__file__).resolve().parent.parent / "notebooks").glob("*.ipynb"))


def test_there_is_a_notebook():
    assert any(p.name == "plan_dbn.ipynb" for p in NOTEBOOKS)


@pytest.mark.slow
@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_executes(path, monkeypatch):
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    from jupyter_client.kernelspec import KernelSpec, KernelSpecManager

    nb = nbformat.read(path, as_version=4)
    assert nb.metadata.get("kernelspec", {}).get("name") == "python3"

    # Run the kernel with this interpreter, whatever "python3" resolves to elsewhere.
    spec = KernelSpec(argv=[sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
                      display_name="Python 3", language="python", name="python3")

    class _Specs(KernelSpecManager):
        def get_kernel_spec(self, kernel_name):
            return spec

    monkeypatch.setenv("MPLBACKEND", "Agg")
    client = nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                                     resources={"metadata": {"path": str(path.parent)}},
                                     kernel_manager_class=_manager_class(_Specs))
    client.execute()
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
              if o.get("output_type") == "error"]
    assert not errors


def _manager_class(specs_class):
    from jupyter_client.manager import AsyncKernelManager

    class _Manager(AsyncKernelManager):
        def _kernel_spec_manager_default(self):
            return specs_class(parent=self)

    return _Manager
