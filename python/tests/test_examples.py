"""The examples run as a notebook user would run them, and draw images."""

import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

EXAMPLES = os.path.join(os.path.dirname(__file__), "..", "..", "examples")


@pytest.mark.parametrize("name", ["fundamental_diagram", "tracers_over_diagram"])
def test_example(tmp_path, name):
    out = tmp_path / f"{name}.png"
    p = subprocess.run([sys.executable, os.path.join(EXAMPLES, name + ".py"), str(out)],
                       capture_output=True, text=True, timeout=300, env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    with Image.open(out) as im:
        a = np.array(im.convert("L"))
    assert a.shape[0] > 300 and a.shape[1] > 300
    # Not blank: a plot has ink and paper.
    assert (a < 64).mean() > 0.005 and (a > 192).mean() > 0.05
