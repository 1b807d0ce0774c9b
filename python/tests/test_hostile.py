"""Numbers a caller should not give (issue 33): every one is refused
before it reaches C, with a message, and the interpreter lives on.  The
crashing ones run in a child interpreter, so a regression shows as a
failed test, not a dead test run."""

import os
import subprocess
import sys
import threading

import numpy as np
import pytest

import jamscope

STEPS_MAX = 1 << 60


def survives(code):
    """Runs `code` in a fresh interpreter: its exit status and output."""
    env = dict(os.environ)
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                       timeout=120)
    return p.returncode, p.stdout + p.stderr


@pytest.mark.parametrize("call", [
    "jamscope.Sim(init='0011').diagram(steps=-1)",
    "jamscope.Sim(init='0011').diagram(steps=2**64)",
    "jamscope.Sim(init='0011').diagram(steps=3, width=-1)",
    "jamscope.Sim(model='road2d', init='0011/0110').diagram(steps=-1)",
])
def test_negative_counts_do_not_kill_the_interpreter(call):
    code, out = survives("import jamscope\ntry:\n    " + call +
                         "\nexcept (ValueError, TypeError) as e:\n    print('refused', e)\n")
    assert code == 0 and "refused" in out, out


@pytest.mark.parametrize("method,args,message", [
    ("step", (-1,), "steps: -1 is not a non-negative integer"),
    ("step", (2**64,), "steps: 18446744073709551616 is too large"),
    ("step", (STEPS_MAX + 1,), "is too large (at most 1152921504606846976)"),
    ("summary", (-1,), "max_steps: -1 is not a non-negative integer"),
    ("diagram", (-1,), "steps: -1 is not a non-negative integer"),
])
def test_counts_are_checked(method, args, message):
    s = jamscope.Sim(init="0011")
    with pytest.raises(ValueError) as e:
        getattr(s, method)(*args)
    assert message in str(e.value)
    assert s.t == 0, "a refused call moved the Sim"
    s.step(5)
    assert s.t == 5 and list(s.state) == list(jamscope.Sim(init="0011", start=5).state)


@pytest.mark.parametrize("value", [2.5, 1j, "3", None])
def test_steps_must_be_integers(value):
    s = jamscope.Sim(init="0011")
    with pytest.raises(TypeError, match="steps: expected an integer"):
        s.step(value)


def test_numpy_integers_are_integers():
    s = jamscope.Sim(init="0011")
    s.step(np.int64(3))
    s.step(np.uint8(2))
    assert s.t == 5


def test_save_diagram_with_negative_steps_says_why(tmp_path):
    with pytest.raises(ValueError) as e:
        jamscope.Sim(init="0011").save_diagram(str(tmp_path / "d.png"), steps=-1)
    assert str(e.value) == "steps: -1 is not a non-negative integer"
    assert os.listdir(tmp_path) == []


def test_a_sim_never_made_says_so():
    s = jamscope.Sim.__new__(jamscope.Sim)
    for name in ("m", "t", "N", "K", "model", "state", "window", "horizon", "random"):
        with pytest.raises(RuntimeError, match="this Sim was not made"):
            getattr(s, name)
    assert "not made" in repr(s)


def test_complex_and_nan_are_refused():
    with pytest.raises(TypeError, match="densities: expected real numbers"):
        jamscope.sweep(N=10, densities=[0.5 + 1j])
    with pytest.raises(TypeError, match="densities: expected real numbers"):
        jamscope.sweep(N=10, densities=np.array([0.5 + 0j]))
    with pytest.raises(ValueError, match="densities: nan is not a number in"):
        jamscope.sweep(N=10, densities=[float("nan")])
    with pytest.raises(TypeError, match="p: expected a real number, got complex"):
        jamscope.Sim(model="nasch", init="0011", p=0.5j)
    with pytest.raises(ValueError, match="p: nan"):
        jamscope.Sim(model="nasch", init="0011", p=float("nan"))


def test_the_clis_bounds():
    with pytest.raises(ValueError, match="more than 1000000 densities"):
        jamscope.sweep(N=10, densities=np.zeros(10**6 + 1))
    with pytest.raises(ValueError, match=r"seeds: 9223372036854775808 is too large \(at most"):
        jamscope.sweep(N=10, densities=[0.5], seeds=2**63)
    with pytest.raises(ValueError, match=r"N: 4611686018427387904 is too large \(at most"):
        jamscope.sweep(N=2**62, densities=[0.5])
    with pytest.raises(ValueError, match=r"N: 4611686018427387904 is too large"):
        jamscope.Sim(N=2**62, init="random:rho=0.5,seed=1")
    with pytest.raises(ValueError, match="vmax: -1 is not a non-negative integer"):
        jamscope.Sim(model="nasch", init="0011", vmax=-1)
    with pytest.raises(ValueError, match="seed: -1 is not a non-negative integer"):
        jamscope.Sim(model="nasch", init="0011", seed=-1)
    with pytest.raises(TypeError, match="N: expected an integer, got float"):
        jamscope.sweep(N=10.5, densities=[0.5])


def test_every_exception_has_a_message():
    attempts = [
        lambda: jamscope.Sim(init="0011").step(-1),
        lambda: jamscope.Sim(init="0011", start=-1),
        lambda: jamscope.Sim(init="0011", threads=2**40),
        lambda: jamscope.sweep(N=0, densities=[0.5]),
        lambda: jamscope.sweep(N=10, densities=[0.5], steps=-3),
        lambda: jamscope.Sim(init="0011").animate("/nonexistent/x.gif", -1),
        lambda: jamscope.Sim(init="0011").diagram(3, width=0),
    ]
    for attempt in attempts:
        with pytest.raises(Exception) as e:
            attempt()
        assert str(e.value), f"{type(e.value).__name__} with no message"


def test_attributes_are_never_read_while_another_thread_steps():
    """A getter claims the Sim: while another thread steps it, the read is
    refused (RuntimeError), never a value from half a step."""
    s = jamscope.Sim(init="random:rho=0.5,seed=3", N=1 << 20, tracers=["forward"])
    seen, refused = [], 0
    done = threading.Event()

    def stepper():
        s.step(200000)  # about half a second: the reads below meet it busy
        done.set()

    t = threading.Thread(target=stepper)
    t.start()
    while not done.is_set():
        try:
            seen.append((s.t, s.m))
        except RuntimeError as e:
            assert "busy in another thread" in str(e)
            refused += 1
    t.join()
    m = s.m
    assert refused > 0
    assert all(mm == m for _, mm in seen)
    assert s.t == 200000
