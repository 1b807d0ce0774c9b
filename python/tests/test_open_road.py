"""Sim(lattice="open"): the CLI's --lattice open, state for state, and its
next step's flow in observe()."""
import os
import re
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
        right = int(sim.state[20:].sum())
        sim.step()
        m += o["entered"] - o["left"]
        assert int(sim.state.sum()) == m
        # The cars that crossed the middle bond (19 -> 20): those now right
        # of it, less those there before, with the one that left.
        assert o["middle"] == int(sim.state[20:].sum()) - right + o["left"], f"t={t}"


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


def exact_current(alpha, beta, p):
    """The stationary current of the exclusion process with parallel
    update, hop probability q = 1 - p, entry alpha and exit beta q (our
    exit: the car leaves with beta once its move, made with q, passes the
    end), written from Evans, Rajewsky and Speer 1999 (J. Stat. Phys. 95)
    and de Gier and Nienhuis 1999 (Phys. Rev. E 59): maximal current
    (1 - sqrt p)/2 where both rates reach 1 - sqrt p, else
    c (q - c)/(q - c^2) for c the smaller of alpha and beta q."""
    q = 1 - p
    a, b, crit = alpha, beta * q, 1 - np.sqrt(p)
    if a >= crit and b >= crit:
        return crit / 2
    c = min(a, b)
    return c * (q - c) / (q - c * c)


def distance_to_polyline(x, y, xs, ys):
    best = np.inf
    for i in range(len(xs) - 1):
        ax, ay, bx, by = xs[i], ys[i], xs[i + 1], ys[i + 1]
        if not np.all(np.isfinite([ax, ay, bx, by])):
            continue
        dx, dy = bx - ax, by - ay
        u = np.clip(((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy), 0, 1)
        best = min(best, np.hypot(x - ax - u * dx, y - ay - u * dy))
    return best


def test_phase_figure_is_the_sweep_and_the_exact_solution():
    """plot phase: each map cell is its (alpha, beta)'s sweep (mean over the
    seeds), oriented z[i, j] at beta y[i], alpha x[j]; the exact map is the
    papers' current computed here; the residual is their difference in
    standard errors; the exact boundaries meet at (1 - sqrt p, (1 - sqrt p)/q);
    the measured boundaries lie near the exact ones."""
    p, n, seeds, steps = 0.25, 200, 2, 40000
    alphas, betas = np.round(np.arange(0.1, 1.01, 0.1), 10), np.round(
        np.arange(0.15, 1.01, 0.1), 10)
    d = jamscope.plot_data("phase", model="nasch", vmax=1, p=p, N=n, seeds=seeds, steps=steps,
                           alpha=alphas, beta=betas)
    assert d["xlabel"] == "entry rate α" and d["ylabel"] == "exit rate β"
    measured, exact, density, residual = d["maps"]
    assert measured["z"].shape == (len(betas), len(alphas))
    assert np.array_equal(measured["x"], alphas) and np.array_equal(measured["y"], betas)
    sw = jamscope.sweep(lattice="open", model="nasch", vmax=1, p=p, N=n, alpha=alphas,
                        beta=betas, seeds=seeds, steps=steps)
    cur = sw["current"].reshape(len(alphas), len(betas), seeds)
    rho = sw["bulk_density"].reshape(len(alphas), len(betas), seeds)
    se = cur.std(axis=2, ddof=1) / np.sqrt(seeds)
    for i, b in enumerate(betas):
        for j, a in enumerate(alphas):
            assert measured["z"][i, j] == pytest.approx(cur[j, i].mean(), abs=1e-12)
            assert density["z"][i, j] == pytest.approx(rho[j, i].mean(), abs=1e-12)
            assert exact["z"][i, j] == pytest.approx(exact_current(a, b, p), abs=1e-12)
            if se[j, i] > 1e-9:
                want = (cur[j, i].mean() - exact_current(a, b, p)) / se[j, i]
                assert residual["z"][i, j] == pytest.approx(want, rel=1e-6)
    assert residual["scale"] == "diverging" and residual["zlim"] == (-4.0, 4.0)
    q, crit = 1 - p, 1 - np.sqrt(p)
    lines = measured["lines"]
    assert [ln["label"] for ln in lines][0] == "exact phase boundaries"
    ex = lines[0]
    assert ex["dashed"] and ex["colour"] == 0
    # Its segments: the coexistence line alpha = beta q from the origin to
    # the corner (crit, crit / q), and from there the maximal-current
    # phase's edges up (alpha = crit) and right (beta q = crit), to beyond
    # the map.
    segments = []
    for i in range(len(ex["x"]) - 1):
        a, b = (ex["x"][i], ex["y"][i]), (ex["x"][i + 1], ex["y"][i + 1])
        if np.all(np.isfinite(a + b)):
            segments.append((a, b))
    assert len(segments) == 3
    corner = pytest.approx((crit, crit / q), abs=1e-12)
    assert segments[0] == ((0, 0), corner)
    ups = [s for s in segments[1:] if s[0] == corner]
    assert len(ups) == 2
    assert any(s[1][0] == pytest.approx(crit) and s[1][1] >= 1 for s in ups)
    assert any(s[1][1] == pytest.approx(crit / q) and s[1][0] >= 1 for s in ups)
    # Every measured boundary point within a grid step (0.1) of an exact
    # boundary: the plateau's edge lies a little inside the phases.
    pts = [(x, y) for x, y in zip(lines[1]["x"], lines[1]["y"]) if np.isfinite(x)]
    assert len(pts) > 10
    far = [(x, y) for x, y in pts if distance_to_polyline(x, y, ex["x"], ex["y"]) > 0.1]
    assert not far, far


def test_phase_figure_bad_rates():
    with pytest.raises(ValueError, match="alpha: rates are in"):
        jamscope.plot_data("phase", alpha=[0, 0.5])
    with pytest.raises(ValueError, match="beta: nan is not a number"):
        jamscope.plot_data("phase", beta=[0.5, float("nan")])
    with pytest.raises(ValueError, match="increasing"):
        jamscope.plot_data("phase", alpha=[0.5, 0.2])
    with pytest.raises(ValueError, match="the rates are the phase plot's"):
        jamscope.plot_data("profile", alpha=[0.5])
    with pytest.raises(ValueError, match="alpha: 1 to 1000 rates"):
        jamscope.plot_data("phase", alpha=np.linspace(0.001, 1, 1001))


def test_phase_plot_is_the_clis(cli, tmp_path):
    rates = "0.2:1:0.2"
    kw = dict(model="nasch", vmax=1, p=0.25, N=50, seeds=2, steps=2000,
              alpha=[0.2, 0.4, 0.6, 0.8, 1.0], beta=[0.2, 0.4, 0.6, 0.8, 1.0])
    jamscope.plot("phase", tmp_path / "py.svg", **kw)
    cli("plot", "phase", "--model", "nasch", "--vmax", 1, "--p", 0.25, "-N", 50, "--seeds", 2,
        "-T", 2000, "--alpha", rates, "--beta", rates, "-o", tmp_path / "cli.svg")
    assert svg_bytes(tmp_path / "py.svg") == svg_bytes(tmp_path / "cli.svg")


def svg_bytes(path):
    # cairo numbers its surfaces per process.
    return re.sub(rb"surface\d+", b"surface", path.read_bytes())


def test_open_road2d_is_the_clis(cli):
    """road2d on the open road: a rate a row as a list, state for state the
    CLI's, the cars conserved up to what entered and left."""
    kw = dict(model="road2d", lattice="open", N=14, K=3, init="random:rho=0.2,seed=2",
              alpha=[0.9, 0.4, 0.7], beta=[0.3, 1, 0.6], seed=5)
    sim = jamscope.Sim(**kw)
    out = cli("print", "--model", "road2d", "--lattice", "open", "-N", 14, "-K", 3, "--init",
              "random:rho=0.2,seed=2", "--alpha", "0.9,0.4,0.7", "--beta", "0.3,1,0.6",
              "--seed", 5, "-T", 40).stdout
    for t, line in enumerate(out.splitlines()):
        want = [[int(c) for c in row] for row in line.split()[0].split("/")]
        assert sim.state.astype(int).tolist() == want, f"t={t}"
        o = sim.observe()
        m = int(sim.state.sum())
        sim.step()
        assert int(sim.state.sum()) == m + o["entered"] - o["left"]
    with pytest.raises(ValueError, match="alpha: one rate for every row, or 3"):
        jamscope.Sim(**{**kw, "alpha": [0.5, 0.5]})
    with pytest.raises(ValueError, match=r"beta: rates are in \(0, 1\]"):
        jamscope.Sim(**{**kw, "beta": [0.5, 0, 0.5]})
