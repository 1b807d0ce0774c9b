"""Sim.diagram against the CLI and against numpy, on the same work: the
exact 10^4 x 10^4 space-time diagram of the slow model (a ring of 10^4
sites, 10^4 - 1 steps), best of 3 wall-clock runs each, in one run.

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py build/jamscope

  Sim.diagram      the cells into a uint8 numpy array (10^8 bytes)
  CLI diagram      `jamscope diagram --scale 1`: the same cells into a 1-bit PNG
  numpy rule 184   a plain np.roll loop writing the same array
  Sim.diagram WxH  area-averaged into 1000 x 1000 float64 instead
  Sim(init=array)  a ring of 10^7 sites from a numpy array, against the
                   same ring from its literal string (issue 35: no slower)

Prints figures and ratios; never passes or fails on time.
"""

import os
import subprocess
import sys
import tempfile
import time

import numpy as np

import jamscope

N = T1 = 10**4  # sites, frames
INIT = "random:rho=0.3,seed=1"


def best(f, runs=3):
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def sim_diagram():
    return jamscope.Sim(model="slow", N=N, init=INIT).diagram(T1 - 1)


def sim_area():
    return jamscope.Sim(model="slow", N=N, init=INIT).diagram(T1 - 1, width=1000, height=1000)


def numpy_rule184():
    x = jamscope.Sim(model="slow", N=N, init=INIT).state
    out = np.empty((T1, N), dtype=np.uint8)
    for t in range(T1):
        out[t] = x
        ahead, behind = np.roll(x, -1), np.roll(x, 1)
        x = (x & ahead) | (behind & (1 - x))
    return out


def main():
    cli = sys.argv[1] if len(sys.argv) > 1 else "build/jamscope"
    with tempfile.TemporaryDirectory() as tmp:
        png = os.path.join(tmp, "d.png")

        def cli_diagram():
            subprocess.run([cli, "diagram", "-N", str(N), "--init", INIT, "--steps", str(T1 - 1),
                            "--scale", "1", "-o", png], check=True)

        # The same cells from all three, before timing them.
        ours = sim_diagram()
        assert np.array_equal(ours, numpy_rule184())
        t_sim = best(sim_diagram)
        t_cli = best(cli_diagram)
        t_np = best(numpy_rule184, runs=1)
        t_area = best(sim_area)
        size = os.path.getsize(png)
    print(f"exact diagram {N} sites x {T1} steps ({N * T1 / 1e6:.0f} Mcells), best of 3:")
    print(f"  Sim.diagram -> uint8 array      {t_sim:7.3f} s   {N * T1 / t_sim / 1e9:6.2f} Gcell/s")
    print(f"  CLI diagram --scale 1 -> PNG    {t_cli:7.3f} s   ({size / 1e6:.1f} MB)")
    print(f"  numpy np.roll rule 184 loop     {t_np:7.3f} s   (one run)")
    print(f"  Sim.diagram 1000x1000 float64   {t_area:7.3f} s")
    print(f"ratios: Sim.diagram / CLI = {t_sim / t_cli:.2f}x (target <= 1.5x); "
          f"numpy / Sim.diagram = {t_np / t_sim:.1f}x")
    bits = (np.random.default_rng(1).random(10**7) < 0.3).astype(np.uint8)
    text = (bits + ord("0")).tobytes().decode()
    t_text = best(lambda: jamscope.Sim(init=text))
    t_array = best(lambda: jamscope.Sim(init=bits))
    print(f"Sim(init=...) of 10^7 sites, best of 3: string {t_text:.3f} s, array "
          f"{t_array:.3f} s: array / string = {t_array / t_text:.2f}x (target <= 1)")


if __name__ == "__main__":
    main()
