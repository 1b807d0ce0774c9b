"""examples/paper.ipynb runs (nbclient, Debian's python3-nbclient and
python3-ipykernel; skipped without them) and says what it should: the
paper's Fig. 1D-ex-fig (a) as `jamscope print` prints it, a Sim shown as
a PNG, the fundamental diagram on Theorem 1D-th's curve, and the random
model's tracers crossing near rho = 0.11 (the gallery's answer)."""

import os
import re

import pytest

NOTEBOOK = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "paper.ipynb")


def texts(cell):
    return "".join(o.get("text", "") for o in cell.get("outputs", [])
                   if o.get("output_type") == "stream")


def test_the_example_notebook_runs(cli, monkeypatch):
    import jamscope
    # The kernel is a new process: it imports the jamscope under test (the
    # build tree's, or the one pip installed), not whatever else it finds.
    here = os.path.dirname(os.path.dirname(jamscope.__file__))
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(
        [here] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]))
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    pytest.importorskip("ipykernel")
    nb = nbformat.read(NOTEBOOK, as_version=4)
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                            resources={"metadata": {"path": os.path.dirname(NOTEBOOK)}}).execute()
    code = [c for c in nb.cells if c.cell_type == "code"]
    want = [line.split()[0] for line in
            cli("print", "--init", "0011011100010", "--steps", 7).stdout.splitlines()]
    assert texts(code[1]).split() == want
    assert any("image/png" in o.get("data", {}) for o in code[2].outputs), "no picture of the Sim"
    m = re.search(r"largest \|v - min\(1, 1/rho - 1\)\| = ([0-9.]+)", texts(code[3]))
    assert m and float(m.group(1)) < 0.05, texts(code[3])
    m = re.search(r"backward faster up to rho = ([0-9.]+), forward from rho = ([0-9.]+)",
                  texts(code[4]))
    assert m and 0.06 <= float(m.group(1)) < float(m.group(2)) <= 0.14, texts(code[4])
