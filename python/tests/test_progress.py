"""progress= on long calls: a callable gets (done, total) about every
20 ms and once at the end with done == total, never going back; raising in
it stops the call with that exception and leaves the Sim where it got to;
True writes one line to stderr; anything else is a TypeError."""

import numpy as np
import pytest

import jamscope


def test_sweep_progress_reaches_the_total():
    seen = []
    jamscope.sweep(model="nasch", N=2000, densities=np.linspace(0.05, 0.5, 10), seeds=2,
                   steps=1000, progress=lambda d, t: seen.append((d, t)))
    assert seen and seen[-1] == (20, 20)
    assert all(a[0] <= b[0] for a, b in zip(seen, seen[1:])) and len(set(t for _, t in seen)) == 1


def test_step_progress_and_stopping():
    sim = jamscope.Sim(model="nasch", N=100000, init="random:rho=0.2,seed=1")
    seen = []
    sim.step(2000, progress=lambda d, t: seen.append((d, t)))
    assert seen[-1] == (2000, 2000) and sim.t == 2000

    def stop(done, total):
        if done > 0:
            raise RuntimeError("enough")
    with pytest.raises(RuntimeError, match="enough"):
        sim.step(10**7, progress=stop)
    assert 2000 < sim.t < 2000 + 10**7
    t = sim.t
    ref = jamscope.Sim(model="nasch", N=100000, init="random:rho=0.2,seed=1")
    ref.step(t)
    assert (ref.state == sim.state).all(), "a stopped run is not where it says it is"


def test_progress_true_writes_a_line(capsys):
    jamscope.sweep(N=50, densities=[0.2, 0.4], seeds=2, progress=True)
    err = capsys.readouterr().err
    assert err.startswith("\rsweep:") and err.endswith("100.0% (4/4)\n")


def test_progress_must_be_callable():
    with pytest.raises(TypeError, match="progress"):
        jamscope.sweep(N=50, densities=[0.2], progress="yes")
