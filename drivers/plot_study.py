"""Plot a study (slipscale sweep): each average of study.csv against the first swept key that
varies (log scale when its values span two decades or more), one line per value of the other
swept keys; failed cases are left out and counted in the title.

usage: python3 plot_study.py STUDY_DIR [QUANTITY ...]   (reads STUDY_DIR/study.csv and
study.yaml's swept keys, writes STUDY_DIR/study.png; default quantities: k_m, k_d,
theta_c_macro, gamma2 where present)
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out = sys.argv[1]
rows = list(csv.DictReader(open(f"{out}/study.csv")))
header = list(rows[0].keys()) if rows else []
swept = header[1 : header.index("status")]
labels = {
    "k_m": "k̄_m (reactions)",
    "k_d": "k̄_d (dissipation)",
    "theta_c_macro": "ϑ̄_c (K)",
    "gamma2": "γ̄⁽²⁾",
    "gamma2_F": "γ̄⁽²⁾_F",
    "gamma2_V": "γ̄⁽²⁾_V",
    "contact_fraction": "contact fraction",
}
wanted = sys.argv[2:] or ["k_m", "k_d", "theta_c_macro", "gamma2"]
quantities = [q for q in wanted if q in header and any(r[q] != "" for r in rows)]


def number(v):
    try:
        return float(v)
    except ValueError:
        return None


numeric = [k for k in swept if all(number(r[k]) is not None for r in rows)]
varying = [k for k in numeric if len({r[k] for r in rows}) > 1]
x_key = varying[0] if varying else swept[0]
others = [k for k in swept if k != x_key]
done = [r for r in rows if r["status"] == "finished"]
series = {}
for r in done:
    series.setdefault(tuple(r[k] for k in others), []).append(r)

fig, axes = plt.subplots(1, len(quantities), figsize=(4.2 * len(quantities), 3.6), squeeze=False)
xs_all = [number(r[x_key]) for r in done if number(r[x_key]) is not None]
log_x = bool(xs_all) and min(xs_all) > 0 and max(xs_all) / min(xs_all) >= 100
for ax, q in zip(axes[0], quantities):
    for key, rs in sorted(series.items()):
        rs = sorted(rs, key=lambda r: number(r[x_key]) or 0.0)
        pts = [(number(r[x_key]), number(r[q])) for r in rs if number(r[q]) is not None]
        label = ", ".join(f"{k}={v}" for k, v in zip(others, key)) or None
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", ms=4, label=label)
    if log_x:
        ax.set_xscale("log")
    ax.set_xlabel(x_key)
    ax.set_ylabel(labels.get(q, q))
    ax.grid(True, alpha=0.3)
    if len(series) > 1 and ax is axes[0][0]:
        ax.legend(fontsize=7)
failed = len(rows) - len(done)
fig.suptitle(f"study '{out}': {len(done)} cases" + (f", {failed} failed (not shown)" if failed else ""),
             fontsize=9)
fig.tight_layout()
fig.savefig(f"{out}/study.png", dpi=120)
print(f"{out}/study.png")
