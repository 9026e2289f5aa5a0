"""Checkpoint and restart of the sliding test, end to end (issue 16), on NP ranks.

The scene: the coarse unilateral pair (cubic, 8 x 5 elements per body) with the thermal phase
and field frames, 10 ramp + 15 drag steps, a checkpoint every 4 nominal steps. Asserted:
- the same with the periodic predictor, stopped in the second slip period (its states of the
  first period come back from the checkpoint: newton.log bitwise equal), and with the ramp's
  multiplier trend, stopped in the ramp (the trend comes back: newton.log bitwise equal);
- stopped after nominal step K (SLIPSCALE_STOP_AFTER_STEP, the same path as a signal) the run
  exits 128 with status 'interrupted'; `run --restart` then finishes, and every summary average
  and identity (relative 1e-12), every series.csv value (1e-12 of its column's largest
  magnitude, + 1e-12 absolute) and newton.log equal the uninterrupted run's; the field frames (fields/<step>.h5) too, with no frame missing or left over. Measured: bitwise equal (0) at np 1 and 2;
- a real SIGTERM at a random moment: exit 143 (one rank; mpiexec's own non-zero status on
  several), status 'interrupted', restart equal as above;
- kill -9 at random moments (TRIES of them, checkpoint every step): a readable checkpoint.h5 is
  always there (the last one written completely: temporary file, fsync, rename) and the restart
  from it equals the uninterrupted run;
- a sweep whose cases all stop after step 12 resumes both from their checkpoints when rerun,
  and the case at the scene's own velocity equals the uninterrupted run as above;
- refused, with the reason and nothing in the directory changed: another scene (a --set), a
  truncated checkpoint, a file that is not one, another number of ranks (np 1 only: restarts on
  2 ranks), no checkpoint at all, a checkpoint whose series.csv is gone.

usage: python3 test_restart.py SLIPSCALE MPIEXEC NP WORKDIR [MPIEXEC_EXTRA ...]
"""
import csv
import filecmp
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from coarse_scene import fresh_workdir_with_coarse  # noqa: E402

exe, mpiexec, np_, work = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
extra = sys.argv[5:]
TRIES = int(os.environ.get("SLIPSCALE_KILL_TRIES", "5"))  # kill -9 tries
RTOL, ATOL = 1e-12, 1e-12
BITWISE = True  # Serial Kokkos: the same sums in the same order; see below for OpenMP
failures = []


def check(cond, what):
    print(("ok    " if cond else "FAIL  ") + what, flush=True)
    if not cond:
        failures.append(what)


def launcher(n=None):
    n = np_ if n is None else n
    return [mpiexec, "-n", str(n), *extra] if n > 1 else []


def run(*args, n=None, env=None, **kw):
    e = dict(os.environ, **(env or {}))
    cmd = launcher(n) + [exe, "run", "coarse.yaml", *args]
    if env and n is not None and n > 1 or env and np_ > 1 and n is None:
        cmd = cmd[:3] + [a for k in env for a in ("-x", k)] + cmd[3:]
    return subprocess.run(cmd, env=e, capture_output=True, text=True, **kw)


def kill_session(p, sig):
    """Signal every process of the run's session: mpiexec puts its ranks in process groups of
    their own, so a signal to mpiexec's group alone can leave ranks running (and writing) for a
    while. For SIGKILL wait until none is left, as after a real kill of the whole job."""
    os.killpg(p.pid, sig)
    subprocess.run(["pkill", "-" + signal.Signals(sig).name[3:], "-s", str(p.pid)])
    p.wait()
    while sig == signal.SIGKILL and subprocess.run(["pgrep", "-s", str(p.pid)],
                                                   capture_output=True).returncode == 0:
        time.sleep(0.05)


def status(d):
    return json.load(open(os.path.join(d, "summary.json")))["status"]


def close(a, b):
    return abs(a - b) <= ATOL + RTOL * abs(a)


def same_summary(a, b):
    sa, sb = json.load(open(a + "/summary.json")), json.load(open(b + "/summary.json"))
    bad = [k for part in ("averages", "identities") for k in sa[part]
           if not close(sa[part][k], sb[part][k])]
    return bad


SOLVER_COLUMNS = {"newton_its", "linear_its", "augmentations", "cutbacks", "violation",
                  "penalty_factor", "thermal_linear_its"}


def same_series(a, b):
    """Every row and column, each value to atol + rtol x the column's largest magnitude (values
    that are round-off themselves, e.g. the ramp's tangential traction, are not held to a
    relative standard). Threaded: the solver's work counters are not compared (GMRES on reused
    factors takes one iteration more or less)."""
    ra, rb = list(csv.reader(open(a + "/series.csv"))), list(csv.reader(open(b + "/series.csv")))
    if len(ra) != len(rb) or ra[0] != rb[0]:
        return f"{len(ra)} rows against {len(rb)}"
    for j, h in enumerate(ra[0]):
        if not BITWISE and h in SOLVER_COLUMNS:
            continue
        scale = max((abs(float(r[j])) for r in ra[1:] if r[j]), default=0.0)
        for i, (x, y) in enumerate(zip(ra[1:], rb[1:]), 1):
            u, v = x[j], y[j]
            if (u == "") != (v == "") or (u and abs(float(u) - float(v)) > ATOL + RTOL * scale):
                return f"row {i} column {h}: {u} vs {v}"
    return ""


def same_fields(a, b):
    na, nb = sorted(os.listdir(a + "/fields")), sorted(os.listdir(b + "/fields"))
    if na != nb:
        return f"frames {na} vs {nb}"
    for name in na:
        fa, fb = h5py.File(f"{a}/fields/{name}", "r"), h5py.File(f"{b}/fields/{name}", "r")
        for g in fa:
            for d in fa[g]:
                x, y = fa[g][d][()], fb[g][d][()]
                if x.shape != y.shape or np.abs(x - y).max(initial=0) > ATOL + RTOL * np.abs(
                        x).max(initial=0):
                    return f"{name}:/{g}/{d}"
    return ""


def equal_to_full(d, what):
    bad = same_summary("full", d)
    check(not bad, f"{what}: summary averages and identities equal the uninterrupted run {bad}")
    s = same_series("full", d)
    check(not s, f"{what}: series.csv equals the uninterrupted run's {s}")
    if BITWISE:
        check(filecmp.cmp("full/newton.log", d + "/newton.log", shallow=False),
              f"{what}: newton.log equals the uninterrupted run's")
    else:
        na, nb = open("full/newton.log").read().splitlines(), open(d + "/newton.log").read().splitlines()
        check(len(na) == len(nb), f"{what}: newton.log has the uninterrupted run's {len(na)} lines")
    f = same_fields("full", d)
    check(not f, f"{what}: the field frames equal the uninterrupted run's {f}")


fresh_workdir_with_coarse(work, """outputs: {temperature_jump: true}
fields: {interval: 0.1}
checkpoint: {interval_steps: 4}
""")
# KLU2 reusing its factors (GMRES on an earlier matrix's factors): the solver whose state a
# checkpoint must carry (the default banded LU factors every matrix and carries none).
with open("coarse.yaml") as f:
    coarse = f.read()
assert "solver: {newton:" in coarse
with open("coarse.yaml", "w") as f:
    f.write(coarse.replace("solver: {newton:", "solver: {linear: {type: KLU2}, newton:"))

t0 = time.time()
r = run("--out", "full")
full_wall = time.time() - t0
check(r.returncode == 0 and status("full") == "finished", f"uninterrupted run ({full_wall:.1f} s)")
if "Kokkos Serial" not in r.stdout:
    # Threads: the scattered sums follow a fixed order (element colours, util::ordered_scatter),
    # but bitwise equality of two threaded runs has not been established (Kokkos reductions),
    # so the regression tests' tolerance, and newton.log compared line by line in length only.
    # Values that are round-off themselves (the thermal solve's energy balance, ~1e-12) get
    # 1e-10 absolute.
    RTOL, ATOL, BITWISE = 1e-8, 1e-10, False
    print("threaded Kokkos backend: restart compared to rtol 1e-8 + atol 1e-10")

# Stopped after nominal step K, restarted.
for K in (6, 17):
    d = f"stop{K}"
    r = run("--out", d, env={"SLIPSCALE_STOP_AFTER_STEP": str(K)})
    check(r.returncode == 128 and status(d) == "interrupted",
          f"stopped after step {K}: exit {r.returncode}, status {status(d)}")
    r = run("--restart", d)
    check(r.returncode == 0 and status(d) == "finished", f"restart after step {K}: exit "
          f"{r.returncode}, status {status(d)}")
    check(json.load(open(d + "/summary.json")).get("restarted_after_steps") is not None,
          "summary.json records the restart")
    equal_to_full(d, f"stopped after step {K}")


def stopped_equals_full(name, what, args, K):
    """Run with args uninterrupted and stopped after nominal step K then restarted: the same
    summary and series.csv, and newton.log bitwise where BITWISE."""
    full, stop = "full_" + name, "stop_" + name
    r = run("--out", full, *args)
    check(r.returncode == 0 and status(full) == "finished", f"uninterrupted run with the {what}")
    r = run("--out", stop, *args, env={"SLIPSCALE_STOP_AFTER_STEP": str(K)})
    check(r.returncode == 128, f"{what}: stopped after step {K}: exit {r.returncode}")
    r = run("--restart", stop, *args)
    check(r.returncode == 0 and status(stop) == "finished",
          f"{what}: restart after step {K}: exit {r.returncode}")
    bad = same_summary(full, stop)
    check(not bad, f"{what}: summary equals the uninterrupted run's {bad}")
    s_ = same_series(full, stop)
    check(not s_, f"{what}: series.csv equals the uninterrupted run's {s_}")
    if BITWISE:
        check(filecmp.cmp(full + "/newton.log", stop + "/newton.log", shallow=False),
              f"{what}: newton.log equals the uninterrupted run's")


# The periodic predictor's states of the last slip period (solver.newton.periodic_predictor)
# travel with the checkpoint: 2.4 T0 of dragging (120 steps, a period is 50), stopped after
# nominal step 120, in the third period, where steps are predicted from the second (this pair
# from its third period on: 67 Newton iterations there instead of 168).
stopped_equals_full("periodic", "periodic predictor",
                    ["--set", "solver.newton.periodic_predictor=true", "--set",
                     "loading.drag_time=2.4", "--set", "fields.interval=0"], 120)

# The ramp's multiplier trend (contact.ramp_multiplier_trend) travels with the checkpoint:
# stopped after nominal step 5, in the ramp of 10 steps, where each step starts from the
# multipliers extrapolated from the last two (the trend discarded on restore: another path).
stopped_equals_full("trend", "multiplier trend",
                    ["--set", "contact.ramp_multiplier_trend=true", "--set", "fields.interval=0"],
                    5)

# A real SIGTERM at a random moment of the run.
random.seed(16)
p = subprocess.Popen(launcher() + [exe, "run", "coarse.yaml", "--out", "term"],
                     stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                     start_new_session=True)
for line in p.stdout:  # the sliding test has started (and catches the signal)
    if line.startswith("sliding test:"):
        break
time.sleep(random.uniform(0.2, 0.5) * full_wall)
os.killpg(p.pid, signal.SIGTERM)
rc = p.wait()
if status("term") == "finished":
    check(True, f"SIGTERM came after the end (exit {rc}): the run had finished")
else:
    # One rank: the program's own status, 143. Several: mpiexec's, which is 1 whatever its
    # ranks returned; the summary says what happened.
    check((rc == 143 if np_ == 1 else rc != 0) and status("term") == "interrupted",
          f"SIGTERM: exit {rc} ({143 if np_ == 1 else 'non-zero'} expected), status "
          f"{status('term')}")
    r = run("--restart", "term")
    check(r.returncode == 0, f"restart after SIGTERM: exit {r.returncode} {r.stderr[-300:]}")
    equal_to_full("term", "SIGTERM and restart")

# kill -9 at random moments: the last complete checkpoint is always readable.
for i in range(TRIES):
    d = f"kill{i}"
    p = subprocess.Popen(launcher() + [exe, "run", "coarse.yaml", "--out", d,
                                       "--set", "checkpoint.interval_steps=1"],
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                         start_new_session=True)
    at = random.uniform(0.25, 0.95) * full_wall
    time.sleep(at)
    kill_session(p, signal.SIGKILL)
    ck = d + "/checkpoint.h5"
    if not os.path.exists(ck):
        check(True, f"kill -9 at {at:.2f} s: before the first checkpoint (none to read)")
        continue
    with h5py.File(ck, "r") as f:
        steps = int(f.attrs["steps"])
        check(f.attrs["format"] == b"slipscale-checkpoint-1" or
              f.attrs["format"] == "slipscale-checkpoint-1",
              f"kill -9 at {at:.2f} s: checkpoint readable (after {steps} steps)")
    r = run("--restart", d, "--set", "checkpoint.interval_steps=1")
    check(r.returncode == 0, f"kill -9 at {at:.2f} s: restart exit {r.returncode}")
    if r.returncode == 0:
        equal_to_full(d, f"kill -9 at {at:.2f} s and restart")

# A sweep whose cases stop half-way resumes them from their checkpoints.
open("study.yaml", "w").write("study: halfway\nscene: coarse.yaml\ngrid: {loading.velocity: [10, 20]}\n"
                              f"ranks_per_case: {np_}\n")  # as many ranks as the runs above
sweep = launcher() + [exe, "sweep", "study.yaml", "--out", "study"]
env = dict(os.environ, SLIPSCALE_STOP_AFTER_STEP="12")
if np_ > 1:
    sweep = sweep[:3] + ["-x", "SLIPSCALE_STOP_AFTER_STEP"] + sweep[3:]
r = subprocess.run(sweep, env=env, capture_output=True, text=True)
cases = sorted(os.listdir("study/cases"))
check(r.returncode != 0 and all(status("study/cases/" + c) == "interrupted" for c in cases),
      f"sweep with every case stopped after step 12: exit {r.returncode}, "
      f"{[status('study/cases/' + c) for c in cases]}")
r = subprocess.run(launcher() + [exe, "sweep", "study.yaml", "--out", "study"],
                   capture_output=True, text=True)
check(r.returncode == 0 and r.stdout.count("resumed from its checkpoint") == 2,
      f"rerun: exit {r.returncode}, both cases resumed from their checkpoints")
equal_to_full("study/cases/" + cases[0], "sweep case resumed from its checkpoint (v = 10)")

# Refused checkpoints: the reason, and nothing in the directory changed.
def snapshot(d):
    return {os.path.join(root, f): open(os.path.join(root, f), "rb").read()
            for root, _, files in os.walk(d) for f in files}


def refused(d, args, needle, what, n=None):
    before = snapshot(d)
    r = run("--restart", d, *args, n=n)
    after = snapshot(d)
    check(r.returncode == 1 and needle in r.stderr and before == after,
          f"{what}: refused ({r.returncode}, '{r.stderr.strip()[-150:]}'), directory unchanged")


shutil.copytree("stop6", "bad")
subprocess.run(["rm", "-f", "bad/checkpoint.h5"])
shutil.copy("full/checkpoint.h5", "bad/checkpoint.h5")
refused("bad", ["--set", "loading.velocity=11"], "another scene", "another scene")
data = open("bad/checkpoint.h5", "rb").read()
open("bad/checkpoint.h5", "wb").write(data[: len(data) // 2])
refused("bad", [], "truncated", "a truncated checkpoint")
open("bad/checkpoint.h5", "w").write("not a checkpoint\n")
refused("bad", [], "not HDF5", "a file that is not a checkpoint")
os.remove("bad/checkpoint.h5")
refused("bad", [], "missing", "no checkpoint")
shutil.copytree("stop6", "nofiles")
subprocess.run(["rm", "-f", "nofiles/series.csv"])
shutil.copy("full/checkpoint.h5", "nofiles/checkpoint.h5")
refused("nofiles", [], "series.csv' is missing", "a checkpoint without its series.csv")
if np_ == 1:
    refused("stop6", [], "rank(s); this run has 2", "another number of ranks", n=2)

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
