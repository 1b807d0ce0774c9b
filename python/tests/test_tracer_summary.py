"""summary()'s tracers: the exact speed against a brute-force search of the
joint orbit of configuration and tracer, written here from the definition
(the first repeat of (state, tracer position); speed = S over one period /
the period), and the paper's prediction (Theorem tr-th) as printed."""
from fractions import Fraction

import numpy as np
import pytest

import jamscope


def brute_force(init, spec, N=None):
    sim = jamscope.Sim(init=init, tracers=[spec], N=N)
    seen = {}
    t = 0
    while True:
        o = sim.observe()
        key = (sim.state.tobytes(), o["tracer_x"])
        if key in seen:
            t0, s0 = seen[key]
            return t0, t - t0, Fraction(o["tracer_s"] - s0, t - t0)
        seen[key] = (t, o["tracer_s"])
        sim.step(1)
        t += 1


@pytest.mark.parametrize("seed", range(1, 9))
@pytest.mark.parametrize("where", ["forward@0", "backward@3"])
def test_tracer_speed_is_the_joint_orbits(seed, where):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(8, 24))
    x = rng.integers(0, 2, n)
    x[:2] = 1  # a tracer needs two particles
    init = "".join(map(str, x))
    transient, period, speed = brute_force(init, where)
    got = jamscope.Sim(init=init, tracers=[where]).summary()["tracers"][0]
    assert got["speed"] == speed
    assert got["period"] == period and got["transient"] == transient
    m = int(x.sum())
    if where.startswith("backward"):
        assert got["predicted"] == -Fraction(max(n - m, m), m)
    else:
        assert got["predicted"] == (1 if 2 * m <= n else None)


def test_tracer_summary_without_a_period():
    sim = jamscope.Sim(init="0110111000110", tracers=["forward"])
    with pytest.raises(ValueError, match="no period within 1 steps"):
        sim.summary(max_steps=1)
    assert "tracers" not in jamscope.Sim(init="0110").summary()
