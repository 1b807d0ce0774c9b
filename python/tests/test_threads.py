"""Long calls release the GIL (another thread runs meanwhile) and stop on
Ctrl-C within half a second, leaving no partial file."""

import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import jamscope


def test_other_threads_run_during_a_diagram():
    counter = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            counter[0] += 1

    sim = jamscope.Sim(N=1 << 20, init="random:rho=0.4,seed=1")
    worker = threading.Thread(target=count)
    worker.start()
    time.sleep(0.05)
    before = counter[0]
    t0 = time.perf_counter()
    d = sim.diagram(30000, width=512, height=512)
    took = time.perf_counter() - t0
    during = counter[0] - before
    stop.set()
    worker.join()
    assert d.shape == (512, 512)
    # A Python loop counts ten million a second or so; with the GIL held
    # by the diagram it moves only while the call waits for the GIL
    # (measured: 0.2 million a second of the call).
    assert took > 0.05 and during / took > 5e5, (took, during)


def test_a_busy_sim_refuses_a_second_thread():
    sim = jamscope.Sim(N=1 << 20, init="random:rho=0.4,seed=1")
    errors = []

    def other():
        time.sleep(0.05)
        try:
            sim.step()
        except RuntimeError as e:
            errors.append(str(e))

    t = threading.Thread(target=other)
    t.start()
    sim.diagram(30000, width=256, height=256)
    t.join()
    assert errors and "busy in another thread" in errors[0]


CHILD = textwrap.dedent("""
    import sys, time, jamscope
    what, out = sys.argv[1], sys.argv[2]
    sim = jamscope.Sim(N=1 << 20, init="random:rho=0.4,seed=1")
    print("ready", flush=True)
    try:
        if what == "diagram":
            sim.diagram(10**7, width=256, height=256)
        elif what == "save":
            sim.save_diagram(out, steps=10**7, width=256, height=256)
        elif what == "step":
            s = jamscope.Sim(N=1 << 20, init="random:rho=0.4,seed=1", tracers=["forward"])
            s.step(10**8)
        elif what == "sweep":
            jamscope.sweep(N=200000, densities=[0.5] * 400, seeds=1)
    except KeyboardInterrupt:
        print("interrupted %.6f" % time.monotonic(), flush=True)
        sys.exit(3)
    print("finished", flush=True)
""")


@pytest.mark.parametrize("what", ["diagram", "save", "step", "sweep"])
def test_ctrl_c_stops_within_half_a_second(tmp_path, what):
    out = tmp_path / "d.png"
    env = dict(os.environ)
    p = subprocess.Popen([sys.executable, "-c", CHILD, what, str(out)], stdout=subprocess.PIPE,
                         text=True, env=env)
    assert p.stdout.readline().strip() == "ready"
    time.sleep(0.8)
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    try:
        out, _ = p.communicate(timeout=10)
    except subprocess.TimeoutExpired:
        p.kill()
        p.wait()
        pytest.fail("Ctrl-C did not stop it within 10 s")
    line = out.split()
    assert p.returncode == 3, line
    assert line[0] == "interrupted"
    assert float(line[1]) - sent < 0.5, float(line[1]) - sent
    assert list(tmp_path.iterdir()) == []  # no partial file, no temporary left


@pytest.mark.parametrize("n,steps", [(1 << 16, 40), (3 * 65536, 1000)])
def test_split_run_leaves_the_sim_where_stepping_does(tmp_path, n, steps):
    """A big averaged diagram on two threads runs the ring in two shares
    and hands the simulation the shares' last configuration: the same
    state and time as stepping it, and the same PNG as one thread."""
    two = jamscope.Sim(N=n, init="random:rho=0.4,seed=3", threads=2)
    one = jamscope.Sim(N=n, init="random:rho=0.4,seed=3", threads=1)
    two.save_diagram(tmp_path / "two.png", steps, width=256, height=32)
    one.save_diagram(tmp_path / "one.png", steps, width=256, height=32)
    ref = jamscope.Sim(N=n, init="random:rho=0.4,seed=3")
    ref.step(steps)
    assert two.t == one.t == ref.t == steps
    assert np.array_equal(two.state, ref.state) and np.array_equal(one.state, ref.state)
    assert (tmp_path / "two.png").read_bytes() == (tmp_path / "one.png").read_bytes()
    two.step(7)
    ref.step(7)
    assert np.array_equal(two.state, ref.state)
