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
