"""A Sim copied or pickled is the same run: made again from its keywords
and stepped to its t, on every lattice and model, its state and speeds
equal now and after more steps; a copy's steps never move the original;
Jupyter's picture of a Sim is a PNG of its next steps that leaves it
where it was."""

import copy
import pickle

import numpy as np
import pytest

import jamscope

CASES = [
    dict(N=64, init="random:rho=0.4,seed=1"),
    dict(N=64, init="random:rho=0.4,seed=1", tracers=["backward@3"]),
    dict(model="speedy", N=50, init="random:rho=0.3,seed=2", dual=True),
    dict(model="nasch", N=120, init="random:rho=0.3,seed=3", vmax=4, p=0.2, p0=0.6, seed=8),
    dict(model="nasch", N=40, init=np.array([1, 0, 0, 1] * 10), init_speed=np.array([2, 0, 0, 1] * 10)),
    dict(model="road2d", N=30, K=3, init="random:rho=0.3,seed=4"),
    dict(lattice="line", window=(0, 80), init="random:rho=0.45,seed=5"),
    dict(lattice="open", N=60, alpha=0.6, beta=0.4, init="random:rho=0", seed=6),
    dict(model="road2d", lattice="open", N=20, K=2, alpha=[0.9, 0.3], beta=0.7,
         init="random:rho=0", seed=2),
]


def same(a, b):
    assert a.t == b.t and (a.state == b.state).all()
    if a.random:
        assert (a.speeds == b.speeds).all()


@pytest.mark.parametrize("kw", CASES, ids=range(len(CASES)))
def test_copies_and_pickles_are_the_same_run(kw):
    sim = jamscope.Sim(**kw)
    sim.step(23)
    for twin in (copy.copy(sim), copy.deepcopy(sim), pickle.loads(pickle.dumps(sim))):
        same(twin, sim)
        before = sim.state.copy()
        twin.step(17)
        assert (sim.state == before).all() and sim.t == 23, "the copy moved the original"
    ref = pickle.loads(pickle.dumps(sim))
    sim.step(17)
    ref.step(17)
    same(ref, sim)


def test_repr_png():
    import os
    import sys
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tests"))
    from png_decode import png_pixels
    sim = jamscope.Sim(N=40, init="random:rho=0.4,seed=7")
    sim.step(5)
    data = sim._repr_png_()
    assert sim.t == 5
    path = os.path.join(os.environ.get("TMPDIR", "/tmp"), f"repr-{os.getpid()}.png")
    with open(path, "wb") as f:
        f.write(data)
    w, h, px = png_pixels(path)
    os.unlink(path)
    # The diagram of t = 5 .. 5 + 40 at the streamed diagram's scale: its
    # first row is the Sim's state now.
    d = sim.diagram(40)
    scale = w // 40
    assert (w, h) == (40 * scale, 41 * scale)
    first = [1 if px[scale // 2][x * scale + scale // 2] == (0, 0, 0) else 0 for x in range(40)]
    assert first == d[0].tolist()
