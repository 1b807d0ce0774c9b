"""The random models from Python: the same cars, speeds and numbers as the
CLI's, and the errors a user gets for parameters that do not fit."""

import csv
import io

import numpy as np
import pytest

import jamscope
from reference import nasch_step


def speed_row(state, speeds):
    return "".join(str(v) if c else "." for c, v in zip(state, speeds))


@pytest.mark.parametrize("kw", [
    dict(N=200, init="random:rho=0.2,seed=4", vmax=5, p=0.25, seed=3),
    dict(N=150, init="random:rho=0.5,seed=1", vmax=3, p=0.4, p0=0.7),
    dict(window=(-30, 60), init="random:rho=0.3,seed=2", vmax=4, p=0.1),
])
def test_print_parity(cli, kw):
    steps = 40
    args = ["--model", "nasch", "--init", kw["init"], "--vmax", kw["vmax"], "--p", kw["p"],
            "--steps", steps]
    if "N" in kw:
        args += ["-N", kw["N"]]
    if "p0" in kw:
        args += ["--p0", kw["p0"]]
    if "seed" in kw:
        args += ["--seed", kw["seed"]]
    if "window" in kw:
        args += ["--lattice", "line", "--window", "%d:%d" % kw["window"]]
    want = cli("print", *args).stdout.splitlines()
    line = dict(lattice="line", horizon=steps) if "window" in kw else {}
    sim = jamscope.Sim(model="nasch", **line, **kw)
    for t in range(steps + 1):
        assert want[t] == "%s  t=%d" % (speed_row(sim.state, sim.speeds), t)
        if t < steps:
            sim.step()


def test_rule184_is_slow():
    a = jamscope.Sim(model="slow", N=300, init="random:rho=0.4,seed=2")
    b = jamscope.Sim(model="nasch", N=300, init="random:rho=0.4,seed=2", vmax=1, p=0)
    assert np.array_equal(a.diagram(200), b.diagram(200))
    assert a.summary() == b.summary()


def test_observe_and_summary():
    sim = jamscope.Sim(model="nasch", N=1000, init="jam:m=1", vmax=5, p=0.25)
    sim.step(100)
    v = []
    for _ in range(20000):
        v.append(sim.observe()["velocity"])
        sim.step()
    # One car alone: v = V w.p. 1 - p, V - 1 w.p. p, each step afresh.
    assert abs(np.mean(v) - 4.75) < 4 * np.sqrt(0.25 * 0.75 / len(v))
    with pytest.raises(ValueError, match="no period"):
        sim.summary()
    assert jamscope.Sim(model="slow", init="0101").speeds is None


def test_sweep_parity(cli):
    kw = dict(N=500, densities=[0.1, 0.3, 0.6], seeds=3, steps=400, vmax=4, p=0.3)
    got = jamscope.sweep(model="nasch", tracers=True, **kw)
    rows = list(csv.DictReader(io.StringIO(cli(
        "sweep", "--model", "nasch", "-N", 500, "--densities", "0.1:0.6:0.25", "--seeds", 3,
        "-T", 400, "--vmax", 4, "--p", 0.3, "-o", "-").stdout)))
    rows = [r for r in rows if float(r["rho"]) in (0.1, 0.6)]
    assert len(rows) == 2
    for r in rows:
        at = got["rho"] == float(r["rho"])
        assert abs(np.mean(got["velocity"][at]) - float(r["velocity"])) < 1e-9
        assert abs(np.std(got["velocity"][at], ddof=1) / np.sqrt(3) -
                   float(r["velocity_se"])) < 1e-9
    assert got["tracer_forward"].shape == (9,) and np.all(got["tracer_backward"] < 0)


@pytest.mark.parametrize("kw, match", [
    (dict(model="nasch", vmax=0), "vmax"),
    (dict(model="nasch", p=1.5), "p:"),
    (dict(model="slow", p=0.5), "random models"),
    (dict(model="road2d", vmax=3, K=2), "vmax"),
    (dict(model="nasch", dual=True), "dual"),
])
def test_bad_parameters(kw, match):
    with pytest.raises(ValueError, match=match):
        jamscope.Sim(N=10, init="0101010101", **kw)


def test_sweep_needs_steps():
    with pytest.raises(ValueError, match="steps"):
        jamscope.sweep(model="nasch", N=100, densities=[0.2])


def test_params_and_title(cli, tmp_path):
    sim = jamscope.Sim(model="nasch", N=300, init="random:m=60,seed=1", vmax=5, p=0.25, p0=0.5)
    assert sim.random == dict(vmax=5, p=0.25, p0=0.5, seed=1, init_speed_max=False)
    assert jamscope.Sim(model="slow", init="0101").random is None
    # The CLI's figure title, read back from its PDF.
    pdf = tmp_path / "d.pdf"
    cli("diagram", "--axes", "--model", "nasch", "--vmax", 5, "--p", 0.25, "--p0", 0.5,
        "--init", "random:m=60,seed=1", "-N", 300, "--steps", 5, "-o", pdf)
    import shutil
    import subprocess
    if shutil.which("pdftotext"):
        text = subprocess.run(["pdftotext", str(pdf), "-"], capture_output=True,
                              text=True).stdout
        assert sim._default_title() in text
    assert sim._default_title() == "nasch V=5 p=0.25 p0=0.5, N = 300, m = 60, ρ = 0.2"


def test_init_speed(cli):
    kw = dict(N=100, init="random:rho=0.1,seed=3", vmax=5, p=0.2)
    sim = jamscope.Sim(model="nasch", init_speed="max", **kw)
    want = cli("print", "--model", "nasch", "--init-speed", "max", "--init", kw["init"], "-N", 100,
               "--vmax", 5, "--p", 0.2).stdout.split()[0]
    assert speed_row(sim.state, sim.speeds) == want and "5" in want
    with pytest.raises(ValueError, match="init_speed"):
        jamscope.Sim(model="nasch", init_speed="fast", **kw)


def test_init_speed_array_and_number():
    """init_speed as each site's car's speed (or one for all): the run goes
    on from those speeds, step for step NaSch's rules written here."""
    kw = dict(model="nasch", N=60, init="random:m=18,seed=5", vmax=4, p=0.3, seed=9)
    state = jamscope.Sim(**kw).state
    rng = np.random.default_rng(1)
    speeds = np.where(state > 0, rng.integers(0, 5, 60), 0)
    for given in (speeds, 2, np.int64(4)):
        sim = jamscope.Sim(init_speed=given, **kw)
        want_v = speeds if given is speeds else np.where(state > 0, int(given), 0)
        assert (sim.speeds == want_v).all()
        s, v = state.copy(), want_v.astype(np.uint8)
        for t in range(30):
            s, v = nasch_step(s, v, t, 4, 0.3, 9)
            sim.step()
            assert (sim.state == s).all() and (sim.speeds == v).all(), f"t={t + 1}"
    for bad, match in ((5, "above vmax"), (-1, "non-negative"), (speeds[:-1], "shape"),
                       (np.where(state > 0, 0, 1), "no car"), (0.5, "non-negative integer"),
                       (True, "not a bool")):
        with pytest.raises(ValueError, match=f"init_speed: .*{match}"):
            jamscope.Sim(init_speed=bad, **kw)
    with pytest.raises(ValueError, match="init_speed"):
        jamscope.Sim(N=20, init="random:rho=0.4", init_speed=0)
    # V = 1 keeps whether each car moved (the words' kernel): with
    # slow-to-start it decides the braking.
    kw1 = dict(model="nasch", N=70, init="random:m=30,seed=2", vmax=1, p=0.1, p0=0.9, seed=3)
    state = jamscope.Sim(**kw1).state
    moved = np.where(state > 0, rng.integers(0, 2, 70), 0)
    sim = jamscope.Sim(init_speed=moved, **kw1)
    s, v = state.copy(), moved.astype(np.uint8)
    for t in range(30):
        s, v = nasch_step(s, v, t, 1, 0.1, 3, p0=0.9)
        sim.step()
        assert (sim.state == s).all() and (sim.speeds == v).all(), f"V = 1, t={t + 1}"
