"""Shared fixtures: the CLI binary the Python results are held against
(JAMSCOPE_CLI, set by meson test), and a runner that asserts its exit."""

import os
import subprocess

import pytest

GOLDEN = os.path.join(os.path.dirname(__file__), "..", "..", "tests", "golden")


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("JAMSCOPE_CLI")
    if not path:
        pytest.skip("JAMSCOPE_CLI is not set (meson test sets it)")

    def run(*args, status=0, text=True):
        p = subprocess.run([path, *map(str, args)], capture_output=True, text=text,
                           timeout=300)
        assert p.returncode == status, (args, p.returncode, p.stderr)
        return p

    return run
