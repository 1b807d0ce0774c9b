"""Files through the C sinks: the PNG's pixels are the CLI's, figures are
PDF/SVG/PNG by their names, GIFs decode to their frames, and outputs never
harm: links are written through, /dev/stdout is the redirection."""

import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

import jamscope


def pixels(path):
    with Image.open(path) as im:
        return np.array(im.convert("RGB"))


@pytest.mark.parametrize("kw,opts,cli_opts", [
    (dict(init="0011011100010"), {}, []),
    (dict(N=400, init="random:rho=0.4,seed=2"), dict(width=100, height=80),
     ["--width", 100, "--height", 80]),
    (dict(N=64, init="random:rho=0.55,seed=3"), dict(style="flow", scale=3, grid=True),
     ["--style", "flow", "--scale", 3, "--grid"]),
    (dict(model="road2d", N=40, K=3, init="random:rho=0.35,seed=2"), dict(style="flow"),
     ["--style", "flow", "--model", "road2d", "-K", 3]),
    (dict(N=80, init="random:rho=0.5,seed=4", tracers=["forward@3", "backward@40"]), {},
     ["--tracer", "forward@3", "--tracer", "backward@40"]),
], ids=["paper", "area", "flow-grid", "road", "tracers"])
def test_png_pixels_equal_the_clis(cli, tmp_path, kw, opts, cli_opts):
    steps = 60
    ours = tmp_path / "py.png"
    jamscope.Sim(**kw).save_diagram(ours, steps=steps, **opts)
    theirs = tmp_path / "cli.png"
    args = ["--init", kw["init"]] + (["-N", kw["N"]] if "N" in kw else [])
    args += [a for a in cli_opts if a not in ("--model", "road2d")]
    if kw.get("model") == "road2d":
        args += ["--model", "road2d"]
    cli("diagram", *args, "--steps", steps, "-o", theirs)
    a, b = pixels(ours), pixels(theirs)
    assert a.shape == b.shape and np.array_equal(a, b)
    with Image.open(ours) as im:
        assert im.text["Model"] == kw.get("model", "slow")
        assert im.text["T"] == str(steps)


def test_png_cells_are_the_diagram(tmp_path):
    sim = jamscope.Sim(N=77, init="random:rho=0.4,seed=5")
    cells = jamscope.Sim(N=77, init="random:rho=0.4,seed=5").diagram(50)
    sim.save_diagram(tmp_path / "d.png", steps=50, scale=1)
    grey = pixels(tmp_path / "d.png")[:, :, 0]
    assert np.array_equal(grey == 0, cells == 1)  # black particles on white
    assert sim.t == 50


@pytest.mark.parametrize("name,magic", [("f.pdf", b"%PDF-"), ("f.svg", b"<?xml"),
                                        ("f.png", b"\x89PNG")])
def test_figures(tmp_path, name, magic):
    sim = jamscope.Sim(N=60, init="random:m=38,seed=1", tracers=["forward@5", "backward"])
    sim.save_diagram(tmp_path / name, steps=40, axes=True, worldlines=True)
    data = (tmp_path / name).read_bytes()
    assert data.startswith(magic) and len(data) > 2000
    if name.endswith(".svg"):
        assert b"<svg" in data[:400]


def test_gif(tmp_path):
    path = tmp_path / "road.gif"
    jamscope.animate(path, steps=6, model="road2d", N=30, K=2, init="random:rho=0.4,seed=2",
                     width=320, height=180, substeps=2, fps=10)
    with Image.open(path) as im:
        assert im.format == "GIF" and im.size == (320, 180)
        assert im.n_frames == 6 * 2 + 1
        assert im.info["duration"] == 100


def test_gif_hold(tmp_path):
    path = tmp_path / "held.gif"
    jamscope.animate(path, steps=3, init="jam:m=5", N=20, width=200, height=80, substeps=1,
                     fps=25, hold=1.5)
    with Image.open(path) as im:
        assert im.n_frames == 4 + 1  # the hold: one more, unchanged image
        im.seek(im.n_frames - 1)
        assert im.info["duration"] == 1500


@pytest.mark.parametrize("name,magic", [("talk.mp4", b"ftyp"), ("talk.webm", b"\x1a\x45\xdf\xa3")])
def test_video(tmp_path, name, magic):
    """MP4 and WebM through the same library calls as the CLI: the
    container's magic; the frames themselves are decoded in the C suite."""
    path = tmp_path / name
    jamscope.animate(path, steps=4, init="random:rho=0.4,seed=1", N=40, width=320, height=90,
                     substeps=2, fps=30, hold=0.5)
    data = path.read_bytes()
    assert (data[4:8] if magic == b"ftyp" else data[:4]) == magic and len(data) > 1000


def test_a_link_is_written_through(tmp_path):
    target = tmp_path / "real.png"
    target.write_bytes(b"old")
    link = tmp_path / "link.png"
    link.symlink_to("real.png")
    jamscope.save_diagram(link, steps=7, init="0011011100010")
    assert link.is_symlink() and os.readlink(link) == "real.png"
    assert target.read_bytes().startswith(b"\x89PNG")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.png", "real.png"]


def test_dev_stdout_is_the_redirection(tmp_path):
    out = tmp_path / "d.png"
    code = ("import jamscope; jamscope.save_diagram('/dev/stdout', steps=7, "
            "init='0011011100010')")
    with open(out, "wb") as f:
        p = subprocess.run([sys.executable, "-c", code], stdout=f, env=dict(os.environ))
    assert p.returncode == 0
    assert out.read_bytes().startswith(b"\x89PNG")
    assert pixels(out).shape[:2] == (8 * 16, 13 * 16)  # 16 px a cell, as the CLI


def test_an_existing_files_mode_is_kept(tmp_path):
    path = tmp_path / "d.png"
    path.write_bytes(b"")
    path.chmod(0o640)
    jamscope.save_diagram(path, steps=3, init="0101")
    assert (path.stat().st_mode & 0o777) == 0o640


def test_a_line_figure_counts_the_lines_sites(tmp_path):
    sim = jamscope.Sim(model="slow", lattice="line", window=(-50, 49), init="sturmian:rho=0.4",
                       horizon=100)
    assert sim.window == (-50, 49)
    sim.save_diagram(tmp_path / "line.pdf", steps=60)
    p = subprocess.run(["pdftotext", str(tmp_path / "line.pdf"), "-"], capture_output=True,
                       text=True)
    assert p.returncode == 0
    words = p.stdout.split()
    assert "-40" in words and "40" in words  # sites of the window, not 0..99
    assert "sites -50..49 of the line" in p.stdout


@pytest.mark.parametrize("kw,args", [
    (dict(lines=4), ["--lines", 4]),
    (dict(span=200, follow="jam"), ["--span", 200, "--follow", "jam"]),
    (dict(span=120, follow="tracer", tracers=["forward@7"]),
     ["--span", 120, "--follow", "tracer", "--tracer", "forward@7"]),
], ids=["lines", "follow-jam", "follow-tracer"])
def test_animate_views_are_the_clis(cli, tmp_path, kw, args):
    """The CLI's --lines, --span and --follow as Python's keywords: the same
    GIF, byte for byte."""
    common = dict(steps=6, init="random:rho=0.3,seed=4", N=2000, substeps=1, width=480,
                  height=270)
    jamscope.animate(tmp_path / "py.gif", **common, **kw)
    cli("animate", "--init", common["init"], "-N", 2000, "--steps", 6, "--substeps", 1,
        "--size", "480x270", *args, "-o", tmp_path / "cli.gif")
    assert (tmp_path / "py.gif").read_bytes() == (tmp_path / "cli.gif").read_bytes()


def test_animate_views_refused_as_the_cli_refuses(tmp_path):
    sim = jamscope.Sim(init="random:rho=0.3,seed=4", N=200)
    with pytest.raises(ValueError, match="follow: give the sites to show with span=S"):
        sim.animate(tmp_path / "a.gif", 2, follow="jam")
    with pytest.raises(ValueError, match="follow: there is no tracer to follow"):
        sim.animate(tmp_path / "a.gif", 2, span=50, follow="tracer")
    with pytest.raises(ValueError, match="view: lines, span and follow are the strip's"):
        sim.animate(tmp_path / "a.gif", 2, view="ring", lines=2)
    with pytest.raises(ValueError, match="lines: 65 is too large"):
        sim.animate(tmp_path / "a.gif", 2, lines=65)
    assert list(tmp_path.iterdir()) == []


def test_animate_png_frames_are_the_clis(cli, tmp_path):
    """A name with %d: one PNG an image, the CLI's files byte for byte
    (the same animation writer), the hold refused as the CLI refuses."""
    (tmp_path / "py").mkdir()
    (tmp_path / "cli").mkdir()
    common = dict(init="random:m=20,seed=3", N=60)
    jamscope.animate(tmp_path / "py" / "%03d.png", steps=5, substeps=2, width=160, height=90,
                     **common)
    cli("animate", "--init", common["init"], "-N", 60, "--steps", 5, "--substeps", 2,
        "--size", "160x90", "-o", tmp_path / "cli" / "%03d.png")
    names = sorted(p.name for p in (tmp_path / "py").iterdir())
    assert names == [f"{i:03d}.png" for i in range(5 * 2 + 1)]
    assert names == sorted(p.name for p in (tmp_path / "cli").iterdir())
    for name in names:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    with Image.open(tmp_path / "py" / "000.png") as im:
        assert im.size == (160, 90)
    with pytest.raises(ValueError, match="hold: a pause is a GIF's"):
        jamscope.animate(tmp_path / "py" / "x%d.png", steps=2, hold=1, **common)
    with pytest.raises(OSError, match="nowhere/000.png: cannot create a file here"):
        jamscope.animate(tmp_path / "nowhere" / "%03d.png", steps=2, **common)
    assert not list((tmp_path / "py").glob("x*"))


@pytest.mark.parametrize("name", ["held.gif", "held.mp4"])
def test_animate_hold_is_the_clis(cli, tmp_path, name):
    common = dict(init="random:m=20,seed=3", N=60)
    jamscope.animate(tmp_path / ("py-" + name), steps=4, fps=30, hold=1.5, width=160,
                     height=90, **common)
    cli("animate", "--init", common["init"], "-N", 60, "--steps", 4, "--fps", 30, "--hold",
        1.5, "--size", "160x90", "-o", tmp_path / ("cli-" + name))
    assert (tmp_path / ("py-" + name)).read_bytes() == (tmp_path / ("cli-" + name)).read_bytes()
