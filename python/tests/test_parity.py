"""Python results equal the CLI's, byte for byte, once formatted as the CLI
formats them: print's lines, stats' CSV records and summary, sweep's CSV."""

import numpy as np
import pytest

import jamscope

RUNS = [
    dict(model="slow", init="0011011100010"),
    dict(model="speedy", init="0011011100010"),
    dict(model="slow", init="1011011100110", dual=True),
    dict(model="slow", N=97, init="random:rho=0.45,seed=3"),
    dict(model="speedy", N=64, init="random:m=20,seed=5"),
    dict(model="slow", N=50, init="jam:m=20,at=7", start=11),
]


def cli_args(kw):
    args = ["--model", kw["model"], "--init", kw["init"]]
    if "N" in kw:
        args += ["-N", kw["N"]]
    if kw.get("dual"):
        args += ["--dual"]
    if "start" in kw:
        args += ["--start", kw["start"]]
    if "K" in kw:
        args += ["-K", kw["K"]]
    if "window" in kw:
        args += ["--lattice", "line", "--window", "%d:%d" % kw["window"]]
    if "tracers" in kw:
        for t in kw["tracers"]:
            args += ["--tracer", t]
    for key in ("rows", "compete"):
        if key in kw:
            args += ["--" + key, kw[key]]
    return args


def print_lines(diagram, t0):
    lines = []
    for i, row in enumerate(diagram):
        if row.ndim == 2:  # the road: rows joined by '/'
            text = "/".join("".join(map(str, r)) for r in row)
        else:
            text = "".join(map(str, row))
        lines.append(f"{text}  t={t0 + i}")
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("kw", RUNS + [
    dict(model="road2d", N=12, K=3, init="blocked:k=1"),
    dict(model="road2d", N=30, K=4, init="random:rho=0.4,seed=2"),
    dict(model="road2d", N=30, K=4, init="random:rho=0.5,seed=3", rows="walls"),
    dict(model="road2d", N=30, K=4, init="random:rho=0.5,seed=3", compete="moving"),
    dict(model="road2d", N=30, K=4, init="random:rho=0.5,seed=3", rows="periodic",
         compete="moving"),
    dict(model="slow", init="sturmian:rho=0.4", window=(-30, 30)),
    dict(model="speedy", init="random:rho=0.3,seed=4", window=(-20, 40)),
], ids=lambda kw: kw["model"] + ":" + kw["init"] + "".join(
    ":" + kw[k] for k in ("rows", "compete") if k in kw))
def test_print(cli, kw):
    steps = 25
    extra = {"horizon": steps} if "window" in kw else {}
    window = kw.get("window")
    sim = jamscope.Sim(**{**kw, "lattice": "line"} if window else kw, **extra)
    got = print_lines(sim.diagram(steps), sim.t - steps)
    want = cli("print", *cli_args(kw), "--steps", steps).stdout
    assert got == want
    assert sim.t == kw.get("start", 0) + steps


def g(x):
    return "%.12g" % x


STATS_COLUMNS = ["t", "density", "velocity", "free", "clusters", "hole_clusters", "m",
                 "moves", "longest_cluster", "longest_hole_cluster"]


def record_line(r, tracers):
    out = [str(r["t"]), g(r["density"]), g(r["velocity"])]
    out += [str(r[c]) for c in STATS_COLUMNS[3:]]
    for k in range(tracers):
        p = "tracer_" if k == 0 else f"tracer{k + 1}_"
        v = r[p + "v"]
        out += [str(r[p + "x"]), str(r[p + "s"]), "" if v is None else g(v)]
    return ",".join(out)


@pytest.mark.parametrize("kw", [kw for kw in RUNS if "start" not in kw] + [
    dict(model="slow", N=60, init="random:m=38,seed=1", tracers=["forward@5", "backward"]),
], ids=lambda kw: kw["model"] + ":" + kw["init"])
def test_stats_and_summary(cli, kw):
    steps = 30
    csv = cli("stats", *cli_args(kw), "--steps", steps).stdout.splitlines()
    records = [line for line in csv[1:] if not line.startswith("#")]
    summary = dict(line[2:].split("=", 1) for line in csv if line.startswith("# "))
    sim = jamscope.Sim(**kw)
    first = jamscope.Sim(**kw).summary()
    got = []
    for t in range(steps + 1):
        got.append(record_line(sim.observe(), len(kw.get("tracers", []))))
        if t < steps:
            sim.step()
    assert got == records
    if "tracers" in kw:
        return  # the tracers' summary is their own (stats' tracer lines)
    assert str(first["transient"]) == summary["transient"]
    assert str(first["period"]) == summary["period"]
    v, p = first["velocity"], first["predicted_velocity"]
    assert f"{v.numerator}/{v.denominator}" == summary["final_velocity_exact"]
    assert f"{p.numerator}/{p.denominator}" == summary["predicted_velocity_exact"]
    assert g(float(v)) == summary["final_velocity"]


def test_road_stats_and_summary(cli):
    kw = dict(model="road2d", N=20, K=3, init="random:rho=0.45,seed=7")
    steps = 20
    csv = cli("stats", *cli_args(kw), "--steps", steps).stdout.splitlines()
    records = [line.split(",") for line in csv[1:] if not line.startswith("#")]
    summary = dict(line[2:].split("=", 1) for line in csv if line.startswith("# "))
    sim = jamscope.Sim(**kw)
    s = jamscope.Sim(**kw).summary()
    for t in range(steps + 1):
        r = sim.observe()
        want = records[t]
        fields = [str(r["t"]), g(r["density"]), g(r["velocity"])]
        fields += [str(r[c]) for c in STATS_COLUMNS[3:]]
        fields += [str(r["lane_left"]), str(r["lane_right"])]
        for d, v in zip(r["row_density"], r["row_velocity"]):
            fields += [g(d), g(v)]
        assert fields == want, t
        sim.step()
    assert str(s["transient"]) == summary["transient"]
    assert str(s["period"]) == summary["period"]
    v = s["velocity"]
    assert f"{v.numerator}/{v.denominator}" == summary["final_velocity_exact"]


def sweep_csv(r, tracers=False, road=False):
    lines = []
    for i in range(len(r["density"])):
        f = [g(r["density"][i]), str(r["seed"][i]), g(r["velocity"][i]), g(r["flow"][i])]
        f += ["" if r["transient"][i] < 0 else str(r["transient"][i]),
              "" if r["period"][i] < 0 else str(r["period"][i])]
        if tracers:
            fw, bw = r["tracer_forward"][i], r["tracer_backward"][i]
            f += ["" if np.isnan(fw) else g(fw), "" if np.isnan(bw) else g(bw)]
        e = r["velocity_exact"][i]
        f += [str(r["m"][i]), f"{e.numerator}/{e.denominator}"]
        if road:
            f += [str(r["K"][i]), r["lane_change"][i]]
        lines.append(",".join(f))
    return lines


@pytest.mark.parametrize("model,tracers", [("slow", False), ("speedy", False), ("slow", True)])
def test_sweep(cli, model, tracers):
    rhos = np.linspace(0.05, 0.95, 19)
    r = jamscope.sweep(model=model, N=200, densities=rhos, seeds=3, tracers=tracers)
    args = ["--tracer"] if tracers else []
    csv = cli("sweep", "--model", model, "-N", 200, "--densities", "0.05:0.95:0.05",
              "--seeds", 3, *args, "-o", "-").stdout.splitlines()
    assert sweep_csv(r, tracers=tracers) == csv[1:]
    assert len(r["density"]) == 19 * 3


def test_sweep_road(cli):
    r = jamscope.sweep(model="road2d", N=30, densities=[0.2, 0.5, 0.8], seeds=2, K=[1, 3],
                       lane_change=["left-first", "none"])
    csv = cli("sweep", "--model", "road2d", "-N", 30, "-K", "1,3", "--lane-change",
              "left-first,none", "--densities", "0.2:0.8:0.3", "--seeds", 2,
              "-o", "-").stdout.splitlines()
    assert sweep_csv(r, road=True) == csv[1:]


def test_sweep_threads_agree():
    rhos = np.linspace(0.1, 0.9, 9)
    one = jamscope.sweep(N=300, densities=rhos, seeds=2, threads=1)
    many = jamscope.sweep(N=300, densities=rhos, seeds=2, threads=4)
    for key in one:
        assert list(one[key]) == list(many[key]), key


def test_road_readings_differ():
    """The readings are different rules: row 1 moves right into row 0 only
    through walls (the paper's virtual row -1 counts in the far test), and a
    particle two rows away that moves forward blocks only the paper's."""
    def step(init, **kw):
        sim = jamscope.Sim(model="road2d", init=init, **kw)
        return "/".join("".join(map(str, r)) for r in sim.diagram(1)[-1])
    assert step("000/110") == "000/101"
    assert step("000/110", rows="walls") == "100/001"
    assert step("100/000/110") == "010/000/101"
    assert step("100/000/110", compete="moving") == "010/100/001"
    with pytest.raises(ValueError, match="compete"):
        jamscope.Sim(model="road2d", init="000/110", compete="never")
    with pytest.raises(ValueError, match="rows"):
        jamscope.Sim(model="road2d", init="000/110", rows="open")
