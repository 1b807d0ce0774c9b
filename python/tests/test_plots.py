"""jamscope.plot and plot_data: the CLI's figures through the same library
call (the same SVG, but for cairo's per-process surface numbers), and the
data checked against the paper's formulas computed here."""

import os
import re
from fractions import Fraction

import numpy as np
import pytest

import jamscope


def svg(path):
    # cairo numbers its surfaces per process: the CLI draws one a process.
    return re.sub(rb"surface\d+", b"surface", path.read_bytes())


@pytest.mark.parametrize("kind,kw,args", [
    ("fundamental", dict(N=100, seeds=2), ["-N", 100, "--seeds", 2]),
    ("tracer", dict(N=60, seeds=1), ["-N", 60, "--seeds", 1]),
    ("variational", dict(density=0.3), ["--density", 0.3]),
    ("transient", dict(N=20, seeds=1), ["-N", 20, "--seeds", 1]),
    ("fundamental", dict(model="nasch", N=100, seeds=2, steps=200, p=[0, 0.5], vmax=3),
     ["--model", "nasch", "-N", 100, "--seeds", 2, "-T", 200, "--p", "0,0.5", "--vmax", 3]),
    ("tracer", dict(model="nasch", N=100, seeds=2, steps=200, p0=0.5),
     ["--model", "nasch", "-N", 100, "--seeds", 2, "-T", 200, "--p0", 0.5]),
    ("hysteresis", dict(N=100, seeds=2, steps=200), ["-N", 100, "--seeds", 2, "-T", 200]),
], ids=["fundamental", "tracer", "variational", "transient", "nasch", "nasch-tracer",
        "hysteresis"])
def test_plots_are_the_clis(cli, tmp_path, kind, kw, args):
    style = dict(size="3x2in", title="T", font_size=6, palette="grey")
    jamscope.plot(kind, tmp_path / "py.svg", **kw, **style)
    cli("plot", kind, *args, "--size", "3x2in", "--title", "T", "--font-size", 6, "--palette",
        "grey", "-o", tmp_path / "cli.svg")
    assert svg(tmp_path / "py.svg") == svg(tmp_path / "cli.svg")


def test_fundamental_data_is_theorem_1d():
    """Each measured velocity is min(1, N/m - 1) for m = round(rho N)
    (Theorem 1D-th on a ring, computed here), the flow rho times it."""
    n = 90
    d = jamscope.plot_data("fundamental", N=n, seeds=2)
    (v, theory), (q, _) = d["panels"][0]["series"], d["panels"][1]["series"]
    assert v["kind"] == "points" and theory["kind"] == "line" and theory["dashed"]
    assert v["x"].dtype == np.float64 and len(v["x"]) == 49
    for rho, got, flow in zip(v["x"], v["y"], q["y"]):
        m = int(np.floor(rho * n + 0.5))
        want = min(Fraction(1), Fraction(n, m) - 1) if m else 0
        assert got == pytest.approx(float(want), abs=1e-12), (rho, m)
        assert flow == pytest.approx(float(want) * rho, abs=1e-12)
    assert d["xlim"] == (0.0, 1.0) and d["xlabel"] == "density ρ"


def test_transient_data_against_sims():
    """The bound is min(m, N - m); the one-cluster points are the
    transient a Sim from jam:m=M reports."""
    n = 16
    d = jamscope.plot_data("transient", N=n, seeds=1)
    found, bound, _, cluster = d["panels"][0]["series"]
    assert list(bound["x"]) == list(range(n + 1))
    assert list(bound["y"]) == [min(m, n - m) for m in range(n + 1)]
    for m, t in zip(cluster["x"], cluster["y"]):
        sim = jamscope.Sim(N=n, init=f"jam:m={int(m)}")
        assert sim.summary()["transient"] == t, m
    assert all(y >= 0 for y in found["y"])


def test_random_plot_errorbars():
    d = jamscope.plot_data("fundamental", model="nasch", N=200, seeds=3, steps=400,
                           p=[0.1, 0.3])
    velocity = d["panels"][0]["series"]
    labels = [s["label"] for s in velocity if s["kind"] == "errorbars"]
    assert labels == ["p = 0.1", "p = 0.3"]
    for s in velocity:
        if s["kind"] == "errorbars":
            assert np.all(s["lo"] <= s["y"]) and np.all(s["y"] <= s["hi"])
            assert np.all((s["y"] >= 0) & (s["y"] <= 5))


@pytest.mark.parametrize("kw,match", [
    (dict(kind="x"), "kind: unknown plot 'x'"),
    (dict(kind="variational", model="nasch"), "the random model has the fundamental"),
    (dict(kind="fundamental", p=0.3), "vmax, p, p0 and steps are the random model's"),
    (dict(kind="fundamental", N=2), "N: 2 is too small"),
    (dict(kind="fundamental", seeds=-1), "seeds: -1"),
    (dict(kind="fundamental", model="nasch", p=[0.1] * 7), "p: 1 to 6 values"),
    (dict(kind="fundamental", model="nasch", p=float("nan")), "p: "),
    (dict(kind="variational", density=1.0), "density: strictly between 0 and 1"),
    (dict(kind="fundamental", model="ring"), "model: the plots are of the slow model"),
])
def test_bad_plots(kw, match):
    with pytest.raises(ValueError, match=match):
        jamscope.plot_data(**kw)


def test_bad_figure_options(tmp_path):
    with pytest.raises(ValueError, match="size: expected WxH"):
        jamscope.plot("fundamental", tmp_path / "f.png", size="huge", N=20)
    with pytest.raises(ValueError, match="palette: unknown palette"):
        jamscope.plot("fundamental", tmp_path / "f.png", palette="pink", N=20)
    with pytest.raises(ValueError, match=r"it writes .png, .pdf or .svg"):
        jamscope.plot("fundamental", tmp_path / "f.gif", N=20)
    assert list(tmp_path.iterdir()) == []


def test_pixels_do_not_depend_on_what_came_before(cli, tmp_path):
    """cairo resolves a font the first time it is used, with that
    surface's options: a PNG drawn after a PDF in one process must still
    be the CLI's PNG, byte for byte (a fresh interpreter, vector first)."""
    import subprocess
    import sys
    script = (f"import jamscope\n"
              f"jamscope.plot('transient', {str(tmp_path / 'first.pdf')!r}, N=20)\n"
              f"jamscope.plot('transient', {str(tmp_path / 'py.png')!r}, N=20)\n"
              f"jamscope.animate({str(tmp_path / 'py.gif')!r}, steps=3, N=40, "
              f"init='random:m=10,seed=1', width=200, height=90)\n")
    subprocess.run([sys.executable, "-c", script], check=True, timeout=120)
    cli("plot", "transient", "-N", 20, "-o", tmp_path / "cli.png")
    cli("animate", "-N", 40, "--init", "random:m=10,seed=1", "--steps", 3, "--size", "200x90",
        "-o", tmp_path / "cli.gif")
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    assert (tmp_path / "py.gif").read_bytes() == (tmp_path / "cli.gif").read_bytes()


@pytest.mark.parametrize("kind,sweep", [
    ("fundamental", ["-N", 120, "--densities", "0.1:0.9:0.2", "--seeds", 2]),
    ("tracer", ["-N", 120, "--densities", "0.1:0.9:0.2", "--tracer"]),
    ("fundamental", ["--model", "nasch", "-N", 120, "--densities", "0.1:0.9:0.4", "--seeds", 2,
                     "-T", 200]),
    ("phase", ["--lattice", "open", "-N", 40, "-T", 200, "--alpha", "0.25:1:0.25", "--beta",
               "0.5:1:0.5"]),
], ids=["fundamental", "tracer", "nasch", "phase"])
def test_plot_from_csv_is_the_clis(cli, tmp_path, kind, sweep):
    cli("sweep", *sweep, "-o", tmp_path / "s.csv")
    jamscope.plot(kind, tmp_path / "py.svg", from_csv=tmp_path / "s.csv", title="T")
    cli("plot", kind, "--from", tmp_path / "s.csv", "--title", "T", "-o", tmp_path / "cli.svg")
    assert svg(tmp_path / "py.svg") == svg(tmp_path / "cli.svg")
    data = jamscope.plot_data(kind, from_csv=str(tmp_path / "s.csv"))
    if kind == "phase":
        z = data["maps"][0]["z"]
        assert z.shape == (2, 4) and np.all(z > 0)
        return
    pts = [s for s in data["panels"][0]["series"] if s["kind"] == "points"][0]
    rows = np.genfromtxt(tmp_path / "s.csv", delimiter=",", names=True)
    rhos = sorted(set(rows["rho"]))
    assert np.allclose(pts["x"], rhos)
    if kind == "fundamental":
        # Per density the mean velocity over the seeds, read here from the CSV.
        assert np.allclose(pts["y"], [rows["velocity"][rows["rho"] == r].mean() for r in rhos])


@pytest.mark.parametrize("text,match", [
    ("", "empty: not a sweep's CSV"),
    ("x,y\n", "not a sweep's CSV: no rho and velocity columns"),
    ("rho,velocity\n0.5,abc\n", "line 2: a velocity or tracer speed that is not a finite"),
    ("rho,velocity\n1.5,0.2\n", "line 2: not a row of this sweep"),
    ("rho,velocity\n" + "9" * 5000 + "\n", "line 2: not a row of a sweep's CSV"),
    ("rho,velocity\n0.5,nan\n", "line 2: a velocity or tracer speed that is not a finite"),
    ("rho,velocity\n0.5,0\x00,1\n", "line 2: not a row"),
])
def test_hostile_csv_is_named(tmp_path, text, match):
    path = tmp_path / "bad.csv"
    path.write_bytes(text.encode())
    with pytest.raises(ValueError, match=re.escape(str(path)) + ": " + re.escape(match)):
        jamscope.plot_data("fundamental", from_csv=path)
    assert not (tmp_path / "out.png").exists()
    with pytest.raises(ValueError):
        jamscope.plot("fundamental", tmp_path / "out.png", from_csv=path)
    assert not (tmp_path / "out.png").exists()


def test_csv_that_is_not_a_file(tmp_path):
    with pytest.raises(FileNotFoundError):
        jamscope.plot_data("fundamental", from_csv=tmp_path / "none.csv")
    with pytest.raises(ValueError, match="not a regular file"):
        jamscope.plot_data("fundamental", from_csv=tmp_path)
    with pytest.raises(ValueError, match="not a regular file"):
        jamscope.plot_data("fundamental", from_csv="/dev/zero")
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    with pytest.raises(ValueError, match="not a regular file"):
        jamscope.plot_data("phase", from_csv=fifo)
    with pytest.raises(ValueError, match="not with from_csv"):
        jamscope.plot_data("phase", from_csv=tmp_path / "x.csv", alpha=[0.5])
    with pytest.raises(ValueError, match="not variational"):
        jamscope.plot_data("variational", from_csv=__file__)
