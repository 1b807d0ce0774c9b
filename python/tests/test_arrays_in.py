"""init= as numpy users give it: an array of 0s and 1s (bool or integers),
shape (N,) for a ring or (K, N) for a road, the same Sim as its literal."""

import numpy as np
import pytest

import jamscope

FIG = "0011011100010"  # the paper's Fig. 1D-ex-fig (a)


@pytest.mark.parametrize("convert", [
    lambda s: np.array([int(c) for c in s]),
    lambda s: np.array([c == "1" for c in s]),
    lambda s: [int(c) for c in s],
    lambda s: np.array([int(c) for c in s], dtype=np.int8),
], ids=["int64", "bool", "list", "int8"])
def test_ring_from_an_array_is_the_literals(convert):
    arr = jamscope.Sim(init=convert(FIG))
    lit = jamscope.Sim(init=FIG)
    assert arr.N == 13 and arr.m == 6
    assert np.array_equal(arr.diagram(steps=7), lit.diagram(steps=7))


def test_state_round_trips():
    a = jamscope.Sim(N=500, init="random:rho=0.37,seed=9")
    a.step(11)
    b = jamscope.Sim(init=a.state)
    a.step(20)
    b.step(20)
    assert np.array_equal(a.state, b.state)


def test_road_from_a_2d_array():
    rows = np.array([[0, 1, 1, 0, 0], [1, 0, 0, 1, 1]], dtype=bool)
    road = jamscope.Sim(model="road2d", init=rows)
    assert (road.K, road.N) == (2, 5)
    assert road.state.tolist() == rows.astype(int).tolist()
    lit = jamscope.Sim(model="road2d", init="01100/10011")
    road.step(6)
    lit.step(6)
    assert np.array_equal(road.state, lit.state)


@pytest.mark.parametrize("bad,match", [
    (np.array([0, 2, 1]), "init: an array of 0s and 1s"),
    (np.array([0.0, 1.0]), "not float64"),
    (np.zeros((2, 2, 2), dtype=int), r"shape \(N,\) or \(K, N\), not \(2, 2, 2\)"),
    (np.array([], dtype=int), r"not \(0,\)"),
    ([[1, 0], [1]], r"init: an array of shape \(N,\) or \(K, N\)"),
    (np.array([-1, 0, 1]), "init: an array of 0s and 1s"),
])
def test_bad_arrays(bad, match):
    with pytest.raises(ValueError, match=match):
        jamscope.Sim(init=bad)


def test_n_must_agree():
    with pytest.raises(ValueError):
        jamscope.Sim(N=14, init=np.array([int(c) for c in FIG]))
