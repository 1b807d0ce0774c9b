"""One rule each: diagram() and save_diagram() size an image alike, the
speeds and observe() are one documented step apart, and a sweep's result
converts to pandas and xarray with its grid as the coordinates."""

import base64
import io
import pickle
import re
from fractions import Fraction

import numpy as np
import pytest

import jamscope


def fitted(n, frames, width, height, k=1, gap=2):
    """The documented rule, written from the docstring: the largest integer
    scale whose cells fit width x height (a missing side unbounded);
    failing scale 1, exactly the size, a missing side rounded to the
    aspect.  A road's width holds K panels and K - 1 rules of `gap`."""
    box = (width - (k - 1) * gap) // k if width else None
    fits = [s for s in (box // n if box else None, height // frames if height else None)
            if s is not None]
    s = min(fits)
    if s >= 1:
        return frames * min(s, 4096), n * min(s, 4096)
    w = box if box else max(1, int(n * height / frames + 0.5))
    h = height if height else max(1, int(frames * box / n + 0.5))
    return h, w


def png_pixels(path):
    from PIL import Image
    return np.asarray(Image.open(path).convert("L"), dtype=np.float64)


SIZES = [(50, None), (None, 40), (500, None), (None, 5000), (50, 40), (2000, 3000), (7, 9),
         (101, None), (None, 201)]


@pytest.mark.parametrize("width,height", SIZES)
def test_diagram_is_the_image_save_diagram_draws(tmp_path, width, height):
    init = "random:m=40,seed=1"
    got = jamscope.Sim(N=100, init=init).diagram(200, width, height)
    assert got.shape == fitted(100, 201, width, height)
    jamscope.Sim(N=100, init=init).save_diagram(tmp_path / "d.png", 200, width=width,
                                                height=height)
    image = png_pixels(tmp_path / "d.png")
    assert image.shape == got.shape
    # The paper style: white empty, black full, the share in between.
    assert np.max(np.abs((255 - image) / 255 - got)) <= 0.5 / 255 + 1e-12


@pytest.mark.parametrize("width,height", [(28, 6), (200, None), (None, 100), (10, 24)])
def test_road_width_is_the_images(tmp_path, width, height):
    kw = dict(model="road2d", N=24, K=3, init="random:rho=0.5,seed=3")
    got = jamscope.Sim(**kw).diagram(23, width, height)
    h, w = fitted(24, 24, width, height, k=3)
    assert got.shape == (h, 3, w)
    jamscope.Sim(**kw).save_diagram(tmp_path / "r.png", 23, width=width, height=height)
    image = png_pixels(tmp_path / "r.png")
    assert image.shape == (h, 3 * w + 2 * 2)
    for y in range(3):
        panel = image[:, y * (w + 2): y * (w + 2) + w]
        assert np.max(np.abs((255 - panel) / 255 - got[:, y, :])) <= 0.5 / 255 + 1e-12


def test_a_width_too_small_for_the_panels_names_it():
    sim = jamscope.Sim(model="road2d", N=24, K=3, init="random:rho=0.5,seed=3")
    with pytest.raises(ValueError, match="width"):
        sim.diagram(5, width=4)
    assert sim.t == 0


def nasch_reference_jumps(state, speeds, vmax):
    """The NaSch move with p = 0 written from the rule: accelerate, brake
    to the gap; the jumps of the step leaving this configuration."""
    n = len(state)
    cars = np.flatnonzero(state)
    out = {}
    for i, x in enumerate(cars):
        gap = (cars[(i + 1) % len(cars)] - x - 1) % n
        out[x] = min(speeds[x] + 1, vmax, gap)
    return out


def test_speeds_are_the_last_steps_jumps_and_moves_the_next():
    """speeds at t: the jumps into t (NaSch's state v); observe()['moves']
    at t: the jumps of the step t -> t+1, as `jamscope stats` rows count
    them.  p = 0 makes the next step known, so both are checked against
    the rule itself."""
    sim = jamscope.Sim(model="nasch", N=40, init="random:m=12,seed=5", vmax=4, p=0.0, seed=1)
    before = None
    for t in range(12):
        state, speeds, seen = sim.state.copy(), sim.speeds.copy(), sim.observe()
        jumps = nasch_reference_jumps(state, speeds, 4)
        assert seen["t"] == t and seen["moves"] == sum(jumps.values())
        if before is not None:
            assert int(speeds.sum()) == before
        before = seen["moves"]
        sim.step(1)
        assert sorted(((x + j) % 40 for x, j in jumps.items())) == list(
            np.flatnonzero(sim.state))
        for x, j in jumps.items():
            assert sim.speeds[(x + j) % 40] == j


def test_sweep_converts_with_its_grid():
    pd = pytest.importorskip("pandas")
    pytest.importorskip("xarray")
    rhos = [0.2, 0.5, 0.8]
    r = jamscope.sweep(N=40, densities=rhos, seeds=[7, 3])
    assert isinstance(r, dict) and r.grid == ("density", "seed")
    df = r.to_pandas()
    assert list(df.index.names) == ["density", "seed"] and "rho" not in df.columns
    assert len(df) == 6 and list(df.index) == [(d, s) for d in rhos for s in (7, 3)]
    ds = r.to_xarray()
    assert dict(ds.sizes) == {"density": 3, "seed": 2}
    for i, d in enumerate(rhos):
        for s in (7, 3):
            # Each point against its own ring, run here from its init.
            sim = jamscope.Sim(N=40, init=f"random:m={round(d * 40)},seed={s}")
            v = sim.summary()["velocity"]
            assert ds["velocity_exact"].sel(density=d, seed=s).item() == v
            assert ds["flow"].sel(density=d, seed=s).item() == pytest.approx(
                float(v) * round(d * 40) / 40)
    assert isinstance(df["velocity_exact"].iloc[0], Fraction)
    assert pickle.loads(pickle.dumps(r)).grid == r.grid
    assert pd is not None


def test_road_and_open_sweeps_convert():
    pytest.importorskip("xarray")
    road = jamscope.sweep(model="road2d", N=16, K=[1, 2], lane_change=["none", "left-first"],
                          densities=[0.25, 0.5], seeds=2)
    assert dict(road.to_xarray().sizes) == {"K": 2, "lane_change": 2, "density": 2, "seed": 2}
    ds = road.to_xarray()
    # The sweep's road: round(rho N) particles in each row.
    sim = jamscope.Sim(model="road2d", N=16, K=2, lane_change="left-first",
                       init="random:m=8,seed=2")
    assert ds["velocity_exact"].sel(K=2, lane_change="left-first", density=0.5,
                                    seed=2).item() == sim.summary()["velocity"]
    opened = jamscope.sweep(lattice="open", N=40, alpha=[0.2, 0.7], beta=[0.5, 1.0], seeds=2,
                            steps=200)
    x = opened.to_xarray()
    assert dict(x.sizes) == {"alpha": 2, "beta": 2, "seed": 2}
    flat = opened["current"].reshape(2, 2, 2)
    assert np.array_equal(x["current"].values, flat)


def test_repeated_coordinates_are_named():
    pytest.importorskip("xarray")
    r = jamscope.sweep(N=20, densities=[0.5, 0.5], seeds=1)
    assert len(r.to_pandas()) == 2
    with pytest.raises(ValueError, match="repeats"):
        r.to_xarray()


@pytest.mark.parametrize("fmt,tag,mime", [("gif", "img", "image/gif"),
                                          ("mp4", "video", "video/mp4")])
def test_animation_shows_itself_inline(tmp_path, fmt, tag, mime):
    path = tmp_path / f"a.{fmt}"
    anim = jamscope.Sim(N=24, init="random:m=9,seed=2").animate(
        path, 6, width=64, height=32, substeps=1, fps=6)
    assert isinstance(anim, jamscope.Animation) and anim.format == fmt
    html = anim._repr_html_()
    m = re.match(rf'<{tag} src="data:{mime};base64,([A-Za-z0-9+/=]+)"', html)
    assert m, html[:80]
    assert base64.b64decode(m.group(1)) == path.read_bytes()
    if fmt == "gif":
        from PIL import Image
        assert Image.open(io.BytesIO(base64.b64decode(m.group(1)))).n_frames >= 6


def test_frames_show_their_first(tmp_path):
    anim = jamscope.animate(str(tmp_path / "f%03d.png"), steps=3, N=24, init="random:m=9,seed=2",
                            width=64, height=32, substeps=1)
    html = anim._repr_html_()
    assert base64.b64decode(html.split("base64,")[1].split('"')[0]) == (
        tmp_path / "f000.png").read_bytes()


def test_png_level(tmp_path):
    from PIL import Image
    kw = dict(N=24, init="random:m=9,seed=2", width=64, height=32, substeps=1)
    jamscope.animate(str(tmp_path / "a%02d.png"), steps=3, **kw)
    jamscope.animate(str(tmp_path / "b%02d.png"), steps=3, png_level=9, **kw)
    for i in range(4):
        a, b = Image.open(tmp_path / f"a{i:02d}.png"), Image.open(tmp_path / f"b{i:02d}.png")
        assert a.mode == "RGB" and a.tobytes() == b.convert("RGB").tobytes()
    with pytest.raises(ValueError, match="png_level"):
        jamscope.animate(str(tmp_path / "c.gif"), steps=3, png_level=3, **kw)
    for bad in (0, 10, -1, 2.5):
        with pytest.raises((ValueError, TypeError), match="png_level"):
            jamscope.animate(str(tmp_path / "d%02d.png"), steps=3, png_level=bad, **kw)
    assert not list(tmp_path.glob("c.gif")) and not list(tmp_path.glob("d*.png"))
