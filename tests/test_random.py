#!/usr/bin/env python3
"""The random models through the commands, as users run them.

- V = 1, p = 0 is rule 184: print, stats, sweep and the diagram's pixels
  are those of --model slow (the model's own kernel runs, not the slow one).
- The same command gives the same bytes; --seed changes the dynamics and
  not the initial configuration; a window of the line is the same cars
  whatever the window round it; the threads change nothing.
- The stationary state against the literature's exact results: V = 1
  (Schreckenberg, Schadschneider, Nagel and Ito 1995), p = 0 (v = min(V,
  1/rho - 1)), one car (v = V - p), p = 1 (v = 0); each within 4 standard
  errors (batch means) of the exact value.
- sweep's and plot's outputs: their rows and columns, and pixels decoded.

usage: test_random.py JAMSCOPE
"""
import csv
import io
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_decode import png_pixels  # noqa: E402

JAM = sys.argv[1]
failures = []


def run(*args, code=0):
    p = subprocess.run([JAM, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       stdin=subprocess.DEVNULL)
    if p.returncode != code:
        failures.append(f"jamscope {' '.join(args)}: exit {p.returncode}, expected {code}: "
                        f"{p.stderr.decode()[-300:]}")
    if code:
        lines = p.stderr.decode().splitlines()
        if len(lines) != 1 or not lines[0].startswith("jamscope: "):
            failures.append(f"jamscope {' '.join(args)}: stderr not one line: {lines}")
    return p.stdout


def expect(cond, what):
    if not cond:
        failures.append(what)


def summary(text):
    return dict(line[2:].split("=", 1) for line in text.decode().splitlines()
                if line.startswith("# ") and "=" in line)


RULE184 = ["--model", "nasch", "--vmax", "1", "--p", "0"]


def test_rule184(tmp):
    cases = [
        ["print", "--init", "random:rho=0.45,seed=3", "-N", "150", "-T", "200"],
        ["print", "--init", "0011011100010", "-T", "12", "--tracer", "backward@4"],
        ["print", "--lattice", "line", "--window", "-20:40", "--init", "random:rho=0.6",
         "-T", "30"],
        ["print", "--init", "random:rho=0.3,seed=9", "-N", "70", "-T", "20", "-o", "-",
         "--format", "rle"],
        ["stats", "--init", "random:rho=0.45,seed=3", "-N", "300", "-T", "400",
         "--tracer", "forward", "--tracer", "backward@7"],
        ["stats", "--lattice", "line", "--window", "0:99", "--init", "random:rho=0.3",
         "-T", "50"],
        ["sweep", "-N", "200", "--densities", "0.1:0.9:0.1", "--seeds", "3", "--tracer",
         "-o", "-"],
    ]
    def body(out):  # an RLE's comment line records the command
        return b"\n".join(l for l in out.split(b"\n") if not l.startswith(b"#C"))

    for c in cases:
        slow = body(run(*c))
        same = body(run(*c, *RULE184))
        expect(slow and slow == same, f"V=1 p=0 differs from slow: {' '.join(c)}")
    # With --p0 0 too, and the diagram's pixels (its metadata names the model).
    a, b = os.path.join(tmp, "slow.png"), os.path.join(tmp, "nasch.png")
    base = ["diagram", "--init", "random:rho=0.4,seed=5", "-N", "500", "-T", "300"]
    run(*base, "-o", a)
    run(*base, *RULE184, "--p0", "0", "-o", b)
    expect(png_pixels(a) == png_pixels(b), "V=1 p=0 diagram pixels differ from slow's")


def test_determinism():
    cmd = ["print", "--model", "nasch", "--init", "random:rho=0.2,seed=4", "-N", "300",
           "-T", "100"]
    one, two = run(*cmd), run(*cmd)
    expect(one == two, "the same command gave other bytes")
    other = run(*cmd, "--seed", "2")
    expect(one != other, "--seed 2 changed nothing")
    expect(one.splitlines()[0] == other.splitlines()[0],
           "--seed changed the initial configuration")
    # V > 1 prints speeds, '.' for an empty site.
    first = one.splitlines()[1].split()[0].decode()
    expect(set(first) <= set(".012345") and "." in first and "1" in first,
           f"speeds row {first[:40]}")
    # A window of the line: the same cars whatever the window round it.
    small = run("print", "--model", "nasch", "--lattice", "line", "--window", "0:99",
                "--init", "random:rho=0.3,seed=2", "-T", "40")
    big = run("print", "--model", "nasch", "--lattice", "line", "--window", "-300:400",
              "--init", "random:rho=0.3,seed=2", "-T", "40")
    for s, b in zip(small.splitlines(), big.splitlines()):
        expect(s.split()[0] == b.split()[0][300:400], "line windows disagree")
    # Threads: a random sweep is the same on one thread and on two.
    sw = ["sweep", "--model", "nasch", "-N", "500", "--densities", "0.1:0.5:0.2",
          "--seeds", "3", "-T", "300", "--tracer", "-o", "-"]
    expect(run(*sw, "--threads", "1") == run(*sw, "--threads", "2"),
           "the random sweep depends on the threads")


def exact_v1(rho, p):
    return (1 - math.sqrt(1 - 4 * (1 - p) * rho * (1 - rho))) / 2 / rho


def test_literature():
    cases = [  # (V, p, init, N, T, exact)
        (1, 0.25, "random:m=6000,seed=2", 20000, 16000, exact_v1(0.3, 0.25)),
        (1, 0.5, "random:m=14000,seed=3", 20000, 16000, exact_v1(0.7, 0.5)),
        (1, 0.1, "random:m=10000,seed=4", 20000, 16000, exact_v1(0.5, 0.1)),
        (5, 0.25, "jam:m=1", 1000, 40000, 4.75),
        (3, 0.6, "jam:m=1", 1000, 40000, 2.4),
        (5, 0, "random:m=1500,seed=5", 5000, 4000, 5000 / 1500 - 1),
        (5, 0, "random:m=400,seed=5", 5000, 4000, 5.0),
        (4, 1, "random:m=300,seed=5", 1000, 200, 0.0),
    ]
    for vmax, p, init, n, t, want in cases:
        s = summary(run("stats", "--model", "nasch", "--vmax", str(vmax), "--p", str(p),
                        "--init", init, "-N", str(n), "-T", str(t), "--warmup", str(t // 2)))
        got, se = float(s["mean_velocity"]), float(s["mean_velocity_se"] or 0)
        expect(abs(got - want) <= 4 * se + 1e-9,
               f"V={vmax} p={p} {init}: mean velocity {got} +- {se}, exact {want}")
        if vmax == 1 or p == 0:
            # p as the generator uses it: to the nearest 2^-16.
            pred, p = float(s["predicted_velocity"]), round(p * 65536) / 65536
            rho = int(init.split("m=")[1].split(",")[0]) / n
            expect(abs(pred - (exact_v1(rho, p) if vmax == 1 else min(vmax, 1 / rho - 1)))
                   < 1e-9, f"predicted_velocity {pred}")


def test_sweep_and_plots(tmp):
    out = run("sweep", "--model", "nasch", "--vmax", "1", "--p", "0.5", "-N", "2000",
              "--densities", "0.1:0.9:0.2", "--seeds", "4", "-T", "3000", "-o", "-")
    rows = list(csv.DictReader(io.StringIO(out.decode())))
    expect(list(rows[0].keys()) == ["rho", "seeds", "velocity", "flow", "m", "velocity_se",
                                    "flow_se"], f"columns {list(rows[0].keys())}")
    expect(len(rows) == 5, f"{len(rows)} rows")
    for r in rows:
        rho, v, se = float(r["rho"]), float(r["velocity"]), float(r["velocity_se"])
        expect(int(r["m"]) == round(rho * 2000) and r["seeds"] == "4", f"row {r}")
        expect(abs(float(r["flow"]) - v * rho) < 1e-9, f"flow = rho v: {r}")
        expect(0 < se < 0.01 and abs(v - exact_v1(rho, 0.5)) < 4 * se + 0.002,
               f"rho={rho}: {v} +- {se}, exact {exact_v1(rho, 0.5)}")
    # Plots: decoded, a white page with the series' colours on it.
    for name, args in [("sweep.png", ["sweep", "--model", "nasch", "-N", "500",
                                      "--densities", "0.05:0.95:0.1", "--seeds", "3",
                                      "-T", "400"]),
                       ("fd.png", ["plot", "fundamental", "--model", "nasch", "-N", "300",
                                   "--p", "0,0.5", "--seeds", "2", "-T", "300"]),
                       ("tr.png", ["plot", "tracer", "--model", "nasch", "-N", "300",
                                   "--seeds", "2", "-T", "300"])]:
        path = os.path.join(tmp, name)
        run(*args, "-o", path)
        w, h, px = png_pixels(path)
        colours = {c for row in px for c in row}
        expect(w > 500 and h > 300 and (255, 255, 255) in colours and len(colours) > 20,
               f"{name}: {w}x{h}, {len(colours)} colours")
        blue = sum(1 for row in px for (r, g, b) in row if b > 150 and r < 80)
        expect(blue > 50, f"{name}: the first series' points are missing ({blue} pixels)")


def test_bad_input():
    bad = [
        ["print", "--model", "nasch", "--vmax", "0", "--init", "0101"],
        ["print", "--model", "nasch", "--vmax", "21", "--init", "0101"],
        ["print", "--model", "nasch", "--p", "1.5", "--init", "0101"],
        ["print", "--model", "nasch", "--p0", "-0.1", "--init", "0101"],
        ["print", "--model", "nasch", "--dual", "--init", "0101"],
        ["print", "--vmax", "3", "--init", "0101"],
        ["print", "--model", "road2d", "--vmax", "3", "--init", "01/10"],
        ["print", "--model", "road2d", "--p", "0.2", "--dual", "--init", "01/10"],
        ["stats", "--model", "nasch", "--init", "0101", "-T", "3", "--warmup", "4"],
        ["stats", "--model", "nasch", "--lattice", "line", "--window", "0:9", "--init",
         "pattern:01", "--start", "3"],
        ["sweep", "--model", "nasch", "-N", "100", "--densities", "0.1:0.2:0.1", "-o", "-"],
        ["sweep", "--model", "nasch", "-N", "100", "--densities", "0.1:0.2:0.1", "-T", "9",
         "--warmup", "10", "-o", "-"],
        ["sweep", "--p", "0.3", "-N", "100", "--densities", "0.1:0.2:0.1", "-o", "-"],
        ["sweep", "-N", "100", "--densities", "0.1:0.2:0.1", "--warmup", "3", "-o", "-"],
        ["plot", "variational", "--model", "nasch", "-o", "-"],
        ["plot", "fundamental", "--p", "0.1", "-o", "-"],
    ]
    for args in bad:
        run(*args, code=2)


def test_road():
    cmd = ["print", "--model", "road2d", "--init", "random:rho=0.4,seed=2", "-N", "60",
           "-K", "3", "-T", "30"]
    a = run(*cmd, "--p", "0.3")
    expect(a == run(*cmd, "--p", "0.3") and a != run(*cmd, "--p", "0.3", "--seed", "5"),
           "the braking road is not a function of its seed")
    expect(run(*cmd, "--p", "0") == run(*cmd), "road --p 0 is not the road")
    s = summary(run("stats", "--model", "road2d", "--p", "1", "--init",
                    "random:rho=0.4,seed=2", "-N", "60", "-K", "3", "-T", "5"))
    expect(s["cycle_search"] == "a random model has no period", f"road summary {s}")


with tempfile.TemporaryDirectory() as tmp:
    test_rule184(tmp)
    test_determinism()
    test_literature()
    test_sweep_and_plots(tmp)
    test_bad_input()
    test_road()

for f in failures[:30]:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
