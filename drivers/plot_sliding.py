"""Plot a sliding run: k_m(t) and k_d(t) with their time averages, the contact fraction and the
dissipation split, and (thermal phase) the macroscopic and microscopic temperature jumps.

usage: python3 plot_sliding.py OUT_DIR   (reads OUT_DIR/series.csv and summary.json, writes
OUT_DIR/sliding.png)
"""
import csv
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out = sys.argv[1]
rows = list(csv.DictReader(open(f"{out}/series.csv")))
summary = json.load(open(f"{out}/summary.json"))
avg = summary.get("averages", {})


def col(name):
    """A column as floats; an empty cell (undefined: k_d before dragging) is NaN."""
    return [float(r[name]) if r[name] != "" else math.nan for r in rows]


t = col("t_over_T0")
thermal = "theta_c_macro" in rows[0]
fig, axes = plt.subplots(1, 4 if thermal else 3, figsize=(18 if thermal else 14, 4))
ax = axes[0]
ax.plot(t, col("k_m"), label=r"$\bar k_m$ (reactions)")
kd = col("k_d")
ax.plot([a for a, b in zip(t, kd) if not math.isnan(b)], [b for b in kd if not math.isnan(b)],
        label=r"$\bar k_d$ (dissipation)", alpha=0.8)
if "k_m" in avg:
    w0, w1 = summary["averaging_window_T0"]
    # The window is in dragging time: offset by the end of the ramp (last step without slip).
    ramp = max([float(r["t_over_T0"]) for r in rows if float(r["slip"]) == 0.0] or [0.0])
    ax.hlines([avg["k_m"]], ramp + w0, ramp + w1, colors="k", linestyles="--",
              label=f"average $\\bar k_m$ = {avg['k_m']:.4f}, $\\bar k_d$ = {avg['k_d']:.4f}")
ax.set_xlabel(r"$t/T_0$")
ax.set_ylabel("macroscopic friction coefficient")
ax.legend(fontsize=8)
ax.set_title(f"scene {summary['scene']}")
ax = axes[1]
ax.plot(t, col("contact_fraction"), label="contact fraction")
ax.set_xlabel(r"$t/T_0$")
ax.set_ylabel("contact fraction (nodal, mortar weights)")
ax2 = ax.twinx()
ax2.plot(t, col("max_penetration"), "r", alpha=0.5)
ax2.set_ylabel("max penetration (µm)", color="r")
ax = axes[2]
ax.plot(t, col("F_fric"), label=r"$\langle\mathcal{F}\rangle$ friction")
ax.plot(t, col("V1"), label=r"$\langle V^{(1)}\rangle$ slave")
ax.plot(t, col("V2"), label=r"$\langle V^{(2)}\rangle$ master")
ax.set_xlabel(r"$t/T_0$")
ax.set_ylabel("dissipation per length (MPa m/s)")
if "gamma1" in avg:
    ax.set_title(f"$\\bar\\gamma^{{(1)}}$ = {avg['gamma1']:.4f}, "
                 f"$\\bar\\gamma^{{(2)}}$ = {avg['gamma2']:.4f}")
ax.legend(fontsize=8)
if thermal:
    ax = axes[3]
    ax.plot(t, col("theta_c_macro"), label=r"$\langle\vartheta^{(1)}\rangle_e$ (OHP $-$ ABP)")
    ax.plot(t, col("theta_c_micro"), label=r"$\langle\vartheta_c\rangle$ over the contact")
    if "theta_c_macro" in avg:
        ax.set_title(f"$\\bar\\vartheta_c$ = {avg['theta_c_macro']:.4f} K")
    ax.set_xlabel(r"$t/T_0$")
    ax.set_ylabel("temperature jump (K)")
    ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(f"{out}/sliding.png", dpi=110)
