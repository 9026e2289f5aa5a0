"""The paper's Fig. 14 from the study fig14.yaml: γ̄⁽²⁾ and its interface and bulk parts
γ̄⁽²⁾_F, γ̄⁽²⁾_V (6.4) against t̄_N (one line per θ_g) and against θ_g (one line per t̄_N).

usage: python3 plot_fig14.py STUDY_DIR   (reads STUDY_DIR/study.csv, writes STUDY_DIR/fig14.png)
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out = sys.argv[1]
rows = [r for r in csv.DictReader(open(f"{out}/study.csv")) if r["status"] == "finished"]
p_key, g_key = "loading.pressure", "material.master.theta_g_C"
parts = (("gamma2", "γ̄⁽²⁾", "-"), ("gamma2_F", "γ̄⁽²⁾_F (interface)", "--"),
         ("gamma2_V", "γ̄⁽²⁾_V (bulk)", ":"))
fig, axes = plt.subplots(1, 2, figsize=(10, 4))
for ax, x_key, line_key, xlabel, unit in ((axes[0], p_key, g_key, "t̄_N (MPa)", "θ_g = {} °C"),
                                          (axes[1], g_key, p_key, "θ_g (°C)", "t̄_N = {} MPa")):
    groups = sorted({r[line_key] for r in rows}, key=float)
    for n, value in enumerate(groups):
        rs = sorted((r for r in rows if r[line_key] == value), key=lambda r: float(r[x_key]))
        for q, label, style in parts:
            ax.plot([float(r[x_key]) for r in rs], [float(r[q]) for r in rs], style, marker="o",
                    ms=3, color=f"C{n}", label=f"{label}, {unit.format(value)}")
    ax.set_xlabel(xlabel)
    ax.grid(True, alpha=0.3)
axes[0].set_ylabel("partitioning")
axes[0].legend(fontsize=6, ncol=1)
fig.suptitle(f"Fig. 14: random sample, θ̄ = θ₀ + 25 ({len(rows)} cases)", fontsize=11)
fig.tight_layout()
fig.savefig(f"{out}/fig14.png", dpi=110)
