#!/usr/bin/env python3
"""The Python package's API reference (doc/python, Sphinx autodoc from the
docstrings) builds with warnings as errors, and holds every public name
and every keyword of Sim.  Skipped (exit 77) without Sphinx.

usage: test_python_docs.py SOURCE_ROOT PYTHON_TREE
"""
import os
import subprocess
import sys
import tempfile

root, tree = sys.argv[1], sys.argv[2]
try:
    import sphinx  # noqa: F401
except ImportError:
    print("Sphinx is missing (python3-sphinx): skipped")
    sys.exit(77)
env = dict(os.environ, PYTHONPATH=os.pathsep.join([tree, os.environ.get("PYTHONPATH", "")]))
with tempfile.TemporaryDirectory() as out:
    p = subprocess.run([sys.executable, "-m", "sphinx", "-W", "-q", "-b", "html",
                        os.path.join(root, "doc", "python"), out], env=env, capture_output=True,
                       text=True)
    if p.returncode != 0:
        sys.exit(f"sphinx -W failed ({p.returncode}):\n{p.stdout}\n{p.stderr}")
    html = open(os.path.join(out, "index.html")).read()
sys.path.insert(0, tree)
import inspect  # noqa: E402

import jamscope  # noqa: E402

missing = [n for n in jamscope.__all__ if n != "__version__" and n not in html]
missing += [p for p in inspect.signature(jamscope.Sim).parameters if p not in html]
if missing:
    sys.exit(f"not in the API reference: {missing}")
print("the API reference builds without warnings and names everything")
