"""Properties over the public API on random inputs (Hypothesis, Debian's
python3-hypothesis; skipped without it), against the tests' own models
(reference.py): rule 184 and its dual on random rings, NaSch's four rules
step by step with the documented generator, and random values for the
counts and sizes: a ValueError or TypeError naming the argument, or the
documented result, never a crash, a hang or a wrong t."""

import numpy as np
import pytest

import jamscope
from reference import nasch_step, rule184, rule184_dual

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import given, settings, strategies as st  # noqa: E402

FAST = settings(max_examples=120, deadline=None, derandomize=True)

rings = st.integers(1, 150).flatmap(
    lambda n: st.lists(st.booleans(), min_size=n, max_size=n))


@FAST
@given(bits=rings, steps=st.lists(st.integers(0, 40), min_size=1, max_size=4))
def test_slow_model_is_rule_184(bits, steps):
    x = np.array(bits, dtype=np.uint8)
    sim = jamscope.Sim(init=x)
    t = 0
    for k in steps:
        sim.step(k)
        for _ in range(k):
            x = rule184(x)
        t += k
        assert sim.t == t and (sim.state == x).all()


@FAST
@given(bits=rings, steps=st.integers(0, 40))
def test_dual_is_the_holes_rule(bits, steps):
    x = np.array(bits, dtype=np.uint8)
    sim = jamscope.Sim(init=x, dual=True)
    for _ in range(steps):
        x = rule184_dual(x)
    sim.step(steps)
    assert (sim.state == x).all()


@settings(max_examples=60, deadline=None, derandomize=True)
@given(bits=st.integers(2, 90).flatmap(
           lambda n: st.lists(st.booleans(), min_size=n, max_size=n)),
       vmax=st.integers(1, 8), p=st.sampled_from([0, 0.125, 0.25, 0.5, 0.9, 1]),
       p0=st.one_of(st.none(), st.sampled_from([0, 0.5, 1])), seed=st.integers(0, 2**64 - 1),
       steps=st.integers(0, 15))
def test_nasch_is_its_four_rules(bits, vmax, p, p0, seed, steps):
    x = np.array(bits, dtype=np.uint8)
    kw = dict(model="nasch", init=x, vmax=vmax, p=p, seed=seed)
    if p0 is not None:
        kw["p0"] = p0
    sim = jamscope.Sim(**kw)
    v = np.zeros(len(x), np.uint8)
    for t in range(steps):
        x, v = nasch_step(x, v, t, vmax, p, seed, p0)
        sim.step()
        assert (sim.state == x).all() and (sim.speeds == v).all(), t


values = st.one_of(st.integers(-2**70, 2**70), st.floats(allow_nan=True, allow_infinity=True),
                   st.none(), st.booleans(), st.text(max_size=5),
                   st.integers(-5, 5).map(np.int64), st.integers(0, 10).map(np.uint8))
# Sizes: small ones that run, and ones far past this machine (refused by
# the memory check before anything is allocated), never the middle ones
# that would legitimately run for minutes.
sizes = st.one_of(st.integers(-5, 300), st.integers(2**40, 2**70),
                  st.floats(allow_nan=True, allow_infinity=True), st.none(), st.booleans(),
                  st.text(max_size=5), st.integers(-5, 300).map(np.int64))


@settings(max_examples=300, deadline=None, derandomize=True)
@given(value=values)
def test_step_takes_a_count_or_names_it(value):
    sim = jamscope.Sim(N=40, init="random:rho=0.4,seed=1")
    sim.step(3)
    state = sim.state
    try:
        sim.step(value)
    except (ValueError, TypeError) as e:
        assert "steps" in str(e) or "integer" in str(e), e
        assert sim.t == 3 and (sim.state == state).all(), "a refused call moved the Sim"
        return
    # Accepted: a whole count (a bool is Python's 0 or 1), never a float.
    assert not isinstance(value, (float, str)) and value is not None
    assert int(value) >= 0 and sim.t == 3 + int(value)


@settings(max_examples=200, deadline=None, derandomize=True)
@given(n=sizes, k=sizes)
def test_sizes_take_a_size_or_name_it(n, k):
    try:
        sim = jamscope.Sim(model="road2d", N=n, K=k, init="random:rho=0.3,seed=2")
    except (ValueError, TypeError, MemoryError) as e:
        assert any(w in str(e) for w in ("N", "K", "integer", "memory", "init", "sites")), e
        return
    assert sim.N == int(n) and sim.K == int(k)


@settings(max_examples=200, deadline=None, derandomize=True)
@given(steps=sizes, width=sizes)
def test_diagram_takes_sizes_or_names_them(steps, width):
    sim = jamscope.Sim(N=30, init="random:rho=0.4,seed=3")
    try:
        d = sim.diagram(steps, width=width)
    except (ValueError, TypeError, MemoryError) as e:
        assert any(w in str(e) for w in ("steps", "width", "integer", "large")), e
        assert sim.t == 0
        return
    assert sim.t == int(steps)
    assert d.shape[0] == int(steps) + 1 or width is not None
