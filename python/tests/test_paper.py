"""The paper's Fig. 1D-ex-fig and 1D-ex-fig-speedy as arrays (the golden
files are the figures transcribed from the paper), and the slow model on
random rings against an independent numpy rule-184 reference."""

import os
from fractions import Fraction

import numpy as np
import pytest

import jamscope
from conftest import GOLDEN

FIGURES = [("slow", "0011011100010", "fig-1d-ex-a"),
           ("slow", "1011011100110", "fig-1d-ex-b"),
           ("speedy", "0011011100010", "fig-1d-ex-speedy-a"),
           ("speedy", "1011011100110", "fig-1d-ex-speedy-b")]


def golden_rows(name):
    with open(os.path.join(GOLDEN, name + ".txt")) as f:
        return np.array([[int(c) for c in line.split()[0]] for line in f], dtype=np.uint8)


@pytest.mark.parametrize("model,init,name", FIGURES)
def test_figure_rows(model, init, name):
    sim = jamscope.Sim(model=model, init=init)
    d = sim.diagram(steps=7)
    assert d.dtype == np.uint8 and d.shape == (8, 13)
    assert np.array_equal(d, golden_rows(name))
    assert np.array_equal(sim.state, d[-1])


def rule184(x):
    """The slow model from its definition: a particle moves one site on
    when the site ahead is empty."""
    ahead = np.roll(x, -1)
    behind = np.roll(x, 1)
    stay = x & ahead
    arrive = behind & (1 - x)
    return (stay | arrive).astype(np.uint8)


@pytest.mark.parametrize("n,seed", [(1, 1), (63, 2), (64, 3), (65, 4), (200, 5), (1000, 6)])
def test_slow_against_rule184(n, seed):
    rng = np.random.default_rng(seed)
    rho = rng.uniform(0.1, 0.9)
    sim = jamscope.Sim(model="slow", N=n, init=f"random:rho={rho:.3f},seed={seed}")
    x = sim.state
    d = sim.diagram(steps=300)
    for t in range(301):
        assert np.array_equal(d[t], x), t
        x = rule184(x)


def exact_area(cells, height, width):
    """Pixel (i, j)'s exact share of occupied cell area, in Fractions."""
    rows, cols = cells.shape
    out = np.empty((height, width), dtype=object)
    for i in range(height):
        r0, r1 = Fraction(i * rows, height), Fraction((i + 1) * rows, height)
        for j in range(width):
            c0, c1 = Fraction(j * cols, width), Fraction((j + 1) * cols, width)
            total = Fraction(0)
            for r in range(int(r0), min(rows, int(np.ceil(r1)))):
                h = min(r1, r + 1) - max(r0, r)
                for c in range(int(c0), min(cols, int(np.ceil(c1)))):
                    w = min(c1, c + 1) - max(c0, c)
                    total += h * w * int(cells[r, c])
            out[i, j] = total / ((r1 - r0) * (c1 - c0))
    return out


@pytest.mark.parametrize("n,steps,w,h", [(30, 29, 7, 11), (17, 40, 5, 3), (12, 9, 24, 20),
                                         (50, 99, 50, 100)])
def test_densities_are_exact_area_averages(n, steps, w, h):
    init = "random:rho=0.4,seed=9"
    cells = jamscope.Sim(N=n, init=init).diagram(steps)
    got = jamscope.Sim(N=n, init=init).diagram(steps, width=w, height=h)
    assert got.shape == (h, w) and got.dtype == np.float64
    want = exact_area(cells, h, w)
    for i in range(h):
        for j in range(w):
            assert got[i, j] == float(want[i, j]), (i, j)


def test_road_densities_per_row():
    kw = dict(model="road2d", N=24, K=3, init="random:rho=0.5,seed=3")
    cells = jamscope.Sim(**kw).diagram(23)
    assert cells.shape == (24, 3, 24)
    # width is the image's, as save_diagram's: 3 panels of 8 and 2 rules
    # of JAM_PANEL_GAP = 2 pixels between them.
    got = jamscope.Sim(**kw).diagram(23, width=3 * 8 + 2 * 2, height=6)
    assert got.shape == (6, 3, 8)
    for y in range(3):
        want = exact_area(cells[:, y, :], 6, 8)
        assert np.array_equal(got[:, y, :], want.astype(float))


def test_summary_fractions():
    s = jamscope.Sim(model="slow", init="0011011100010").summary()
    assert s["transient"] == 5 and s["period"] == 13
    assert s["velocity"] == Fraction(1) and s["predicted_velocity"] == Fraction(1)
    road = jamscope.Sim(model="road2d", N=12, K=3, init="blocked:k=1").summary()
    assert road["velocity"] == Fraction(1, 3) and road["period"] == 2


@pytest.mark.parametrize("n,steps,w,h", [(2000, 99, 4, 5), (2048, 63, 8, 8), (4000, 39, 8, 4)])
def test_wide_columns_are_exact_block_means(n, steps, w, h):
    """Columns of hundreds of sites (counted a word at a time, with partial
    edge words where a column starts inside one) against block means of the
    rule-184 reference."""
    sim = jamscope.Sim(model="slow", N=n, init="random:rho=0.43,seed=4")
    x = sim.state
    cells = np.empty((steps + 1, n), dtype=np.int64)
    for t in range(steps + 1):
        cells[t] = x
        x = rule184(x)
    got = sim.diagram(steps, width=w, height=h)
    blocks = cells.reshape(h, (steps + 1) // h, w, n // w).sum(axis=(1, 3))
    want = blocks / ((steps + 1) // h * (n // w))
    assert np.array_equal(got, want)
