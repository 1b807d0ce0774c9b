"""Going against the flow: two tracers' trajectories over the space-time
diagram of a dense ring (section 6 of the paper), with imshow.

    /usr/bin/python3 examples/tracers_over_diagram.py [OUT.png]

The forward tracer jumps to the next particle ahead, the backward one to the
next particle behind; the legend gives each one's mean speed S(t)/t.
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import jamscope

out = sys.argv[1] if len(sys.argv) > 1 else "tracers_over_diagram.png"
steps, n = 60, 60
sim = jamscope.Sim(model="slow", N=n, init="random:m=38,seed=1",
                   tracers=["forward@5", "backward@5"])
cells = np.empty((steps + 1, n), dtype=np.uint8)
paths = {"forward": [], "backward": []}
for t in range(steps + 1):
    cells[t] = sim.state
    rec = sim.observe()
    paths["forward"].append(rec["tracer_x"])
    paths["backward"].append(rec["tracer2_x"])
    if t < steps:
        sim.step()

fig, ax = plt.subplots(figsize=(5, 5), dpi=150)
ax.imshow(cells, cmap="Greys", interpolation="nearest", origin="upper",
          extent=(-0.5, n - 0.5, steps + 0.5, -0.5))
for name, colour in (("forward", "tab:orange"), ("backward", "tab:cyan")):
    x = np.array(paths[name])
    # Break the line where the tracer wraps round the ring.
    jumps = np.abs(np.diff(x)) > n // 2
    y = np.arange(steps + 1, dtype=float)
    xs, ys = x.astype(float), y.copy()
    xs = np.insert(xs, np.nonzero(jumps)[0] + 1, np.nan)
    ys = np.insert(ys, np.nonzero(jumps)[0] + 1, np.nan)
    v = (rec["tracer_s"] if name == "forward" else rec["tracer2_s"]) / steps
    ax.plot(xs, ys, "-", color=colour, lw=1.6, label=f"{name} tracer, S(t)/t = {v:+.2f}")
ax.set_xlabel("site")
ax.set_ylabel("step t")
ax.set_title("Tracers on a ring, N = 60, m = 38")
ax.legend(loc="lower right", fontsize=7)
fig.tight_layout()
fig.savefig(out)
print(out)
