"""Bad input raises ValueError with the CLI's own reason; files raise
OSError; a Sim used from two threads at once is refused, not raced."""

import os

import pytest

import jamscope

# (Python keywords, CLI options, the option the CLI names)
BAD = [
    (dict(init="random:rho=1.5"), ["--init", "random:rho=1.5"], "--init"),
    (dict(init="0012"), ["--init", "0012"], "--init"),
    (dict(init="random:m=9,seed=1", N=5), ["--init", "random:m=9,seed=1", "-N", "5"], "--init"),
    (dict(init="bogus:x=1"), ["--init", "bogus:x=1"], "--init"),
    (dict(model="fast", init="0101"), ["--model", "fast", "--init", "0101"], "--model"),
    (dict(init="0101", tracers=["sideways"]), ["--init", "0101", "--tracer", "sideways"],
     "--tracer"),
    (dict(init="0101", tracers=["forward@x1"]), ["--init", "0101", "--tracer", "forward@x1"],
     "--tracer"),
]


def cli_reason(cli, args, option):
    err = cli("print", *args, status=2).stderr.strip()
    prefix = f"jamscope: {option}: "
    assert err.startswith(prefix), err
    return err[len(prefix):]


@pytest.mark.parametrize("kw,args,option", BAD, ids=[b[2] + " " + b[1][1] for b in BAD])
def test_value_errors_say_what_the_cli_says(cli, kw, args, option):
    with pytest.raises(ValueError) as e:
        jamscope.Sim(**kw)
    reason = cli_reason(cli, args, option)
    assert str(e.value).endswith(": " + reason), (str(e.value), reason)


def test_missing_init():
    with pytest.raises(ValueError, match="init: an initial configuration is required"):
        jamscope.Sim(model="slow")


def test_bad_sizes():
    with pytest.raises(ValueError, match="N: the ring needs at least one site"):
        jamscope.Sim(init="random:rho=0.5", N=0)
    with pytest.raises(ValueError, match="K: rows need model='road2d'"):
        jamscope.Sim(init="0101", K=2)
    sim = jamscope.Sim(init="0101")
    with pytest.raises(ValueError, match="width: expected a positive number"):
        sim.diagram(3, width=0)
    with pytest.raises(ValueError, match="the line needs window"):
        jamscope.Sim(init="sturmian:rho=0.4", lattice="line")


def test_past_the_horizon():
    sim = jamscope.Sim(init="sturmian:rho=0.4", lattice="line", window=(0, 9), horizon=5)
    sim.step(5)
    with pytest.raises(ValueError, match="horizon: the line was made for 5 steps"):
        sim.step()
    with pytest.raises(ValueError, match="summary: the line has no period"):
        sim.summary()


def test_os_errors(tmp_path):
    sim = jamscope.Sim(init="0011011100010")
    missing = tmp_path / "no" / "such" / "d.png"
    with pytest.raises(OSError, match="cannot create a file here: No such file or directory"):
        sim.save_diagram(missing, steps=3)
    with pytest.raises(IsADirectoryError, match="is a folder, not a file"):
        sim.save_diagram(tmp_path, steps=3, format="png")
    if os.geteuid() != 0:  # root writes anywhere
        ro = tmp_path / "ro"
        ro.mkdir()
        ro.chmod(0o500)
        with pytest.raises(PermissionError):
            sim.save_diagram(ro / "d.png", steps=3)


def test_formats_by_name(tmp_path):
    sim = jamscope.Sim(init="0101")
    with pytest.raises(ValueError, match="the name says .png, format says pdf"):
        sim.save_diagram(tmp_path / "d.png", steps=2, format="pdf")
    with pytest.raises(ValueError, match=r"save_diagram cannot write .gif files \(it writes .png, .pdf or .svg\)"):
        sim.save_diagram(tmp_path / "d.gif", steps=2)
    with pytest.raises(ValueError, match=r"animate cannot write .pdf files \(it writes .png, .gif, .mp4 or .webm\)"):
        sim.animate(tmp_path / "a.pdf", steps=2)
    with pytest.raises(ValueError, match="PNG frames are files named by a pattern with one %d"):
        sim.animate(tmp_path / "a.png", steps=2)
    assert list(tmp_path.iterdir()) == []
    # The CLI's rule, from the same C table: a name that says no format
    # gets the default, a format jamscope never writes is refused.
    with pytest.raises(ValueError, match="save_diagram cannot write .JPG files"):
        sim.save_diagram(tmp_path / "d.JPG", steps=2)
    sim.save_diagram(tmp_path / "d.dat", steps=2)
    assert (tmp_path / "d.dat").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    sim.save_diagram(tmp_path / "e.dat", steps=2, format="svg")
    assert b"<svg" in (tmp_path / "e.dat").read_bytes()[:400]
