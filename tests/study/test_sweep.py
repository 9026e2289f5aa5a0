"""slipscale sweep, end to end (issue 15): a tiny study of the coarse unilateral pair over three
velocities, one of them with an impossible Newton setting (one iteration, no cutback, no
continuation), run on NP ranks (one rank per case). Asserted:
- the failing case fails alone: exit status 1, its row 'failed' with the reason, the other two
  'finished';
- the table equals the single-scene runs: every average of each finished row equals the
  summary.json of `slipscale run` with the same overrides, to the regression tests' tolerance
  (rtol 1e-8, atol 1e-12). Measured: the Serial build 0 and 3e-15 (the same code on one rank);
  the OpenMP build with two threads up to 9.5e-11 (measured while its sums were atomic, in no
  fixed order; they follow a fixed order since the ordered scatter);
- resumable: a sweep killed (SIGKILL to the whole process group) right after its first finished
  case (a failed one does not count: a rerun runs it again) and rerun skips that case ('finished earlier', its summary.json byte-identical) and
  finishes the rest;
- a bad study file (an unknown key, a scene value out of range in one case) fails before any
  case runs: exit status 1, the message names the key, no study directory.

usage: python3 test_sweep.py SLIPSCALE MPIEXEC NP WORKDIR [MPIEXEC_EXTRA ...]
"""
import csv
import json
import os
import shutil
import signal
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from coarse_scene import fresh_workdir_with_coarse  # noqa: E402

exe, mpiexec, np, work = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]
extra = sys.argv[5:]
failures = []


def check(cond, what):
    print(("ok    " if cond else "FAIL  ") + what)
    if not cond:
        failures.append(what)


def launcher():
    return [mpiexec, "-n", str(np), *extra] if np > 1 else []


fresh_workdir_with_coarse(work)
open("tiny.yaml", "w").write("""study: tiny
scene: coarse.yaml
set: {solver.newton.max_cutbacks: 0}
zip:
  loading.velocity: [1, 10, 100]
  solver.newton.max_iterations: [25, 1, 25]
  solver.newton.continuation_iterations: [300, 1, 300]
""")


def sweep(out, study="tiny.yaml"):
    return subprocess.run(launcher() + [exe, "sweep", study, "--out", out],
                          capture_output=True, text=True)


# 1. The whole study: one case fails alone.
r = sweep("s")
print(r.stdout + r.stderr)
check(r.returncode == 1, f"a failed case gives exit status 1 (got {r.returncode})")
rows = {row["case"]: row for row in csv.DictReader(open("s/study.csv"))}
status = {c: row["status"] for c, row in rows.items()}
check(status == {"c0001": "finished", "c0002": "failed", "c0003": "finished"},
      f"only the impossible case fails: {status}")
check("no convergence" in rows["c0002"]["failure"], "the failed row gives its reason")
check("2 finished" in r.stdout and "1 failed" in r.stdout, "the last line counts them")

# 2. The table equals single-scene runs with the same overrides.
overrides = {"c0001": ["loading.velocity=1", "solver.newton.max_iterations=25"],
             "c0003": ["loading.velocity=100", "solver.newton.max_iterations=25"]}
for case, sets in overrides.items():
    args = [exe, "run", "coarse.yaml", "--out", f"single_{case}",
            "--set", "solver.newton.max_cutbacks=0",
            "--set", "solver.newton.continuation_iterations=300"]
    for s in sets:
        args += ["--set", s]
    subprocess.run(args, capture_output=True, text=True, check=True)
    averages = json.load(open(f"single_{case}/summary.json"))["averages"]
    excess = max(abs(float(rows[case][k]) - v) / (1e-8 * abs(v) + 1e-12)
                 for k, v in averages.items() if v is not None)
    worst = max(abs(float(rows[case][k]) - v) / max(abs(v), 1e-300)
                for k, v in averages.items() if v is not None)
    check(excess <= 1.0, f"{case}: table = single run, worst relative difference {worst:.1e} "
          f"({excess:.1e} of rtol 1e-8 + atol 1e-12)")

# 3. Killed after its first finished case, then rerun.
os.makedirs("k")
p = subprocess.Popen(launcher() + [exe, "sweep", "tiny.yaml", "--out", "k"],
                     stdout=subprocess.PIPE, text=True, start_new_session=True)
first = None
for line in p.stdout:
    if ": finished in" in line:  # a failed case is not kept: a rerun runs it again
        first = line.split()[1]
        break
os.killpg(p.pid, signal.SIGKILL)
p.wait()
check(first is not None, f"the first case finished before the kill ({first})")
if first:
    before = open(f"k/cases/{first}/summary.json", "rb").read()
    r = sweep("k")
    print(r.stdout + r.stderr)
    line = [ln for ln in r.stdout.splitlines() if f"] {first} " in ln]
    check(bool(line) and "finished earlier, skipped" in line[0],
          f"the rerun skips {first}: {line}")
    check(open(f"k/cases/{first}/summary.json", "rb").read() == before,
          f"{first}'s summary is untouched")
    again = {row["case"]: row["status"] for row in csv.DictReader(open("k/study.csv"))}
    check(again == status, f"the resumed study ends as the whole one: {again}")

# 4. Bad study files fail before any case runs.
for name, text, key in [
        ("bad_key.yaml", "scene: coarse.yaml\ngrdi: {loading.velocity: [1]}\n", "'grdi'"),
        ("bad_value.yaml", "scene: coarse.yaml\ngrid: {loading.velocity: [1, -2]}\n",
         "'loading.velocity' = -2")]:
    open(name, "w").write(text)
    r = sweep("bad", name)
    check(r.returncode == 1 and key in r.stderr and not os.path.exists("bad"),
          f"{name}: exit {r.returncode}, no directory, message names {key}: {r.stderr.strip()}")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
