"""Pattern files as init=: the CLI's --init @FILE and rle:FILE, read by the
same library call, give the Sim its literal would."""
import errno
import os
import subprocess

import numpy as np
import pytest

import jamscope

CLI = os.environ.get("JAMSCOPE_CLI", "jamscope")


def cli_print(*args):
    r = subprocess.run([CLI, "print", *map(str, args)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_rle_and_rows_files_are_their_literals(tmp_path):
    rle = tmp_path / "p.rle"
    # Written by hand from Golly's format: 3o2b2o = 1110011, then padded.
    rle.write_text("#C a hand-written pattern\nx = 9, y = 1, rule = W184\n3o2b2obo!\n")
    sim = jamscope.Sim(init=f"rle:{rle}")
    assert sim.N == 9
    assert sim.state.tolist() == [1, 1, 1, 0, 0, 1, 1, 0, 1]
    # On a ring of N sites the pattern fills 0..W-1, as --init rle: -N does.
    wide = jamscope.Sim(init=f"rle:{rle}", N=12)
    assert wide.state.tolist() == [1, 1, 1, 0, 0, 1, 1, 0, 1, 0, 0, 0]
    rows = tmp_path / "road.txt"
    rows.write_text("# two rows\n0110\n1001\n")
    road = jamscope.Sim(model="road2d", init=f"@{rows}")
    assert road.state.tolist() == [[0, 1, 1, 0], [1, 0, 0, 1]]
    # The same as the CLI's, step by step.
    wide.step(3)
    out = cli_print("--init", f"rle:{rle}", "-N", 12, "--steps", 3).splitlines()
    want = np.array([int(c) for c in out[-1].split()[0]], dtype=np.uint8)
    assert (wide.state == want).all()


def test_bad_pattern_files(tmp_path):
    with pytest.raises(FileNotFoundError) as e:
        jamscope.Sim(init=f"rle:{tmp_path / 'missing.rle'}")
    assert e.value.errno == errno.ENOENT and "cannot open" in str(e.value)
    binary = tmp_path / "b.txt"
    binary.write_bytes(b"01\x0010\n")
    with pytest.raises(ValueError, match=r"init: .*b.txt: line 1, column 3: byte 0x00"):
        jamscope.Sim(init=f"@{binary}")
    with pytest.raises(ValueError, match="is a folder"):
        jamscope.Sim(init=f"@{tmp_path}")
    with pytest.raises(ValueError, match="is a device"):
        jamscope.Sim(init="@/dev/zero")
    two = tmp_path / "two.txt"
    two.write_text("01\n10\n")
    with pytest.raises(ValueError, match="2 rows; rows are for --model road2d"):
        jamscope.Sim(init=f"@{two}")
    with pytest.raises(ValueError, match="needs a file name"):
        jamscope.Sim(init="rle:")
