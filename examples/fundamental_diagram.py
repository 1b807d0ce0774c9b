"""The fundamental diagram of the slow and speedy models (the paper's Fig.
av-speed-den), from jamscope.sweep, drawn with matplotlib.

    /usr/bin/python3 examples/fundamental_diagram.py [OUT.png]

Each point is a ring of N = 1000 sites with round(rho N) particles, run to
its periodic regime; the lines are Theorems 1D-th and 1D-speedy-th.
"""

import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt
import numpy as np

import jamscope

out = sys.argv[1] if len(sys.argv) > 1 else "fundamental_diagram.png"
rhos = np.linspace(0.05, 0.95, 19)
fig, ax = plt.subplots(figsize=(5, 3.6), dpi=150)
for model, colour in (("slow", "tab:blue"), ("speedy", "tab:red")):
    r = jamscope.sweep(model=model, N=1000, densities=rhos, seeds=4)
    ax.plot(r["density"], r["velocity"], "o", ms=3, color=colour, alpha=0.6,
            label=f"{model}: measured (4 seeds)")
rho = np.linspace(0.02, 0.98, 400)
ax.plot(rho, np.minimum(1, 1 / rho - 1), "k-", lw=1, label="slow: min(1, 1/rho - 1)")
speedy = rho >= 0.25  # v <= 3 in the frame
ax.plot(rho[speedy], 1 / rho[speedy] - 1, "k--", lw=1, label="speedy: 1/rho - 1")
ax.set_xlabel("density rho")
ax.set_ylabel("average velocity v")
ax.set_ylim(0, 3)
ax.set_title("Fundamental diagram, N = 1000")
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(out)
print(out)
