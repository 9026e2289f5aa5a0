"""Plot a sliding run (2 x 2): the friction coefficients k_m (reactions) and k_d (dissipation)
with their averages, the dissipations, the contact fraction with the penetration against its
tolerance (log scale), and the temperature jumps (thermal phase) or the solver's work per step.
The averaging window is shaded in every panel.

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
keys = summary["inputs"]["keys"]


def col(name):
    """A column as floats; an empty cell (undefined: k_d before dragging) is NaN."""
    return [float(r[name]) if r[name] != "" else math.nan for r in rows]


t = col("t_over_T0")
w0, w1 = summary["averaging_window_t_over_T0"]
thermal = "theta_c_macro" in rows[0]
fig, axes = plt.subplots(2, 2, figsize=(12, 8), sharex=True)
fig.suptitle(f"scene {summary['scene']}: $\\bar t_N$ = {keys['loading']['pressure']:g} MPa, "
             f"$\\bar v_T$ = {keys['loading']['velocity']:g} m/s, "
             f"$k_0$ = {keys['contact']['friction']:g}  ({summary['status']})")
for ax in axes.flat:
    ax.axvspan(w0, w1, color="0.9", zorder=0)
    ax.grid(alpha=0.3)
ax = axes[0, 0]
ax.plot(t, col("k_m"), label=r"$k_m$ (reactions, 6.1)")
ax.plot(t, col("k_d"), label=r"$k_d$ (dissipation, 6.2)", alpha=0.8)
if "k_m" in avg:
    ax.hlines([avg["k_m"]], w0, w1, colors="k", linestyles="--",
              label=f"averages: $\\bar k_m$ = {avg['k_m']:.4f}, $\\bar k_d$ = {avg['k_d']:.4f}")
ax.set_ylabel("macroscopic friction coefficient")
ax.legend(fontsize=8, loc="lower right")
ax = axes[0, 1]
ax.plot(t, col("F_fric"), label=r"$\langle\mathcal{F}\rangle$ friction")
ax.plot(t, col("V1"), label=r"$\langle V^{(1)}\rangle$ slave")
ax.plot(t, col("V2"), label=r"$\langle V^{(2)}\rangle$ master")
ax.set_ylabel("dissipation per projected length (MPa m/s)")
if "gamma1" in avg:
    ax.set_title(f"$\\bar\\gamma^{{(1)}}$ = {avg['gamma1']:.4f}, "
                 f"$\\bar\\gamma^{{(2)}}$ = {avg['gamma2']:.4f} (3.27)", fontsize=10)
ax.legend(fontsize=8)
ax = axes[1, 0]
ax.plot(t, col("contact_fraction"), label="contact fraction")
ax.set_ylabel("contact fraction (active control points)")
ax.set_xlabel(r"$t/T_0$")
ax2 = ax.twinx()
pen = [max(p, 1e-12) for p in col("max_penetration")]
ax2.semilogy(t, pen, "r", alpha=0.6, label="max penetration")
tol = summary["modeled"]["contact"]["tolerance"]
ax2.axhline(tol, color="r", linestyle=":", label=f"tolerance {tol:g} µm")
ax2.set_ylabel("max penetration (µm)", color="r")
ax2.legend(fontsize=8, loc="lower right")
ax = axes[1, 1]
ax.set_xlabel(r"$t/T_0$")
if thermal:
    ax.plot(t, col("theta_c_macro"), label=r"$\langle\vartheta^{(1)}\rangle_e$ (OHP $-$ ABP, 4.1)")
    ax.plot(t, col("theta_c_micro"), label=r"$\langle\vartheta_c\rangle$ over the contact")
    if "theta_c_macro" in avg:
        ax.set_title(f"$\\bar\\vartheta_c$ = {avg['theta_c_macro']:.4f} K", fontsize=10)
    ax.set_ylabel("temperature jump (K)")
else:
    ax.plot(t, col("newton_its"), ".", ms=3, label="Newton iterations")
    ax.plot(t, col("cutbacks"), "x", ms=3, label="cutbacks")
    ax.set_ylabel("per step")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(f"{out}/sliding.png", dpi=110)
