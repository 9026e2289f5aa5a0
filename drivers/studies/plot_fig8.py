"""The paper's Fig. 8 from the three studies of drivers/studies/fig8.sh: rows k̄_m, ϑ̄_c, γ̄⁽²⁾;
columns t̄_N (MPa), v̄_T (m/s, log) and θ̄⁽²⁾ (°C). Failed cases are left out and counted.

usage: python3 plot_fig8.py RESULTS_DIR   (reads RESULTS_DIR/fig8-{pressure,velocity,
temperature}/study.csv, writes RESULTS_DIR/fig8.png)
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

root = sys.argv[1]
columns = [("pressure", "loading.pressure", "t̄_N (MPa)", False),
           ("velocity", "loading.velocity", "v̄_T (m/s)", True),
           ("temperature", "material.master.temperature_C", "θ̄⁽²⁾ (°C)", False)]
rows = [("k_m", "k̄_m"), ("theta_c_macro", "ϑ̄_c (K)"), ("gamma2", "γ̄⁽²⁾")]
fig, axes = plt.subplots(3, 3, figsize=(11, 8.5), sharex="col")
for j, (name, key, label, log) in enumerate(columns):
    path = f"{root}/fig8-{name}/study.csv"
    cases = list(csv.DictReader(open(path))) if os.path.exists(path) else []
    done = sorted((r for r in cases if r["status"] == "finished"), key=lambda r: float(r[key]))
    for i, (q, qlabel) in enumerate(rows):
        ax = axes[i][j]
        ax.plot([float(r[key]) for r in done], [float(r[q]) for r in done], "o-", color="C0")
        if log:
            ax.set_xscale("log")
        ax.grid(True, alpha=0.3)
        if j == 0:
            ax.set_ylabel(qlabel)
        if i == 2:
            ax.set_xlabel(label)
    failed = len(cases) - len(done)
    axes[0][j].set_title(f"{len(done)} cases" + (f", {failed} failed" if failed else "") +
                         ("" if cases else " (not run)"), fontsize=9)
fig.suptitle("Fig. 8: the default scene's k̄_m, ϑ̄_c, γ̄⁽²⁾ against t̄_N, v̄_T, θ̄⁽²⁾", fontsize=11)
fig.tight_layout()
fig.savefig(f"{root}/fig8.png", dpi=110)
