#!/usr/bin/env python3
"""The open road at sizes the default suite cannot afford (meson test
--setup long --suite long, about five minutes): the stationary current of
V = 1 against the exact solution of the exclusion process with parallel
update (Evans, Rajewsky and Speer 1999; de Gier and Nienhuis 1999, written
here from the papers) in all three phases on roads of 1000 to 4000 sites
and 10^6 steps, within 4 standard errors and the maximal current phase's
finite-size excess (about 0.3 / L, measured at L = 100..1600); and the
phase diagram's 20 x 20 sweep at L = 1000 against the same formula in
every cell away from the phase boundaries, its time printed.

usage: test_open_long.py JAMSCOPE
"""
import math
import subprocess
import sys
import time

JAMSCOPE = sys.argv[1]
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def run(*args):
    p = subprocess.run([JAMSCOPE, *map(str, args)], capture_output=True, text=True)
    check(p.returncode == 0, f"{' '.join(map(str, args[:3]))}...: exit {p.returncode} "
                             f"{p.stderr.strip()}")
    return p.stdout


def exact_current(alpha, beta, p):
    q = 1 - p
    a, b, crit = alpha, beta * q, 1 - math.sqrt(p)
    if a >= crit and b >= crit:
        return crit / 2
    c = min(a, b)
    return c * (q - c) / (q - c * c)


def summary(text):
    return dict(line[2:].split("=", 1) for line in text.splitlines()
                if line.startswith("# ") and "=" in line)


# (alpha, beta, p, N): low density, high density and maximal current at
# p = 1/4 and 1/2, the deterministic bulk (p = 0) too.
cases = [(0.2, 0.9, 0.25, 2000), (0.9, 0.2, 0.25, 2000), (0.8, 0.9, 0.25, 4000),
         (0.15, 0.8, 0.5, 1000), (0.8, 0.15, 0.5, 1000), (0.9, 0.9, 0.5, 4000),
         (0.4, 0.7, 0.0, 2000)]
for alpha, beta, p, n in cases:
    args = ["stats", "--lattice", "open", "-N", n, "--init", "random:rho=0", "-T", 1000000,
            "--warmup", 100000, "--alpha", alpha, "--beta", beta, "--seed", 5, "--model",
            "nasch", "--vmax", 1, "--p", p]
    s = summary(run(*args))
    j, se = float(s["current"]), float(s["current_se"])
    want = exact_current(alpha, beta, p)
    crit = 1 - math.sqrt(p)
    mc = alpha >= crit and beta * (1 - p) >= crit
    slack = 4 * se + (0.5 / n if mc else 0)
    check(abs(j - want) <= slack, f"L = {n}, alpha {alpha}, beta {beta}, p {p}: J = {j:.6f} "
                                  f"+- {se:.6f}, exact {want:.6f}")

# The 20 x 20 phase diagram at L = 1000: timed, and the cells two grid
# steps from the boundaries against the formula (8 seeds a cell, the
# standard error over them).  Cells of one alpha in the low-density phase
# share their entries' draws (and of one beta in the high-density phase
# their exits'), so their errors are one; a few columns beyond 4 s.e. are
# chance, none beyond 8.
t0 = time.time()
csv = run("sweep", "--lattice", "open", "-N", 1000, "--model", "nasch", "--vmax", 1, "--p",
          0.25, "--alpha", "0.05:1:0.05", "--beta", "0.05:1:0.05", "--seeds", 8, "--steps",
          100000, "-o", "-")
took = time.time() - t0
print(f"20 x 20 cells x 8 seeds at L = 1000, 10^5 steps: {took:.1f} s")
rows = [line.split(",") for line in csv.splitlines()[1:]]
check(len(rows) == 400, f"{len(rows)} cells")
q, crit, bad, tried = 0.75, 0.5, [], 0
for r in rows:
    alpha, beta, j, se = float(r[0]), float(r[1]), float(r[3]), float(r[4])
    a, b = alpha, beta * q
    near = abs(a - b) < 0.1 or (a >= crit - 0.1 and b >= crit - 0.1)
    if near or se == 0:
        continue
    tried += 1
    off = abs(j - exact_current(alpha, beta, 0.25)) / se
    if off > 4:
        bad.append((alpha, beta, j, se, off))
check(tried > 150 and len(bad) <= tried // 10 and all(b[4] < 8 for b in bad),
      f"{tried} cells away from the boundaries, {len(bad)} beyond 4 s.e. (none beyond 8): "
      f"{bad[:5]}")
print(f"{len(failures)} failures")
sys.exit(1 if failures else 0)
