#!/usr/bin/env python3
"""The open road (--lattice open) as users run it.

- print against an oracle written here from the rules in jamscope.h (a car
  enters empty site 0 with probability alpha at speed V; NaSch inside; the
  first car leaves with probability beta when its move passes the end),
  with the draws of the documented generator (SplitMix64, keyed by seed,
  step and site: -1 entry, N exit, the car's site for braking): byte for
  byte, deterministic (alpha = beta = 1) and random, V = 1 and V = 3;
- bottlenecks (--zone) and on-ramps (--ramp) against the same oracle, the
  cars conserved up to what entered and left;
- the stationary current of V = 1 against the exact solution of the
  exclusion process with parallel update (Evans, Rajewsky and Speer 1999;
  de Gier and Nienhuis 1999), written here from the papers, in the low
  and high density phases and the maximal current phase;
- the bulk of a long open road is a ring at the bulk density: its current
  is the ring's flow there (V = 1: the exact ring flow of Schreckenberg et
  al. 1995, written here; V = 5: a ring run at that density);
- stats' entered/left columns balance the cars on the road; --profile;
- the diagram's pixels are print's configurations;
- sweep --lattice open: each grid cell is stats' run of that point (the
  same current and bulk density), the same bytes on 1 and 2 threads, the
  papers' current as predicted_current;
- plot phase: --from a sweep's CSV is the figure of sweeping; viridis cells;
  CSVs that are no open sweep's grid, exit 2 with one line;
- bad input: one line, exit 2.

usage: test_open.py JAMSCOPE
"""
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_decode import png_pixels  # noqa: E402

JAMSCOPE = sys.argv[1]
M64 = (1 << 64) - 1
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def run(*args, code=0):
    p = subprocess.run([JAMSCOPE, *map(str, args)], capture_output=True, text=True)
    check(p.returncode == code, f"{' '.join(map(str, args))}: exit {p.returncode}, "
                                f"expected {code}: {p.stderr.strip()}")
    return p


def splitmix(seed, k):
    z = (seed + k * 0x9E3779B97F4A7C15) & M64
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & M64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M64
    return z ^ (z >> 31)


def u16(seed, t, x):
    key = splitmix(seed, t + 1)
    return (splitmix(key, (x >> 2) + 1) >> (16 * (x & 3))) & 0xFFFF


def q16(p):
    return 0 if p <= 0 else 65536 if p >= 1 else int(p * 65536 + 0.5)


def oracle(init, steps, alpha, beta, vmax=1, p=0.0, seed=1, zones=(), ramps=()):
    """The configurations t = 0..steps as print shows them (V > 1: each
    car's speed, '.' an empty site)."""
    n = len(init)
    cars = [[x, 0] for x, c in enumerate(init) if c == "1"]
    a, b, q = q16(alpha), q16(beta), q16(p)
    def show(cars):
        """print's format: 0/1 for V = 1, else each car's speed and '.'."""
        row = ["0" if vmax == 1 else "."] * n
        for x, v in cars:
            row[x] = "1" if vmax == 1 else "0123456789abcdefghijk"[v]
        return "".join(row)

    out = [show(cars)]
    for t in range(steps):
        occupied = {x for x, _ in cars}
        new = []
        if 0 not in occupied and u16(seed, t, -1) < a:
            new.append([0, vmax])
        for i, (x, v) in enumerate(cars):
            last = i + 1 == len(cars)
            # A zone (first, last, vmax or None, p or None): its rules on its sites.
            zv, zq = vmax, q
            for z0, z1, zvmax, zp in zones:
                if z0 <= x <= z1:
                    zv = zvmax or vmax
                    zq = q16(zp) if zp is not None else q
            w = min(v + 1, zv)
            if not last:
                w = min(w, cars[i + 1][0] - x - 1)
            if w > 0 and u16(seed, t, x) < zq:
                w -= 1
            if last and x + w >= n:
                if u16(seed, t, n) < b:
                    continue  # it leaves
                w = n - 1 - x
            new.append([x + w, w])
        for k, (site, rate) in enumerate(ramps):
            if site not in {x for x, _ in new} and u16(seed, t, -2 - k) < q16(rate):
                new.append([site, 0])
                new.sort()
        cars = new
        out.append(show(cars))
    return out


def printed(*args):
    lines = run("print", "--lattice", "open", *args).stdout.splitlines()
    return [line.split()[0] for line in lines]


def test_against_oracle():
    cases = [
        ("0" * 12, 30, 1, 1, 1, 0.0, 1),
        ("0110111000110110", 40, 1, 1, 1, 0.0, 1),
        ("0" * 30, 60, 0.6, 0.4, 1, 0.0, 9),
        ("100110101110001010011", 60, 0.8, 0.7, 1, 0.3, 4),
        ("0" * 40, 80, 0.5, 0.6, 3, 0.25, 2),
        ("1101101110000111010101100101", 80, 1, 0.3, 5, 0.1, 5),
    ]
    for init, steps, alpha, beta, vmax, p, seed in cases:
        args = ["--init", init, "-T", steps, "--alpha", alpha, "--beta", beta, "--seed", seed]
        if vmax > 1 or p > 0:
            args += ["--model", "nasch", "--vmax", vmax, "--p", p]
        got = printed(*args)
        want = oracle(init, steps, alpha, beta, vmax, p, seed)
        first = next((t for t, (g, w) in enumerate(zip(got, want)) if g != w), None)
        check(got == want, f"print {init} alpha={alpha} beta={beta} V={vmax} p={p}: "
                           f"differs from the oracle at t={first}")


def test_zones_and_ramps():
    """A bottleneck and two on-ramps against the oracle, and the cars
    conserved up to what entered (ramps too) and left."""
    init = "0" * 60
    zones = [(20, 29, 2, 0.5), (40, 44, None, 0.9)]
    ramps = [(10, 0.3), (35, 0.6)]
    args = ["--init", init, "-T", 120, "--alpha", 0.7, "--beta", 0.5, "--seed", 6,
            "--model", "nasch", "--vmax", 4, "--p", 0.1, "--zone", "20:29:vmax=2,p=0.5",
            "--zone", "40:44:p=0.9", "--ramp", "10:0.3", "--ramp", "35:0.6"]
    got = printed(*args)
    want = oracle(init, 120, 0.7, 0.5, 4, 0.1, 6, zones, ramps)
    first = next((t for t, (g, w) in enumerate(zip(got, want)) if g != w), None)
    check(got == want, f"zones and ramps: differ from the oracle at t={first}")
    out = run("stats", "--lattice", "open", *args).stdout.splitlines()
    head = out[0].split(",")
    rows = [dict(zip(head, line.split(","))) for line in out[1:] if not line.startswith("#")]
    bad = [a["t"] for a, b in zip(rows, rows[1:])
           if int(b["m"]) != int(a["m"]) + int(a["entered"]) - int(a["left"])]
    check(not bad, f"cars not conserved with ramps at t={bad[:3]}")
    # A zone of the slow model that only nasch has, and zones and ramps that cannot be.
    base = ["print", "--lattice", "open", "--init", "0" * 20, "--alpha", 1, "--beta", 1]
    for extra, what, says in [
            (["--zone", "5:30:vmax=1", "--model", "nasch"], "--zone", "not on the road"),
            (["--zone", "5:9:p=0.5", "--zone", "8:12:p=0.2", "--model", "nasch"], "--zone",
             "overlap"),
            (["--zone", "5:9:vmax=3"], "--zone", "use --model nasch"),
            (["--zone", "5:9:speed=3"], "--zone", "unknown"),
            (["--ramp", "0:0.5"], "--ramp", "at a site 1..19"),
            (["--ramp", "20:0.5"], "--ramp", "at a site 1..19"),
            (["--ramp", "5:0"], "--ramp", "(0, 1]"),
            (["--ramp", "5:0.5", "--ramp", "5:0.2"], "--ramp", "two ramps at site 5")]:
        p = run(*base, *extra, code=2)
        check(p.stderr.startswith(f"jamscope: {what}: ") and says in p.stderr,
              f"{extra}: {p.stderr.strip()!r}")
    p = run("print", "--init", "0101", "--ramp", "2:0.5", code=2)
    check("on-ramps are the open road's" in p.stderr, p.stderr)


def exact_current(alpha, beta, p):
    """Parallel-update TASEP, hop q = 1 - p, entry alpha, exit beta q."""
    q = 1 - p
    pc = 1 - math.sqrt(1 - q)
    a, b = alpha, beta * q
    if a >= pc and b >= pc:
        return pc / 2
    c = min(a, b)
    return c * (q - c) / (q - c * c)


def summary(text):
    return {k[2:]: v for k, _, v in (line.partition("=") for line in text.splitlines()
                                     if line.startswith("# "))}


def test_exact_current():
    # (alpha, beta, p, N): low density, high density, both at p = 0 and 1/2,
    # and the maximal current phase on a long road (its current is J + O(1/N)).
    for alpha, beta, p, n in [(0.3, 0.9, 0, 200), (0.9, 0.3, 0, 200), (0.2, 0.9, 0.5, 200),
                              (0.9, 0.2, 0.5, 200), (0.7, 1, 0.25, 3000)]:
        args = ["--lattice", "open", "-N", n, "--init", "random:rho=0", "-T", 200000,
                "--warmup", 20000, "--alpha", alpha, "--beta", beta, "--seed", 3]
        if p:
            args += ["--model", "nasch", "--vmax", 1, "--p", p]
        s = summary(run("stats", *args).stdout)
        j, se = float(s["current"]), float(s["current_se"])
        want = exact_current(alpha, beta, p)
        check(abs(j - want) < 4 * se + 0.3 / n,
              f"current at alpha={alpha} beta={beta} p={p}: {j} +- {se}, exact {want}")
        check(abs(float(s["predicted_current"]) - want) < 1e-9,
              f"predicted_current {s['predicted_current']}, the papers' {want}")
        # The bulk density: rho = J (low density, V = 1, p = 0), 1 - J (high).
        if p == 0:
            rho = float(s["bulk_density"])
            want_rho = j if alpha < beta else 1 - j
            check(abs(rho - want_rho) < 0.01, f"bulk_density {rho}, expected {want_rho}")
    # V > 1 has no exact current: the summary says none.
    s = summary(run("stats", "--lattice", "open", "--model", "nasch", "-N", 50, "--init",
                    "random:rho=0", "-T", 100, "--alpha", 0.5, "--beta", 0.5).stdout)
    check(s["predicted_current"] == "", "a predicted current for V = 5")


def ring_flow_v1(rho, p):
    """The stationary flow of NaSch V = 1 on a ring (SSNI 1995)."""
    q = 1 - p
    return (1 - math.sqrt(1 - 4 * q * rho * (1 - rho))) / 2


def test_bulk_is_a_ring():
    for alpha, beta in [(0.2, 0.9), (0.9, 0.3)]:
        s = summary(run("stats", "--lattice", "open", "--model", "nasch", "--vmax", 1, "--p",
                        0.5, "-N", 400, "--init", "random:rho=0", "-T", 100000, "--warmup",
                        20000, "--alpha", alpha, "--beta", beta, "--seed", 11).stdout)
        j, se = float(s["current"]), float(s["current_se"])
        rho, rho_se = float(s["bulk_density"]), float(s["bulk_density_se"])
        want = ring_flow_v1(rho, 0.5)
        slope = abs(ring_flow_v1(rho + 1e-4, 0.5) - want) / 1e-4
        check(abs(j - want) < 4 * (se + slope * rho_se),
              f"V=1 bulk at rho={rho} +- {rho_se}: current {j} +- {se}, ring flow {want}")
    # V = 5: against a ring run at the bulk density.
    s = summary(run("stats", "--lattice", "open", "--model", "nasch", "-N", 1000, "--init",
                    "random:rho=0", "-T", 40000, "--warmup", 10000, "--alpha", 0.9, "--beta",
                    0.25, "--seed", 5).stdout)
    j, se = float(s["current"]), float(s["current_se"])
    rho, rho_se = float(s["bulk_density"]), float(s["bulk_density_se"])
    m = round(rho * 4000)
    r = summary(run("stats", "--model", "nasch", "-N", 4000, "--init",
                    f"random:m={m},seed=3", "-T", 20000, "--warmup", 5000).stdout)
    flow, flow_se = float(r["mean_flow"]), float(r["mean_flow_se"])
    check(abs(j - flow) < 4 * (se + flow_se) + rho_se,
          f"V=5 bulk at rho={rho}: current {j} +- {se}, the ring's flow {flow} +- {flow_se}")


def test_stats_columns_and_profile(tmp):
    prof = os.path.join(tmp, "profile.csv")
    args = ["stats", "--lattice", "open", "--model", "nasch", "--vmax", 2, "-N", 60, "--init",
            "random:rho=0.4,seed=2", "-T", 500, "--alpha", 0.6, "--beta", 0.5, "--seed", 8,
            "--profile", prof]
    out = run(*args).stdout.splitlines()
    head = out[0].split(",")
    check(head[-2:] == ["entered", "left"], f"header {head}")
    rows = [dict(zip(head, line.split(","))) for line in out[1:] if not line.startswith("#")]
    check(len(rows) == 501, f"{len(rows)} records")
    for a, b in zip(rows, rows[1:]):
        if int(b["m"]) != int(a["m"]) + int(a["entered"]) - int(a["left"]):
            check(False, f"t={a['t']}: m {a['m']} + {a['entered']} - {a['left']} != {b['m']}")
            break
    check(sum(int(r["entered"]) for r in rows) > 50, "cars entered")
    lines = open(prof).read().splitlines()
    check(lines[0] == "x,density" and len(lines) == 61, f"profile: {lines[:2]}, {len(lines)}")
    mean = sum(float(line.split(",")[1]) for line in lines[1:]) / 60
    density = sum(float(r["density"]) for r in rows) / len(rows)
    check(abs(mean - density) < 1e-9, f"profile mean {mean}, records' {density}")
    again = os.path.join(tmp, "again.csv")
    run(*args[:-1], again)
    check(open(prof).read() == open(again).read(), "the profile differs between runs")


def test_diagram(tmp):
    png = os.path.join(tmp, "open.png")
    args = ["--lattice", "open", "--init", "0" * 25, "-T", 40, "--alpha", 0.7, "--beta", 0.6,
            "--seed", 5]
    run("diagram", *args, "--scale", 1, "-o", png)
    w, h, px = png_pixels(png)
    rows = printed(*args)
    check((w, h) == (25, 41), f"diagram {w}x{h}")
    got = ["".join("1" if px[t][x] == (0, 0, 0) else "0" for x in range(w)) for t in range(h)]
    check(got == rows, "the diagram's pixels are not print's configurations")


def test_sweep(tmp):
    args = ["sweep", "--lattice", "open", "--alpha", "0.3:0.9:0.6", "--beta", "0.2:0.8:0.6",
            "-N", 120, "--steps", 4000, "--model", "nasch", "--vmax", 1, "--p", 0.25]
    one = run(*args, "--threads", 1, "-o", "-").stdout
    two = run(*args, "--threads", 2, "-o", "-").stdout
    check(one == two, "the open sweep differs between 1 and 2 threads")
    lines = one.splitlines()
    check(lines[0] == "alpha,beta,seeds,current,current_se,bulk_density,bulk_density_se,"
                      "predicted_current,N,vmax,p,p0", f"header {lines[0]}")
    check(len(lines) == 5, f"{len(lines) - 1} rows for a 2 x 2 grid")
    for line in lines[1:]:
        alpha, beta, seeds, cur, cur_se, bulk, bulk_se, pred, n, vmax, p, p0 = line.split(",")
        check((n, vmax, p, p0) == ("120", "1", "0.25", ""), f"the run's model: {line}")
        s = summary(run("stats", "--lattice", "open", "-N", 120, "--init", "random:rho=0",
                        "-T", 4000, "--warmup", 2000, "--alpha", alpha, "--beta", beta,
                        "--seed", 1, "--model", "nasch", "--vmax", 1, "--p", 0.25).stdout)
        check((s["current"], s["current_se"], s["bulk_density"]) == (cur, cur_se, bulk),
              f"sweep cell {alpha},{beta}: {cur},{cur_se},{bulk}; stats: {s['current']},"
              f"{s['current_se']},{s['bulk_density']}")
        want = exact_current(float(alpha), float(beta), 0.25)
        check(abs(float(pred) - want) < 1e-9, f"predicted_current {pred}, exact {want}")
    p = run("sweep", "--lattice", "open", "--alpha", "0:1:0.5", "--beta", "1", "-N", 10,
            "--steps", 10, "-o", "-", code=2)
    check("rates are in (0, 1]" in p.stderr, p.stderr)
    p = run("sweep", "--lattice", "open", "--alpha", "1", "--beta", "1", "-N", 10,
            "--steps", 10, "--densities", "0.1:0.2:0.1", "-o", "-", code=2)
    check("takes no --densities" in p.stderr, p.stderr)


def test_phase(tmp):
    """plot phase: from a sweep's CSV the same figure as sweeping itself;
    its PNG's cells in viridis (the largest current exactly its top
    colour, #fde725); a CSV that is no open sweep's grid: exit 2, one line."""
    grid = ["--alpha", "0.2:1:0.2", "--beta", "0.2:1:0.2"]
    model = ["--model", "nasch", "--vmax", 1, "--p", 0.25, "-N", 60, "--seeds", 2]
    csv = os.path.join(tmp, "phase.csv")
    run("sweep", "--lattice", "open", *grid, *model, "--steps", 6000, "-o", csv)
    direct, again = os.path.join(tmp, "direct.png"), os.path.join(tmp, "again.png")
    run("plot", "phase", *grid, *model, "-T", 6000, "-o", direct)
    run("plot", "phase", "--from", csv, "-o", again)
    with open(direct, "rb") as a, open(again, "rb") as b:
        check(a.read() == b.read(), "plot phase --from differs from plot phase")
    swept = os.path.join(tmp, "swept.png")
    run("sweep", "--lattice", "open", *grid, *model, "--steps", 6000, "-o", swept)
    with open(direct, "rb") as a, open(swept, "rb") as b:
        check(a.read() == b.read(), "sweep -o phase.png differs from plot phase")
    p = run("sweep", "--lattice", "open", *grid, *model, "--steps", 60, "--shard", "1/2",
            "-o", os.path.join(tmp, "s.png"), code=2)
    check(p.stderr.startswith("jamscope: --shard: "), p.stderr)
    w, h, px = png_pixels(direct)
    check(w == 2100, f"phase diagram {w} px wide, not 7 in at 300 dpi")
    colours = {c for row in px for c in row}
    check((0xfd, 0xe7, 0x25) in colours, "no cell at viridis' top colour")
    with open(csv) as f:
        rows = f.read().splitlines()
    bad = {"none.csv": "alpha,beta\n", "short.csv": "\n".join(rows[:-1]) + "\n",
           "twice.csv": "\n".join(rows + rows[1:2]) + "\n",
           "nan.csv": "\n".join(rows[:2] + [rows[2].replace(rows[2].split(",")[3], "nan", 1)]
                                 + rows[3:]) + "\n",
           "long.csv": rows[0] + "\n" + "1" * 5000 + "\n",
           "rate.csv": "\n".join(rows[:1] + ["1.5" + rows[1][3:]] + rows[2:]) + "\n"}
    for name, text in bad.items():
        path = os.path.join(tmp, name)
        with open(path, "w") as f:
            f.write(text)
        p = run("plot", "phase", "--from", path, "-o", os.path.join(tmp, "x.png"), code=2)
        line = p.stderr.strip()
        check(line.startswith(f"jamscope: {path}: ") and "\n" not in line, f"{name}: {line!r}")
        check(not os.path.exists(os.path.join(tmp, "x.png")), f"{name}: wrote a figure")
    for args, what in [(["plot", "profile", "--alpha", "0.5"], "--alpha"),
                       (["plot", "phase", "--beta", "0:1:0.5"], "--beta"),
                       (["plot", "phase", "--from", csv, "--alpha", "0.5"], "--alpha"),
                       (["plot", "phase", "--p", "0.5"], "--model")]:
        p = run(*args, "-o", os.path.join(tmp, "x.png"), code=2)
        check(p.stderr.startswith(f"jamscope: {what}: "), f"{args}: {p.stderr.strip()!r}")


def road_oracle(n, k, steps, alphas, betas, seed):
    """road2d on the open segment, written from the paper's verbal rule
    (section 5; left first, closed rows: rows beyond 0..K-1 full and never
    moving) and the documented ends: before each step row y's entrance
    (site -1) holds a car with probability alpha_y (draw at site -1 - y),
    its exit (site N) is shut with probability 1 - beta_y (draw at N + y);
    a car at N - 1 that moves forward leaves; the entrance's car moves into
    site 0 if it is empty.  The rows as print shows them, t = 0..steps."""
    rows = [[False] * n for _ in range(k)]
    a = [q16(x) for x in alphas]
    b = [q16(x) for x in betas]
    out = ["/".join("".join("1" if c else "0" for c in r) for r in rows)]
    for t in range(steps):
        entry = [u16(seed, t, -1 - y) < a[y] for y in range(k)]
        shut = [not u16(seed, t, n + y) < b[y] for y in range(k)]

        def occ(x, y):
            if y < 0 or y >= k:
                return True
            if x == -1:
                return entry[y]
            if x == n:
                return shut[y]
            return rows[y][x]

        new = [[False] * n for _ in range(k)]
        for y in range(k):
            for x in range(n):
                if not rows[y][x]:
                    continue
                if not occ(x + 1, y):
                    if x + 1 < n:
                        new[y][x + 1] = True
                elif not occ(x, y + 1) and not occ(x - 1, y + 1):
                    new[y + 1][x] = True
                elif not occ(x, y - 1) and not occ(x - 1, y - 1) and not occ(x, y - 2):
                    new[y - 1][x] = True
                else:
                    new[y][x] = True
            if entry[y] and not rows[y][0]:
                new[y][0] = True
        rows = new
        out.append("/".join("".join("1" if c else "0" for c in r) for r in rows))
    return out


def test_open_road2d(tmp):
    """road2d on an open segment: print against road_oracle, with row
    changes happening; one rate for all rows or one a row; stats' entered
    and left balance the cars; K = 1 with alpha = beta = 1 is the 1D slow
    model's open road."""
    changed = 0
    for seed, alphas, betas in [(1, [0.6, 0.6, 0.6], [0.4, 0.4, 0.4]),
                                (2, [1, 0.3, 0.8], [0.2, 1, 0.5]),
                                (3, [0.9, 0.9, 0.9], [0.1, 0.1, 0.1])]:
        same = len(set(alphas)) == 1 and len(set(betas)) == 1
        rates = (["--alpha", alphas[0], "--beta", betas[0]] if same else
                 ["--alpha", ",".join(map(str, alphas)), "--beta", ",".join(map(str, betas))])
        got = printed("--model", "road2d", "--lattice", "open", "-N", 12, "-K", 3, "--init",
                      "random:rho=0", "-T", 60, "--seed", seed, *rates)
        want = road_oracle(12, 3, 60, alphas, betas, seed)
        check(got == want, f"road2d open, seed {seed}: print differs from the oracle at t = "
                           f"{next((t for t, (g, w) in enumerate(zip(got, want)) if g != w), -1)}")
        st = run("stats", "--model", "road2d", "--lattice", "open", "-N", 12, "-K", 3,
                 "--init", "random:rho=0", "-T", 60, "--seed", seed, *rates).stdout
        lines = [l.split(",") for l in st.splitlines() if l and not l.startswith("#")]
        head, recs = lines[0], lines[1:]
        m, ent, lft, ll = (head.index(c) for c in ("m", "entered", "left", "lane_left"))
        changed += sum(int(r[ll]) for r in recs)
        check(all(int(recs[t + 1][m]) == int(recs[t][m]) + int(recs[t][ent]) - int(recs[t][lft])
                  for t in range(len(recs) - 1)),
              f"road2d open, seed {seed}: m(t+1) = m(t) + entered - left fails")
    check(changed > 0, "no car changed rows: the oracle's lane changes went untested")
    one = printed("--model", "road2d", "--lattice", "open", "-N", 15, "-K", 1, "--init",
                  "random:rho=0", "-T", 30, "--alpha", 1, "--beta", 1)
    ring = printed("--lattice", "open", "-N", 15, "--init", "random:rho=0", "-T", 30,
                   "--alpha", 1, "--beta", 1)
    check(one == ring, "road2d with K = 1 is not the 1D open road")
    for args, what in [(["--alpha", "0.5,0.5", "--beta", 1], "--alpha"),
                       (["--alpha", 1, "--beta", "1,1,1,1"], "--beta"),
                       (["--alpha", 1, "--beta", 1, "--p", 0.5], "--p"),
                       (["--alpha", 1, "--beta", 1, "--dual"], "--dual")]:
        p = run("print", "--model", "road2d", "--lattice", "open", "-N", 8, "-K", 3, "--init",
                "random:rho=0", "-T", 2, *args, code=2)
        check(p.stderr.startswith(f"jamscope: {what}: ") and p.stderr.count("\n") == 1,
              f"{args}: {p.stderr.strip()!r}")


def test_bad_input():
    base = ["print", "--lattice", "open", "--init", "0101", "-T", 3]
    for extra, what in [([], "--lattice"), (["--alpha", 0, "--beta", 1], "--alpha"),
                        (["--alpha", 1.5, "--beta", 1], "--alpha"),
                        (["--alpha", "nan", "--beta", 1], "--alpha"),
                        (["--alpha", 1, "--beta", -0.1], "--beta"),
                        (["--alpha", 1, "--beta", 1, "--model", "speedy"], "--model"),
                        (["--alpha", 1, "--beta", 1, "--dual"], "--model"),
                        (["--alpha", 1, "--beta", 1, "--tracer", "forward"], "--tracer"),
                        (["--alpha", 1, "--beta", 1, "--window", "0:3"], "--window")]:
        p = run(*base, *extra, code=2)
        line = p.stderr.strip()
        check(line.startswith(f"jamscope: {what}: ") and "\n" not in line,
              f"{extra}: {line!r}")
    p = run("print", "--init", "0101", "--alpha", 0.5, code=2)
    check("--alpha and --beta are the open road's" in p.stderr, p.stderr)
    p = run("stats", "--init", "0101", "--profile", "p.csv", code=2)
    check("the profile is the open road's" in p.stderr, p.stderr)


def main():
    test_against_oracle()
    test_zones_and_ramps()
    test_exact_current()
    test_bulk_is_a_ring()
    with tempfile.TemporaryDirectory() as tmp:
        test_stats_columns_and_profile(tmp)
        test_diagram(tmp)
        test_sweep(tmp)
        test_phase(tmp)
        test_open_road2d(tmp)
    test_bad_input()
    if failures:
        print(f"{len(failures)} failures")
        return 1
    print("open road: all checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
