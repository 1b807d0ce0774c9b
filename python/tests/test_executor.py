"""jamscope.sweep(executor=...): the grid in parts on an executor's
workers gives the in-process sweep's arrays, bit for bit: on a pool of two
worker processes (concurrent.futures), and on a local Dask cluster of two
worker processes (Debian's python3-distributed; skipped without it), for
the exact ring, the road's variants, the random model with tracers and
the open road's (alpha, beta) grid."""

import concurrent.futures as cf
import multiprocessing

import numpy as np
import pytest

import jamscope

SWEEPS = [
    dict(N=60, densities=np.linspace(0.05, 0.95, 19), seeds=3, tracers=True),
    dict(model="road2d", N=24, densities=np.linspace(0.1, 0.9, 9), seeds=2, K=[1, 2],
         lane_change=["left-first", "none"]),
    dict(model="nasch", N=200, densities=np.linspace(0.05, 0.6, 12), seeds=3, steps=300,
         vmax=4, p=0.2, tracers=True),
    dict(model="nasch", lattice="open", N=80, alpha=np.linspace(0.1, 1, 7),
         beta=[0.2, 0.5, 0.9], seeds=2, steps=800, vmax=1, p=0.25),
]


def same(a, b):
    assert a.keys() == b.keys()
    for k in a:
        x, y = a[k], b[k]
        assert type(x) is type(y), k
        if isinstance(x, np.ndarray) and x.dtype != object:
            assert x.dtype == y.dtype and x.shape == y.shape and x.tobytes() == y.tobytes(), k
        else:
            assert list(x) == list(y), k


@pytest.mark.parametrize("kw", SWEEPS, ids=["ring", "road", "nasch", "open"])
def test_process_pool(kw):
    # Workers from a fork server, not forks of this process: earlier tests
    # leave sweeps' detached worker threads running here (a stopped sweep's
    # points finish on their own), and a fork taken while one of them holds
    # an allocator lock never gets it (seen under AddressSanitizer: the
    # suite hung here for 20 minutes).  Python 3.14 makes this the default.
    with cf.ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("forkserver")) as ex:
        same(jamscope.sweep(**kw), jamscope.sweep(executor=ex, **kw))


def test_dask_cluster():
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        for kw in SWEEPS:
            same(jamscope.sweep(**kw), jamscope.sweep(executor=client, **kw))


def test_errors_are_the_sweeps():
    with cf.ThreadPoolExecutor(2) as ex:
        with pytest.raises(ValueError, match="densities"):
            jamscope.sweep(N=10, executor=ex)
        with pytest.raises(ValueError, match="densities"):
            jamscope.sweep(N=10, densities=[0.5, 2], executor=ex)


def test_seed_lists():
    """seeds as a sequence: each point once a seed, in the order given, the
    same numbers as the count's seeds (1..S) where they meet; on an
    executor too."""
    kw = dict(model="nasch", N=120, densities=[0.1, 0.3, 0.5], steps=300, vmax=3, p=0.3)
    count = jamscope.sweep(seeds=4, **kw)
    listed = jamscope.sweep(seeds=[4, 2], **kw)
    assert list(listed["seed"]) == [4, 2] * 3
    for k in ("velocity", "flow", "velocity_se"):
        assert (listed[k][0::2] == count[k][3::4]).all() and (listed[k][1::2] == count[k][1::4]).all()
    far = jamscope.sweep(seeds=range(2**62, 2**62 + 2), **kw)
    assert list(far["seed"]) == [2**62, 2**62 + 1] * 3
    with cf.ThreadPoolExecutor(2) as ex:
        same(listed, jamscope.sweep(seeds=[4, 2], executor=ex, **kw))
    for bad in ([-1], [], [1.5], ["x"], [2**63]):
        with pytest.raises(ValueError, match="seeds"):
            jamscope.sweep(seeds=bad, **kw)
