"""Sim(lattice="open"): the CLI's --lattice open, state for state, and its
next step's flow in observe()."""
import os
import subprocess

import numpy as np
import pytest

import jamscope

CLI = os.environ.get("JAMSCOPE_CLI", "jamscope")


@pytest.mark.parametrize("model,extra", [("slow", {}), ("nasch", {"vmax": 3, "p": 0.2})])
def test_open_road_is_the_clis(model, extra):
    kw = dict(lattice="open", alpha=0.6, beta=0.5, N=40, init="random:rho=0.2,seed=4",
              seed=7, model=model, **extra)
    sim = jamscope.Sim(**kw)
    assert sim.lattice == "open"
    args = [CLI, "print", "--lattice", "open", "--alpha", "0.6", "--beta", "0.5", "-N", "40",
            "--init", "random:rho=0.2,seed=4", "--seed", "7", "--model", model, "-T", "60"]
    for k, v in extra.items():
        args += [f"--{k}", str(v)]
    r = subprocess.run(args, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    rows = [line.split()[0] for line in r.stdout.splitlines()]
    m = int(sim.state.sum())
    for t, row in enumerate(rows):
        if model == "nasch":  # print shows each car's speed, '.' an empty site
            assert "".join("." if c == 0 else str(v) for c, v in zip(sim.state, sim.speeds)) \
                == row, f"t={t}"
        else:
            assert "".join(map(str, sim.state)) == row, f"t={t}"
        o = sim.observe()
        assert o["m"] == m
        sim.step()
        m += o["entered"] - o["left"]
        assert int(sim.state.sum()) == m


def test_open_road_errors():
    with pytest.raises(ValueError, match="alpha: the open road needs alpha and beta"):
        jamscope.Sim(lattice="open", N=10, init="0" * 10)
    with pytest.raises(ValueError, match=r"beta: a probability in \(0, 1\]"):
        jamscope.Sim(lattice="open", N=10, init="0" * 10, alpha=0.5, beta=0)
    with pytest.raises(ValueError, match="alpha"):
        jamscope.Sim(lattice="open", N=10, init="0" * 10, alpha=float("nan"), beta=1)
    with pytest.raises(ValueError, match="alpha and beta are the open road's"):
        jamscope.Sim(N=10, init="0" * 10, alpha=0.5)
    with pytest.raises(ValueError, match="the open road runs the slow model"):
        jamscope.Sim(lattice="open", model="speedy", N=10, init="0" * 10, alpha=1, beta=1)
    # alpha = beta = 1, the slow model: exact, the road fills as 1010...
    sim = jamscope.Sim(lattice="open", N=8, init="0" * 8, alpha=1, beta=1)
    sim.step(20)
    assert sim.state.tolist() in ([1, 0] * 4, [0, 1] * 4)
    assert np.all(sim.state[:-1] + sim.state[1:] == 1)


def test_open_road_has_no_summary():
    sim = jamscope.Sim(lattice="open", N=10, init="0" * 10, alpha=0.5, beta=0.5)
    with pytest.raises(ValueError, match="the open lattice has no period"):
        sim.summary()


def test_open_sweep_is_the_clis():
    r = jamscope.sweep(lattice="open", N=80, alpha=[0.3, 0.9], beta=np.array([0.2, 0.8]),
                       steps=2000, seeds=2, model="nasch", vmax=1, p=0.25)
    assert r["alpha"].tolist() == [0.3, 0.3, 0.3, 0.3, 0.9, 0.9, 0.9, 0.9]
    assert r["beta"].tolist() == [0.2, 0.2, 0.8, 0.8] * 2
    assert r["seed"].tolist() == [1, 2] * 4
    out = subprocess.run([CLI, "sweep", "--lattice", "open", "--alpha", "0.3:0.9:0.6",
                          "--beta", "0.2:0.8:0.6", "-N", "80", "--steps", "2000", "--seeds",
                          "2", "--model", "nasch", "--vmax", "1", "--p", "0.25", "-o", "-"],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    rows = [line.split(",") for line in out.stdout.splitlines()[1:]]
    for k, row in enumerate(rows):
        mean = r["current"][2 * k:2 * k + 2].mean()
        assert float(row[3]) == pytest.approx(mean, rel=1e-11)
    with pytest.raises(ValueError, match=r"alpha: rates are in \(0, 1\]"):
        jamscope.sweep(lattice="open", N=10, alpha=[0, 1], beta=[1], steps=10)
    with pytest.raises(ValueError, match="steps"):
        jamscope.sweep(lattice="open", N=10, alpha=[1], beta=[1])


def test_zones_and_ramps_are_the_clis():
    kw = dict(lattice="open", alpha=0.7, beta=0.5, init="0" * 60, seed=6, model="nasch",
              vmax=4, p=0.1, zones=[(20, 29, 2, 0.5), (40, 44, None, 0.9)],
              ramps=[(10, 0.3), (35, 0.6)])
    sim = jamscope.Sim(**kw)
    r = subprocess.run([CLI, "print", "--lattice", "open", "--alpha", "0.7", "--beta", "0.5",
                        "--init", "0" * 60, "--seed", "6", "--model", "nasch", "--vmax", "4",
                        "--p", "0.1", "--zone", "20:29:vmax=2,p=0.5", "--zone", "40:44:p=0.9",
                        "--ramp", "10:0.3", "--ramp", "35:0.6", "-T", "80"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    for t, line in enumerate(r.stdout.splitlines()):
        row = line.split()[0]
        assert "".join("." if c == 0 else str(v) for c, v in zip(sim.state, sim.speeds)) \
            == row, f"t={t}"
        sim.step()
    with pytest.raises(ValueError, match="zones: the zone 5:70 is not on the road"):
        jamscope.Sim(lattice="open", N=20, init="0" * 20, alpha=1, beta=1, model="nasch",
                     zones=[(5, 70, 2, None)])
    with pytest.raises(ValueError, match="ramps: bottlenecks and on-ramps are the open road's"):
        jamscope.Sim(N=20, init="0" * 20, ramps=[(3, 0.5)])
    with pytest.raises(ValueError, match="zones: each a"):
        jamscope.Sim(lattice="open", N=20, init="0" * 20, alpha=1, beta=1, zones=[(1, 2)])


def test_profile_figure():
    """plot profile: the slow model's three cases, against the exact bulk
    densities of the exclusion process (p = 0: low density J = a/(1 + a),
    high density 1 - b/(1 + b)) and the coexistence line's ramp."""
    d = jamscope.plot_data("profile", N=120, seeds=2)
    lo, hi, co = (np.asarray(s["y"]) for s in d["panels"][0]["series"])
    mid = slice(30, 90)
    assert lo[mid].mean() == pytest.approx(0.3 / 1.3, abs=0.01)
    assert hi[mid].mean() == pytest.approx(1 - 0.3 / 1.3, abs=0.01)
    assert co[90:].mean() - co[:30].mean() > 0.3
    assert d["xlim"] == (0, 119) or list(d["xlim"]) == [0, 119]
