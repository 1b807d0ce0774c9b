"""Sim.save_stats and jamscope.save_stats are `jamscope stats`: for every
kind of run (a ring and its tracers and averages, the line with tagged
particles, the random model, the road with and without braking, the open
road and its road, CSV and JSON) the file is byte for byte the CLI's for
the same options, the Sim does not move, and bad options are refused as
the CLI refuses them."""

import json

import pytest

import jamscope

CASES = [
    (dict(init="0011011100010"), [], 10, {}),
    (dict(init="random:m=30,seed=3", N=80, tracers=["forward", "backward@5"]),
     ["--tracer", "forward", "--tracer", "backward@5"], 50, dict(warmup=10)),
    (dict(model="speedy", init="random:m=20,seed=2", N=50, dual=True), ["--model", "speedy",
                                                                         "--dual"], 20, {}),
    (dict(lattice="line", window=(0, 40), init="random:rho=0.3,seed=1", tags=(8, 21)),
     ["--lattice", "line", "--window", "0:40", "--tag", "8,21"], 30, {}),
    (dict(model="nasch", vmax=3, p=0.2, p0=0.4, init="random:m=20,seed=1", N=100,
          tracers=["forward"]),
     ["--model", "nasch", "--vmax", "3", "--p", "0.2", "--p0", "0.4", "--tracer", "forward"],
     40, {}),
    (dict(model="road2d", K=3, init="random:m=12,seed=2", N=30), ["--model", "road2d", "-K", "3"],
     20, {}),
    (dict(model="road2d", K=2, p=0.3, init="random:m=12,seed=2", N=30),
     ["--model", "road2d", "-K", "2", "--p", "0.3"], 20, {}),
    (dict(lattice="open", alpha=0.3, beta=0.6, init="random:m=10,seed=1", N=50),
     ["--lattice", "open", "--alpha", "0.3", "--beta", "0.6"], 100, dict(warmup=20)),
    (dict(model="road2d", K=2, lattice="open", alpha=[0.3, 0.5], beta=0.6,
          init="random:m=10,seed=1", N=50),
     ["--model", "road2d", "-K", "2", "--lattice", "open", "--alpha", "0.3,0.5", "--beta",
      "0.6"], 60, dict(warmup=10)),
    (dict(init="random:m=300,seed=3", N=800), [], 5, dict(cycle_limit=3)),
    (dict(init="random:m=30,seed=3", N=80), [], 5, dict(cycle=False)),
]


def cli_args(kw, extra, steps, opts):
    args = ["stats", "--init", kw["init"], "--steps", steps, *extra]
    if "N" in kw:
        args += ["-N", kw["N"]]
    if "warmup" in opts:
        args += ["--warmup", opts["warmup"]]
    if "cycle_limit" in opts:
        args += ["--cycle-limit", opts["cycle_limit"]]
    if opts.get("cycle") is False:
        args += ["--no-cycle"]
    return args


@pytest.mark.parametrize("case", range(len(CASES)))
@pytest.mark.parametrize("fmt", ["csv", "json"])
def test_save_stats_is_the_cli(cli, tmp_path, case, fmt):
    kw, extra, steps, opts = CASES[case]
    want = cli(*cli_args(kw, extra, steps, opts), "--format", fmt).stdout
    sim = jamscope.Sim(**kw)
    sim.step(3)
    path = tmp_path / f"s.{fmt}"
    sim.save_stats(path, steps, **opts)
    got = path.read_text()
    assert got == want, (kw, fmt)
    assert sim.t == 3  # the table ran on its own simulations
    if fmt == "json":
        assert len(json.loads(got)["records"]) == steps + 1


def test_module_function(cli, tmp_path):
    jamscope.save_stats(tmp_path / "x.json", steps=7, init="0011011100010", warmup=2)
    want = cli("stats", "--init", "0011011100010", "--steps", 7, "--warmup", 2, "--format",
               "json").stdout
    assert (tmp_path / "x.json").read_text() == want


def test_refused_as_the_cli_refuses(tmp_path):
    sim = jamscope.Sim(init="0011011100010")
    with pytest.raises(ValueError, match="warmup: T0=9 is past the last step T=5"):
        sim.save_stats(tmp_path / "a.csv", 5, warmup=9)
    road = jamscope.Sim(model="road2d", K=2, N=10, init="random:m=4,seed=1")
    with pytest.raises(ValueError, match="time averages are for the 1D models"):
        road.save_stats(tmp_path / "b.csv", 5, warmup=1)
    with pytest.raises(ValueError):
        sim.save_stats(tmp_path / "c.png", 5)
    with pytest.raises(ValueError):
        sim.save_stats(tmp_path / "d.csv", -1)
    assert not any(tmp_path.iterdir())  # nothing half-written


# What a Sim is called comes from the library (jam_sim_title, jam_sim_label),
# as the CLI's: each picture is made in a fresh process, since cairo numbers
# its surfaces per process.
TITLED = [
    (dict(lattice="open", alpha=0.3, beta=0.6, N=50, init="random:m=10,seed=1"),
     ["--lattice", "open", "--alpha", "0.3", "--beta", "0.6", "-N", "50"], 100),
    (dict(model="road2d", K=2, N=30, init="random:m=12,seed=2", dual=True),
     ["--model", "road2d", "-K", "2", "-N", "30", "--dual"], 20),
    (dict(model="nasch", p0=0.3, N=60, init="random:m=12,seed=2"),
     ["--model", "nasch", "--p0", "0.3", "-N", "60"], 20),
]


@pytest.mark.parametrize("case", range(len(TITLED)))
def test_figure_titles_are_the_clis(cli, tmp_path, case):
    import subprocess
    import sys
    kw, args, steps = TITLED[case]
    mine = tmp_path / "py.svg"
    code = (f"import jamscope; jamscope.Sim(**{kw!r}).save_diagram({str(mine)!r}, {steps})")
    subprocess.run([sys.executable, "-c", code], check=True, timeout=120)
    theirs = tmp_path / "cli.svg"
    cli("diagram", "--init", kw["init"], "--steps", steps, "--axes", *args, "-o", theirs)
    assert mine.read_bytes() == theirs.read_bytes()


def test_labels_are_the_clis():
    sim = jamscope.Sim(model="nasch", vmax=3, p=0.2, p0=0.4, seed=7, N=50,
                       init="random:m=5,seed=1")
    assert sim._label() == "nasch V=3 p=0.2 p0=0.4 seed=7"
    assert sim._label(True) == "nasch V=3 p=0.2 p0=0.4"
    road = jamscope.Sim(model="road2d", K=2, N=10, p=0.1, init="random:m=4,seed=1")
    assert road._label(True) == "road2d p=0.1"
    assert jamscope.Sim(init="0011011100010", dual=True)._title() == \
        "slow (dual), N = 13, m = 6, ρ = 0.462"
