#!/usr/bin/env python3
"""Where the direct solvers stop paying: the time per Newton iteration of the mechanical
system's linear solver (setup + solve, both from the run's own timers) for the default scene's
sample at sizes L = n L0 and refinements r (15 n r x 9 r quartic elements per body), with the
banded LU (LAPACK), KLU2 (reusing its factors, as shipped) and Belos GMRES + MueLu (the
default-amg.yaml settings). Each run is the default's compression ramp (20 steps) and one
step of dragging (the tangents of contact with friction), without the thermal phase.

usage: python3 perf/linear_crossover.py [--slipscale BIN] [--cases n:r,n:r,...] [--types ...]
                                       [--ramp-steps N]
Prints one table row per case; a run is stopped after --timeout seconds, and a solver stopped
so is not run on the larger cases. --ramp-steps N compresses in N steps instead of the default
scene's 20 (the largest samples: the time per iteration, not the ramp, is measured).

       python3 perf/linear_crossover.py --per-solve [--bench BIN] [--cases ...] [--repeat N]
times one matrix instead of a run (perf/bench_linear: the first ramp step's tangent, the same
pattern as every later one): per case the banded LU's and KLU2's factorization + solve, the
cost of one GMRES iteration on KLU2's reused factors (a solve with them + one y = K x), and
Belos + MueLu's hierarchy + solve with its GMRES iterations, in ms. Reaches the largest samples
(the ~2e4 dofs of the paper's refined bilateral sample) in minutes.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BELOS = {"type": "Belos", "reuse preconditioner": False,
         "Belos": {"method": "GMRES", "Convergence Tolerance": 1.0e-10,
                   "Maximum Iterations": 500},
         "MueLu": {"verbosity": "none", "multigrid algorithm": "sa", "coarse: max size": 200,
                   "smoother: type": "RELAXATION",
                   "smoother: params": {"relaxation: type": "Gauss-Seidel",
                                        "relaxation: sweeps": 2}}}
LINEAR = {"LAPACK": {"type": "LAPACK", "reuse factorization": 0},
          "KLU2": {"type": "KLU2", "reuse factorization": 40}, "Belos": BELOS}


def scene(n, r, linear, ramp_steps=None):
    with open(os.path.join(ROOT, "drivers", "scenes", "default.yaml")) as f:
        s = yaml.safe_load(f)
    s["name"] = "crossover"
    s["sample"]["length"] = 10.0 * n
    for b in ("slave", "master"):
        s["sample"][b]["elements"] = [15 * n * r, 9 * r]
    s["loading"].update({"drag_time": 0.01, "time_step": 0.01})
    if ramp_steps:
        s["loading"]["ramp_steps"] = ramp_steps
    s["averaging"] = {"start": 0.0, "duration": 0.01}
    s["outputs"]["temperature_jump"] = False
    s["solver"]["linear"] = linear
    s["fields"] = {"interval": 0}
    s["checkpoint"] = {"interval_seconds": 1e9}
    return s


def run(binary, n, r, kind, work, timeout, ramp_steps=None):
    path = os.path.join(work, "scene-%d-%d-%s.yaml" % (n, r, kind))
    with open(path, "w") as f:
        yaml.safe_dump(scene(n, r, LINEAR[kind], ramp_steps), f)
    out = os.path.join(work, "out-%d-%d-%s" % (n, r, kind))
    env = dict(os.environ, OPENBLAS_NUM_THREADS="1")
    try:
        p = subprocess.run([binary, "run", path, "--out", out, "--force"],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, "> %d s" % timeout
    with open(os.path.join(out, "summary.json")) as f:
        s = json.load(f)
    if p.returncode != 0:
        return None, s.get("failure", "failed")
    t, it = s["timings"], s["iterations"]["newton_total"]
    ms = 1e3 * (t["linear solver setup"] + t["linear solve"]) / it
    return (s["dofs"], ms, s["wall_seconds"]), ""


def bench(binary, n, r, kind, work, timeout, repeat):
    """bench_linear's key=value figures for one case and solver, or (None, why)."""
    path = os.path.join(work, "bench-%d-%d-%s.yaml" % (n, r, kind))
    with open(path, "w") as f:
        yaml.safe_dump(scene(n, r, LINEAR[kind]), f)
    try:
        p = subprocess.run([binary, path, "--repeat", str(repeat)], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True, timeout=timeout,
                           env=dict(os.environ, OPENBLAS_NUM_THREADS="1"))
    except subprocess.TimeoutExpired:
        return None, "> %d s" % timeout
    line = [x for x in p.stdout.splitlines() if x.startswith("solver=")]
    if p.returncode != 0 or not line:
        return None, "failed: " + p.stdout.strip().splitlines()[-1][:60]
    return dict(kv.split("=", 1) for kv in line[0].split()), ""


def per_solve(a):
    """One row per case: ms per factorization + solve of one tangent (bench_linear)."""
    cols = ["LAPACK factor + solve", "KLU2 factor + solve", "KLU2 GMRES iteration on factors",
            "Belos + MueLu setup + solve (iterations)"]
    print("| L/L0 | refinement | dofs | " + " | ".join(c + " ms" for c in cols) + " | fastest |")
    print("|---" * (4 + len(cols)) + "|")
    dropped = set()
    with tempfile.TemporaryDirectory() as work:
        for case in a.cases.split(","):
            n, r = (int(x) for x in case.split(":"))
            cells, best, dofs = [], None, 2 * 2 * 15 * n * r * (9 * r + 4)
            for kind in ("LAPACK", "KLU2", "Belos"):
                skip = kind in dropped or kind not in a.types.split(",")
                res, why = (None, "(not run)") if skip else bench(
                    a.bench, n, r, kind, work, a.timeout, a.repeat)
                if res is None:
                    cells += [why] * (2 if kind == "KLU2" else 1)
                    dropped |= {kind} if why.startswith(">") else set()
                    continue
                ms = float(res["setup_ms"]) + float(res["solve_ms"])
                cells.append("%.1f" % ms + (" (%s)" % res["krylov"] if kind == "Belos" else ""))
                if kind == "KLU2":
                    cells.append("%.2f" % (float(res["solve_ms"]) + float(res["matvec_ms"])))
                if best is None or ms < best[1]:
                    best = (kind, ms)
            print("| %d | %d | %d | %s | %s |" % (n, r, dofs, " | ".join(cells),
                                                   best[0] if best else "-"))
            sys.stdout.flush()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--slipscale", default=os.path.join(ROOT, "build", "drivers", "slipscale"))
    ap.add_argument("--cases", default="1:1,2:1,1:2,5:1,2:2,5:2")
    ap.add_argument("--types", default="LAPACK,KLU2,Belos")
    ap.add_argument("--timeout", type=int, default=300)
    ap.add_argument("--ramp-steps", type=int, default=None)
    ap.add_argument("--per-solve", action="store_true")
    ap.add_argument("--bench", default=os.path.join(ROOT, "build", "perf", "bench_linear"))
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    if a.per_solve:
        return per_solve(a)
    types = a.types.split(",")
    dropped = set()
    print("| L/L0 | refinement | dofs | " + " | ".join("%s ms/iteration" % k for k in types) +
          " | fastest |")
    print("|---" * (4 + len(types)) + "|")
    with tempfile.TemporaryDirectory() as work:
        for case in a.cases.split(","):
            n, r = (int(x) for x in case.split(":"))
            cells, best = [], None
            dofs = 2 * 2 * 15 * n * r * (9 * r + 4)  # two bodies, nx (ny + p) control points
            for kind in types:
                if kind in dropped:
                    cells.append("(not run)")
                    continue
                res, why = run(a.slipscale, n, r, kind, work, a.timeout, a.ramp_steps)
                if res is None:
                    cells.append(why if why.startswith(">") else "failed: " + why[:60])
                    if why.startswith(">"):
                        dropped.add(kind)
                    continue
                _, ms, _ = res
                cells.append("%.1f" % ms)
                if best is None or ms < best[1]:
                    best = (kind, ms)
            print("| %d | %d | %d | %s | %s |" % (n, r, dofs, " | ".join(cells),
                                                   best[0] if best else "-"))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
