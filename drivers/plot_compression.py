"""Plot the load ramp of a compression run: mean face displacements against pressure.

usage: python3 plot_compression.py OUT_DIR   (reads OUT_DIR/series.csv, writes compression.png)
"""
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out = sys.argv[1]
rows = list(csv.DictReader(open(f"{out}/series.csv")))
summary = json.load(open(f"{out}/summary.json"))
p = [float(r["pressure"]) for r in rows]
fig, ax = plt.subplots(figsize=(5.5, 4))
ax.plot(p, [-float(r["slave_mean_uy"]) for r in rows], "o-", label="slave (rough, bonded)")
ax.plot(p, [-float(r["master_mean_uy"]) for r in rows], "s-", label="master (FE)")
exact = summary["results"]["master_uy_uniaxial_exact"]
ax.plot(p, [-float(r["master_uy_homogeneous"]) for r in rows], "k+", ms=10,
        label="master, exact homogeneous")
ax.set_xlabel(r"pressure $\bar t_N$ (MPa)")
ax.set_ylabel(r"compression $-\langle u_y\rangle$ (µm)")
ax.set_title(f"scene {summary['scene']}")
ax.legend()
fig.tight_layout()
fig.savefig(f"{out}/compression.png", dpi=120)
