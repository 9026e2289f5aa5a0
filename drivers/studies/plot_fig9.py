"""The paper's Fig. 9 from one sliding run: the heating terms H_e (elastic branch) and H_v
(viscous branch) of (5.14), per body and per unit sample length, against t/T₀, with the bulk
dissipations V for scale. H = 0 in an isothermal, thermally non-expanding body: these terms
are what the thermal expansion (α) and the entropic part of the moduli (f(θ)) give.

usage: python3 plot_fig9.py RUN_DIR   (reads RUN_DIR/series.csv, writes RUN_DIR/fig9.png)
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out = sys.argv[1]
rows = list(csv.DictReader(open(f"{out}/series.csv")))
t = [float(r["t_over_T0"]) for r in rows]
fig, axes = plt.subplots(1, 2, figsize=(10, 3.8), sharex=True)
for ax, body, name in zip(axes, ("1", "2"), ("slave", "master")):
    for key, label, style in ((f"He{body}", "H_e", "-"), (f"Hv{body}", "H_v", "--"),
                              (f"V{body}", "V (bulk dissipation)", ":")):
        ax.plot(t, [float(r[key]) for r in rows], style, lw=1.2, label=label)
    ax.set_title(f"{name} (body {body})", fontsize=10)
    ax.set_xlabel("t/T₀")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
axes[0].set_ylabel("per unit length (MPa·m/s)")
fig.suptitle("Fig. 9: non-dissipative heating terms (5.14), default scene", fontsize=11)
fig.tight_layout()
fig.savefig(f"{out}/fig9.png", dpi=110)
